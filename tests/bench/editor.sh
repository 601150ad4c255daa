#!/bin/sh
# The editor's speed: instructions per keystroke (recalculation and
# redraw at 120x40, counted by callgrind) and the time to the first full
# frame (best of five runs).  Usage: editor.sh [EDITS]; BENCH_KEYS names
# the benchmark binary (default build/bench-keys).
set -u
BIN=${BENCH_KEYS:-build/bench-keys}
EDITS=${1:-200}
T=$(mktemp -d /tmp/truckdyn-bench.XXXXXX)
trap 'rm -rf "$T"' EXIT

if [ ! -x "$BIN" ]; then
	echo "editor.sh: $BIN not built (make $BIN)" >&2
	exit 1
fi

best=""
for i in 1 2 3 4 5; do
	ms=$("$BIN" "$EDITS" | sed -n 's/^first frame: \([0-9.]*\) ms$/\1/p')
	best=$(awk -v a="$ms" -v b="${best:-$ms}" 'BEGIN { print (a < b ? a : b) }')
done
keys=$("$BIN" "$EDITS" | sed -n 's/^keystrokes: //p')

if command -v valgrind >/dev/null 2>&1; then
	valgrind --tool=callgrind --callgrind-out-file="$T/cg.out" \
	    --toggle-collect='run_session*' "$BIN" "$EDITS" >/dev/null 2>"$T/log"
	total=$(sed -n 's/^summary: *\([0-9]*\).*/\1/p' "$T/cg.out")
	if [ -n "$total" ] && [ "$keys" -gt 0 ]; then
		echo "instructions per keystroke: $((total / keys))"
	else
		echo "instructions per keystroke: unknown (callgrind failed)"
		cat "$T/log" >&2
	fi
else
	echo "instructions per keystroke: not measured (no valgrind)"
fi
echo "first frame: $best ms"
