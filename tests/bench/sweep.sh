#!/bin/sh
# make bench: --sweep throughput into /dev/null and its peak memory.
set -eu
bin=${TRUCKDYN:-./truckdyn}
for rows in 10000 1000000; do
	start=$(date +%s.%N)
	/usr/bin/time -f '%M' -o /tmp/truckdyn-bench.$$ \
		"$bin" --sweep "lateral_spring_rate=1000:5000:$rows" >/dev/null
	end=$(date +%s.%N)
	rss=$(cat /tmp/truckdyn-bench.$$)
	awk -v r="$rows" -v s="$start" -v e="$end" -v m="$rss" 'BEGIN {
		printf "--sweep %8d rows: %9.0f rows/s, peak RSS %d KiB\n", r, r / (e - s), m }'
done
rm -f /tmp/truckdyn-bench.$$
