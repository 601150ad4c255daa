#!/bin/sh
# make fuzz: runs each fuzz target for SECONDS with libFuzzer.
#   sh tests/fuzz/run.sh SECONDS TARGET...
# Each target starts from its seeds (tests/fuzz/corpus/TARGET, never
# written) and keeps what it finds in build/fuzz/corpus/TARGET.  A crash,
# leak, timeout or sanitizer report is saved in tests/fuzz/artifacts/ and
# fails the run.  The last line of each target's log (executions,
# coverage) is printed and kept in build/fuzz/stats.
set -u
cd "$(dirname "$0")/../.."
top=$(pwd)
secs=$1
shift
# Absolute: the editor target changes folder when it starts.
out=$top/build/fuzz
art=$top/tests/fuzz/artifacts
seeds=$top/tests/fuzz/corpus
mkdir -p "$art"
: >"$out/stats"
failed=""
for t in "$@"; do
	# Inputs a little longer than the real ones: a preset of a few
	# kilobytes and a line past the 4096-character limit, CSV rows,
	# single arguments, key sequences.
	case $t in
	preset|roundtrip) max=12288 ;;
	csv_row) max=4096 ;;
	args|target|num) max=512 ;;
	lineedit) max=4096 ;;
	editor) max=1024 ;;
	design) max=64 ;;
	*) max=4096 ;;
	esac
	mkdir -p "$out/corpus/$t" "$seeds/$t"
	log=$out/$t.log
	echo "== fuzz $t: $secs s, inputs up to $max bytes"
	"$out/fuzz_$t" -max_total_time="$secs" -max_len="$max" -timeout=20 \
	    -rss_limit_mb=2048 -print_final_stats=1 \
	    -artifact_prefix="$art/$t-" "$out/corpus/$t" "$seeds/$t" \
	    >"$log" 2>&1
	rc=$?
	runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
	last=$(grep -E '^#[0-9]+[[:space:]]+(DONE|pulse|NEW|REDUCE|INITED)' "$log" | tail -n 1)
	cov=$(printf '%s\n' "$last" | sed -n 's/.*\(cov: [0-9]*\).*/\1/p')
	ft=$(printf '%s\n' "$last" | sed -n 's/.*\(ft: [0-9]*\).*/\1/p')
	corp=$(printf '%s\n' "$last" | sed -n 's/.*corp: \([0-9]*\)\/.*/\1/p')
	line="$t: ${runs:-?} executions in $secs s, ${cov:-cov: ?}, ${ft:-ft: ?}, corpus ${corp:-?} inputs"
	if [ "$rc" != 0 ] || grep -qE '^==[0-9]+==ERROR|runtime error:|LeakSanitizer|deadly signal' "$log"; then
		line="$line: FAILED (exit $rc)"
		failed="$failed $t"
		grep -E 'ERROR|SUMMARY|runtime error|Test unit written' "$log" | head -n 8
	fi
	echo "$line"
	echo "$line" >>"$out/stats"
done
echo "== fuzz summary"
cat "$out/stats"
if [ -n "$failed" ]; then
	echo "fuzz: failures in:$failed; reproducers in $art/" >&2
	echo "fuzz: replay one with build/fuzz/fuzz_TARGET FILE" >&2
	exit 1
fi
