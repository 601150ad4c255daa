#!/bin/sh
# make bench: load cases and tolerances.
# - The instructions of one recompute of a 3 x 3 grid of load cases
#   (callgrind), as the editor's cases panel does on every keystroke: it
#   must stay under a third of the editor's budget of 3 million
#   instructions a keystroke (tests/bench/editor.sh), so that the grid,
#   the keystroke's own work (about 1 million) and the drawing fit.
# - 10^6 tolerance samples with their statistics: best and median of five
#   runs on every core, and on one; the median on every core must stay
#   under 1 s.  And the instructions per sample (callgrind, 10^5).
# BENCH_ROBUST names the benchmark binary (default build/bench-robust).
set -u
BIN=${BENCH_ROBUST:-build/bench-robust}
T=$(mktemp -d /tmp/truckdyn-bench.XXXXXX)
trap 'rm -rf "$T"' EXIT
rc=0

if [ ! -x "$BIN" ]; then
	echo "robust.sh: $BIN not built (make $BIN)" >&2
	exit 1
fi

if command -v valgrind >/dev/null 2>&1; then
	n=200
	valgrind --tool=callgrind --callgrind-out-file="$T/cg.out" \
	    --toggle-collect='recompute*' "$BIN" cases $n >/dev/null 2>"$T/log"
	total=$(sed -n 's/^summary: *\([0-9]*\).*/\1/p' "$T/cg.out")
	if [ -n "$total" ]; then
		per=$((total / n))
		echo "instructions per recompute of a 3 x 3 case grid: $per"
		if [ "$per" -ge 1000000 ]; then
			echo "robust.sh: a 3 x 3 grid costs more than a third of a keystroke's budget" >&2
			rc=1
		fi
	else
		echo "instructions per recompute: unknown (callgrind failed)"
		cat "$T/log" >&2
		rc=1
	fi
	n=100000
	valgrind --tool=callgrind --callgrind-out-file="$T/cg2.out" \
	    --toggle-collect='td_tol_run' "$BIN" sample $n >/dev/null 2>"$T/log"
	total=$(sed -n 's/^summary: *\([0-9]*\).*/\1/p' "$T/cg2.out")
	[ -n "$total" ] && echo "instructions per tolerance sample (3 tolerances, statistics included): $((total / n))"
else
	echo "instructions per recompute: not measured (no valgrind)"
fi

"$BIN" tolerance 1000000 >"$T/all" || rc=1
"$BIN" tolerance 1000000 1 >"$T/one" || rc=1
best=$(sed -n 's/^best: //p' "$T/all")
median=$(sed -n 's/^median: \([0-9.]*\) s$/\1/p' "$T/all")
echo "10^6 tolerance samples with statistics, every core: best $best, median $median s"
echo "10^6 tolerance samples with statistics, one thread: best $(sed -n 's/^best: //p' "$T/one"), median $(sed -n 's/^median: //p' "$T/one")"
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null)"
if [ -n "$median" ] && awk -v m="$median" 'BEGIN { exit !(m >= 1) }'; then
	echo "robust.sh: 10^6 samples took $median s (median), over 1 s" >&2
	rc=1
fi
exit $rc
