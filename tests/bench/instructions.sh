#!/bin/sh
# make bench: instructions per design of --table with every column,
# counted by callgrind (deterministic, unlike times), and where they go.
# 10 000 designs of tests/bench/designs.awk; a run on the header alone
# gives the start-up, which is taken off.
#   TRUCKDYN=./truckdyn sh tests/bench/instructions.sh
set -eu
bin=${TRUCKDYN:-./truckdyn}
src=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d /tmp/truckdyn-bench.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
n=10000

awk -v n=$n -f "$src/tests/bench/designs.awk" >"$tmp/designs.csv"
head -n 1 "$tmp/designs.csv" >"$tmp/header.csv"
valgrind --tool=callgrind --callgrind-out-file="$tmp/cg.rows" \
    "$bin" --table "$tmp/designs.csv" >/dev/null 2>"$tmp/log"
valgrind --tool=callgrind --callgrind-out-file="$tmp/cg.none" \
    "$bin" --table "$tmp/header.csv" >/dev/null 2>>"$tmp/log"
total() { callgrind_annotate "$1" | awk '/PROGRAM TOTALS/ { gsub(",", "", $1); print $1 }'; }
# the inclusive count of a function (all its threads), by name
incl() {
	callgrind_annotate --inclusive=yes "$1" |
	    awk -v f="$2" 'index($0, ":" f " [") { gsub(",", "", $1); s += $1 } END { print s + 0 }'
}
rows=$(total "$tmp/cg.rows")
none=$(total "$tmp/cg.none")
compute_all=$(incl "$tmp/cg.rows" table_compute)
check=$(incl "$tmp/cg.rows" td_design_check)
model=$(incl "$tmp/cg.rows" td_compute)
write=$(incl "$tmp/cg.rows" td_columns_row_from)
numbers=$(incl "$tmp/cg.rows" td_num_format)
read=$(incl "$tmp/cg.rows" table_fill)
emit=$(incl "$tmp/cg.rows" table_emit)
awk -v rows="$rows" -v none="$none" -v n=$n -v all="$compute_all" -v check="$check" \
    -v model="$model" -v write="$write" -v numbers="$numbers" -v read="$read" \
    -v emit="$emit" 'BEGIN {
	per = (rows - none) / n
	printf "--table %d designs, every column: %.0f instructions a design (callgrind; start-up %.0f taken off)\n", n, per, none
	printf "  target <= 8000 instructions a design: %s\n", (per <= 8000 ? "ok" : "MISSED")
	parse = all - check - model - write
	printf "  reading records (td_csv_next, copy to batches) %6.0f\n", read / n
	printf "  parsing the 18 cells (fast path)              %6.0f\n", parse / n
	printf "  checking the design (td_design_check)         %6.0f\n", check / n
	printf "  the model (td_compute)                         %6.0f\n", model / n
	printf "  writing the results (of which numbers %5.0f)   %6.0f\n", numbers / n, write / n
	printf "  output (fwrite of whole batches)               %6.0f\n", emit / n
	printf "  the rest (threads, batches)                    %6.0f\n", per - (read + all + emit) / n
}'
