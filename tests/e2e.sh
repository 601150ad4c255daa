#!/bin/sh
# End-to-end tests of the truckdyn binary: every option, every exit code,
# and the bad-input catalogue (tests/catalogue.tsv).  The tests are in
# tests/e2e/, a file a topic, run in the order of their names in this one
# shell with the helpers of tests/e2e/lib.sh; a new topic is a new file.
#   sh tests/e2e.sh [TOPIC...]   e.g. "sh tests/e2e.sh 40-table" runs one
set -u
E2E=$(cd "$(dirname "$0")" && pwd)/e2e
. "$E2E/lib.sh"

if [ $# -gt 0 ]; then
	for t in "$@"; do
		[ -f "$E2E/${t%.sh}.sh" ] || { bad "no topic $t in $E2E"; continue; }
		. "$E2E/${t%.sh}.sh"
	done
else
	for t in "$E2E"/[0-9]*.sh; do
		. "$t"
	done
fi

echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
