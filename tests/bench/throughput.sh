#!/bin/sh
# make bench: --table on 100 000 designs against the thesis's own program
# (tests/bench/platner.f, built with gfortran -O2), the same designs with
# only the four results as columns, and --sweep into /dev/null.  Times
# are wall-clock medians of BENCH_RUNS runs (default 5), the programs
# taking turns, so that the ratios come from the same run on a shared
# machine.
#   TRUCKDYN=./truckdyn sh tests/bench/throughput.sh
set -eu
bin=${TRUCKDYN:-./truckdyn}
runs=${BENCH_RUNS:-5}
src=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d /tmp/truckdyn-bench.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
n=100000

awk -v n=$n -f "$src/tests/bench/designs.awk" >"$tmp/designs.csv"
gfortran -O2 -std=legacy -fdefault-real-8 -o "$tmp/platner" "$src/tests/bench/platner.f"

# The same four numbers, to the three decimals the thesis's program
# prints; a design unstable in roll has no roll frequency (NaN there).
"$tmp/platner" <"$tmp/designs.csv" >"$tmp/ref.out"
"$bin" --table "$tmp/designs.csv" | awk -F, 'NR > 1 {
	roll = $20 == "" ? "NaN" : sprintf("%.3f", $20)
	hunt = $22 == "" ? "none" : sprintf("%.3f", $22)
	printf "%11.3f%11s%11.3f%11s\n", $19, roll, $21, hunt }' >"$tmp/td.out"
differ=$(diff "$tmp/ref.out" "$tmp/td.out" | grep -c '^<' || true)
nan=$(grep -c NaN "$tmp/ref.out" || true)
echo "thesis program (gfortran -O2) and truckdyn: $n designs, the four results differ in $differ ($nan unstable in roll: NaN in the thesis's program)"

four() { "$bin" --table "$tmp/designs.csv" --columns vertical_hz,roll_hz,roll_center_in,hunting_mph; }
how="--columns vertical_hz,roll_hz,roll_center_in,hunting_mph"

now() { date +%s%N; }
: >"$tmp/t.ref"; : >"$tmp/t.td"; : >"$tmp/t.four"
i=0
while [ $i -lt "$runs" ]; do
	t0=$(now); "$tmp/platner" <"$tmp/designs.csv" >/dev/null; t1=$(now)
	"$bin" --table "$tmp/designs.csv" >/dev/null; t2=$(now)
	four >/dev/null; t3=$(now)
	echo $((t1 - t0)) >>"$tmp/t.ref"
	echo $((t2 - t1)) >>"$tmp/t.td"
	echo $((t3 - t2)) >>"$tmp/t.four"
	i=$((i + 1))
done
median() { sort -n "$1" | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
ref=$(median "$tmp/t.ref"); td=$(median "$tmp/t.td"); four_t=$(median "$tmp/t.four")
awk -v r="$ref" -v t="$td" -v f="$four_t" -v n=$n -v runs="$runs" -v how="$how" 'BEGIN {
	printf "--table %d designs end to end, median of %d: truckdyn %.3f s, thesis program %.3f s\n", n, runs, t / 1e9, r / 1e9
	printf "  target --table / thesis program >= 6x: %.1fx  %s\n", r / t, (r / t >= 6 ? "ok" : "MISSED")
	printf "  four results only (%s): %.3f s, %.1fx the thesis program, %.2fx all columns\n", how, f / 1e9, r / f, t / f
	printf "  truckdyn: %.0f designs/s; thesis program: %.0f designs/s\n", n / (t / 1e9), n / (r / 1e9)
}'

# --sweep with every column into /dev/null
rows=2000000
: >"$tmp/t.sweep"
i=0
while [ $i -lt 3 ]; do
	t0=$(now); "$bin" --sweep "lateral_spring_rate=1000:5000:$rows" >/dev/null; t1=$(now)
	echo $((t1 - t0)) >>"$tmp/t.sweep"
	i=$((i + 1))
done
awk -v t="$(median "$tmp/t.sweep")" -v n=$rows 'BEGIN {
	printf "--sweep %d rows into /dev/null, median of 3: %.0f rows/s\n", n, n / (t / 1e9)
	printf "  target >= 2000000 rows/s: %s\n", (n / (t / 1e9) >= 2000000 ? "ok" : "MISSED")
}'
