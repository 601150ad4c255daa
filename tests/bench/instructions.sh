#!/bin/sh
# make bench: instructions per design of --table with every column,
# counted by callgrind (deterministic, unlike times), and where they go
# (the exclusive counts of the functions, by source file).  10 000
# designs of tests/bench/designs.awk; a run on the header alone gives the
# start-up, which is taken off.  Also: the 32 columns of the output when
# the target was set (18 inputs, 14 results), by --columns.
#   TRUCKDYN=./truckdyn sh tests/bench/instructions.sh
set -eu
bin=${TRUCKDYN:-./truckdyn}
src=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d /tmp/truckdyn-bench.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
n=10000

awk -v n=$n -f "$src/tests/bench/designs.awk" >"$tmp/designs.csv"
head -n 1 "$tmp/designs.csv" >"$tmp/header.csv"
cg() { # cg OUT ARGS...: callgrind on truckdyn ARGS
	out=$1
	shift
	valgrind --tool=callgrind --callgrind-out-file="$out" "$bin" "$@" \
	    >/dev/null 2>>"$tmp/log"
}
total() { callgrind_annotate "$1" | awk '/PROGRAM TOTALS/ { gsub(",", "", $1); print $1 }'; }
cg "$tmp/cg.rows" --table "$tmp/designs.csv"
cg "$tmp/cg.none" --table "$tmp/header.csv"
old32=$(head -n 1 "$tmp/designs.csv"),vertical_hz,roll_hz,roll_center_in,hunting_mph,roll_status,hunting_status,vertical_band,roll_band,hunting_margin,margin_status,onset_hz,wavelength_ft,restabilize_mph,kinematic_wavelength_ft
cg "$tmp/cg.32" --table "$tmp/designs.csv" --columns "$old32"
rows=$(total "$tmp/cg.rows")
none=$(total "$tmp/cg.none")
c32=$(total "$tmp/cg.32")
callgrind_annotate --inclusive=no --auto=no --threshold=100 "$tmp/cg.rows" | awk -v n=$n -v rows="$rows" \
    -v none="$none" -v c32="$c32" '
/ src\/|\.S:|\.c:/ {
	v = $1; gsub(",", "", v); v += 0
	if ($0 ~ /num_format\.c/) g["writing the numbers (td_num_format)"] += v
	else if ($0 ~ /num_fast\.h|stream\.c/) g["reading the 18 cells (the fast path)"] += v
	else if ($0 ~ /columns\.c|report\.c/) g["the rest of the row (columns, texts)"] += v
	else if ($0 ~ /params\.c|design\.c|optional\.c/) g["checking the design (td_design_check)"] += v
	else if ($0 ~ /physics\.c|poly\.c/) g["the model (td_compute)"] += v
	else if ($0 ~ /csv\.c|memchr|batch\.c/) g["records and batches"] += v
	else if ($0 ~ /mem(p)?cpy|memmove|fileops|iofwrite|genops/) g["copies and output (fwrite)"] += v
	else if ($0 !~ /PROGRAM TOTALS/) rest += v
}
END {
	per = (rows - none) / n
	printf "--table %d designs, every column: %.0f instructions a design (callgrind; start-up %.0f taken off)\n", n, per, none
	printf "  target <= 8000 instructions a design: %s\n", (per <= 8000 ? "ok" : "MISSED")
	for (k in g)
		printf "  %-40s %6.0f\n", k, g[k] / n
	printf "  %-40s %6.0f\n", "the rest (start-up, threads)", (rest - none) / n
	printf "  with the 32 columns of the target'"'"'s time (--columns): %.0f a design\n", (c32 - none) / n
}'
