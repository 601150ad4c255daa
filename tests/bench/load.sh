#!/bin/sh
# make bench: peak memory of --table and --sweep at 10^4 and 10^7 rows,
# which must be the same (flat).  The --table input is made on the fly
# by awk and piped into `--table -`, so no large file is written; the
# output goes to /dev/null.  Peak RSS by /usr/bin/time.
#   TRUCKDYN=./truckdyn sh tests/bench/load.sh
set -eu
bin=${TRUCKDYN:-./truckdyn}
tmp=$(mktemp /tmp/truckdyn-load.XXXXXX)
trap 'rm -f "$tmp"' EXIT
for rows in 10000 10000000; do
	# Every row a different design: three inputs vary.
	awk -v n="$rows" 'BEGIN {
		print "wheel_base,lateral_spring_rate,coning_ratio"
		for (i = 0; i < n; i++)
			printf "%d,%d,%.3f\n", 70 + i % 30, 1000 + i % 4000, 0.01 + (i % 90) / 1000
	}' | /usr/bin/time -f '%M' -o "$tmp" "$bin" --table - >/dev/null
	echo "$rows $(tail -n 1 "$tmp")" >>"$tmp.table"
	/usr/bin/time -f '%M' -o "$tmp" "$bin" --sweep "lateral_spring_rate=1000:5000:$rows" >/dev/null
	echo "$rows $(tail -n 1 "$tmp")" >>"$tmp.sweep"
done
for mode in table sweep; do
	awk -v mode="$mode" '{ r[NR] = $1; m[NR] = $2 } END {
		printf "--%s peak RSS: %d KiB at %d rows, %d KiB at %d rows\n", mode, m[1], r[1], m[2], r[2]
		printf "  target flat (within 1 MiB): %s\n", (m[2] - m[1] <= 1024 ? "ok" : "MISSED")
	}' "$tmp.$mode"
	rm -f "$tmp.$mode"
done
