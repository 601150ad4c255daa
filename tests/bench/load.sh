#!/bin/sh
# make bench: peak memory of --table at 10^4 and 10^7 rows.  The CSV is
# made on the fly by awk and piped into `--table -`, so no large file is
# written; the output goes to /dev/null.  Memory must stay flat: the two
# peaks are printed side by side.
set -eu
bin=${TRUCKDYN:-./truckdyn}
tmp=$(mktemp /tmp/truckdyn-load.XXXXXX)
trap 'rm -f "$tmp"' EXIT
for rows in 10000 10000000; do
	start=$(date +%s.%N)
	# Every row a different design: three inputs vary.
	awk -v n="$rows" 'BEGIN {
		print "wheel_base,lateral_spring_rate,coning_ratio"
		for (i = 0; i < n; i++)
			printf "%d,%d,%.3f\n", 70 + i % 30, 1000 + i % 4000, 0.01 + (i % 90) / 1000
	}' | /usr/bin/time -f '%M' -o "$tmp" "$bin" --table - >/dev/null
	end=$(date +%s.%N)
	awk -v r="$rows" -v s="$start" -v e="$end" -v m="$(tail -n 1 "$tmp")" 'BEGIN {
		printf "--table %8d rows: peak RSS %6d KiB, %5.1f s, %9.0f rows/s\n", r, m, e - s, r / (e - s) }'
done
