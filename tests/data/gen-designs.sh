#!/bin/sh
# How tests/data/designs.csv and the --table and --sweep output on it
# were made, before the number reader and writer were rewritten.  The
# files are committed, and tests/e2e.sh compares the program's output
# with them byte for byte: they are made again only by a change that is
# a fix (or a change of ranges or messages), which its commit names.
# Rows whose results were not finite (extreme inputs at the edge of the
# allowed range) are left out: those results are to be refused, not
# kept.  Then the first 2 000 are kept.
#   sh tests/data/gen-designs.sh ./truckdyn
set -eu
bin=$1
d=$(dirname "$0")
t=$(mktemp)
trap 'rm -f "$t"' EXIT
awk -f "$d/gen-designs.awk" >"$t"
"$bin" --table "$t" 2>/dev/null | awk -F, -v src="$t" '
	NR == FNR { out[FNR] = $0; next }
	FNR == 1 || (out[FNR] !~ /(^|,)-?(inf|nan)(,|$)/ && kept++ < 2000)
' - "$t" >"$d/designs.csv"
"$bin" --table "$d/designs.csv" >"$d/designs.out" 2>"$d/designs.err" || true
"$bin" --table "$d/designs.csv" --units si >"$d/designs-si.out" 2>/dev/null || true
# --sweep: valid rows, error rows and stable designs, in both units.
"$bin" --sweep lateral_spring_rate=1000:5000:401 >"$d/sweep.out"
"$bin" --sweep coning_ratio=-0.01:0.2:211 >"$d/sweep-errors.out" 2>"$d/sweep-errors.err" || true
"$bin" --sweep wheel_diameter=600:800:201 --units si >"$d/sweep-si.out"
