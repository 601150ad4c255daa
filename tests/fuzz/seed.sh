#!/bin/sh
# Regenerates the fuzz seeds in tests/fuzz/corpus/: the real presets, the
# cases of tests/catalogue.tsv applied as tests/e2e.sh applies them, the
# output of --sweep, and a few made by hand.  The generated files are
# committed; run this again after changing the catalogue or the presets.
#   TRUCKDYN=./truckdyn sh tests/fuzz/seed.sh
set -eu
SRC=$(cd "$(dirname "$0")/../.." && pwd)
BIN=${TRUCKDYN:-$SRC/truckdyn}
C=$SRC/tests/fuzz/corpus
LW=$SRC/presets/lightweight.truck
tab=$(printf '\t')
[ -x "$BIN" ] || { echo "seed.sh: no truckdyn binary at $BIN (make first)" >&2; exit 1; }
for t in preset roundtrip csv_row args lineedit editor design num; do
	rm -rf "${C:?}/$t"
	mkdir -p "$C/$t"
done

# A preset seed goes to both preset targets.
preset_seed() { # NAME, text on stdin
	cat >"$C/preset/$1"
	cp "$C/preset/$1" "$C/roundtrip/$1"
}
for p in "$SRC"/presets/*.truck; do
	preset_seed "preset-$(basename "$p" .truck)" <"$p"
done

# The Table 1 truck written in SI, with its units = si line and suffixes.
"$BIN" --batch --units si --write "$C/preset/preset-si" >/dev/null
cp "$C/preset/preset-si" "$C/roundtrip/preset-si"
printf 'hunting_kmh>=145' >"$C/args/target-si"
printf '10:120:111' >"$C/args/locus"

# The catalogue: preset, raw and bigline cases as presets, csv cases as
# tables, the --set and --sweep values of the args cases as arguments.
while IFS="$tab" read -r name want frag kind data; do
	case $name in '#'*|'') continue ;; esac
	case $kind in
	preset) sed "$data" "$LW" | preset_seed "cat-$name" ;;
	raw) printf '%b' "$data" | preset_seed "cat-$name" ;;
	bigline)
		[ "$data" -le 8192 ] || continue # longer than the targets take
		{ printf 'name = '; head -c "$data" /dev/zero | tr '\0' x; echo; } |
		    preset_seed "cat-$name" ;;
	csv) printf '%b' "$data" >"$C/csv_row/cat-$name" ;;
	args)
		eval "set -- $data"
		i=0
		while [ $# -gt 0 ]; do
			case $1 in
			--set|-s|--sweep|--locus|--target)
				if [ $# -ge 2 ]; then
					i=$((i + 1))
					printf '%s' "$2" >"$C/args/cat-$name-$i"
					shift
				fi ;;
			esac
			shift
		done ;;
	esac
done <"$SRC/tests/catalogue.tsv"

# Hand-made presets: every number notation the reader takes, UTF-8 and
# tabs in the text, a [limits] section, the longest name.
{
	printf 'name = \303\251t\303\251\tvoiture \342\200\223 ok\n'
	printf 'description = %0255d\n' 0
	sed -e 's/^car_weight = .*/car_weight = 7.182e4/' \
	    -e 's/^coning_ratio = .*/coning_ratio = .05/' \
	    -e 's/^yaw_damping = .*/yaw_damping = +761000./' \
	    -e 's/^lateral_damping = .*/lateral_damping = 0e0/' \
	    -e 's/^track_gauge = .*/track_gauge =\t59\t/' \
	    -e '/^name\|^description/d' "$LW"
} | preset_seed hand-notations
{ cat "$LW"; printf '\n[limits]\nvertical_hz_min = 0.9\nroll_hz_max = 0.7\n'; } |
    preset_seed hand-limits
{ printf 'name = %0255d\n' 0; grep -v '^name' "$LW"; } | preset_seed hand-longest-name
sed 's/^\(car_weight\|yaw_spring_rate\) = .*/\1 = 1e-300/' "$LW" | preset_seed hand-tiny

# Tables: --sweep output read back, quoting, result columns, blanks.
"$BIN" --sweep wheel_base=70:100:4 >"$C/csv_row/sweep-output"
printf 'car_weight,"truck_weight"," coning_ratio "\n"71820",12000,0.05\n70000,"1""2",x\n\n1,2,3\n' \
    >"$C/csv_row/hand-quotes"
printf 'level_valves,hunting_mph,roll_status\n2,,\n4,1,ok\n3.0,x,y\n' >"$C/csv_row/hand-results"
printf '\357\273\277yaw_spring_rate\r\n0\r\n1e18\r\n1e19\r\n-0\r\n' >"$C/csv_row/hand-extremes"

# Arguments.
for a in car_weight=70000 coning_ratio=0 level_valves=4 yaw_damping=1e18 \
    'lateral_spring_rate= 3600 ' 'car_weight=1e-320' =5 'car_weight==1' \
    'wheel_base=70:100:7' 'coning_ratio=0.1:0:5' 'car_weight=5:5:1' \
    'yaw_damping=0:1e18:1000000000000' 'track_gauge=1:2:18446744073709551616' \
    'truck_weight=-1e300:1e300:3' 'wheel_base=1e308:-1e308:4' 'a=b:c:d:e'; do
	printf '%s' "$a" >"$C/args/hand-$(printf '%s' "$a" | tr -c 'a-z0-9=.:-' _)"
done

# Numbers: the fast path's edges, the notations a cell may hold, texts
# that strtod takes but the reader does not; each is also a double by
# its first 8 bytes.
for a in 0 2066 1693.9 -0 +.5 5. 1e22 1e23 9007199254740992 9007199254740993 \
    4503599627370497.5 0.1e-22 1.7976931348623159e308 4.9406564584124654e-324 \
    2.2250738585072011e-308 0x1p3 ' 12 ' '1e' nan Infinity 1,5 \
    000000000000000000000000000012.5e-1 123456789012345678901234567890e-10; do
	printf '%s' "$a" >"$C/num/hand-$(printf '%s' "$a" | tr -c 'a-zA-Z0-9.+-' _)"
done
printf '\000\000\000\000\000\000\360\077' >"$C/num/hand-double-one"
printf '\000\000\000\000\000\000\220\103' >"$C/num/hand-double-2p58"
printf '\001\000\000\000\000\000\000\000' >"$C/num/hand-double-subnormal"
printf '\377\377\377\377\377\377\357\177' >"$C/num/hand-double-max"

# The line editor: op bytes (op % 12) and three argument bytes each.
# 7 types printable ASCII, 8 any code point, 9 sets text, 10 writes it out.
printf '\007\000\000\061\007\000\000\062\000\000\000\000\004\000\000\000\012\000\000\010' \
    >"$C/lineedit/hand-type-move-delete"
printf '\011\000\000\011\303\251\344\270\255\360\237\230\200\377\012\000\000\100\013\000\000\005' \
    >"$C/lineedit/hand-set-utf8-scroll"
printf '\010\000\116\055\010\001\366\000\010\000\003\001\006\000\000\000\012\001\000\003' \
    >"$C/lineedit/hand-wide-kill"

# The editor: the first byte picks the start (bit 0: a file, bit 1: by
# absolute path, bit 2: modified); then a byte a key: ASCII as itself,
# \r Enter, \033 Esc, \177 Backspace, \200.. the arrows and F-keys in
# enum td_key order (\200 Up, \201 Down, \202 Left, \203 Right, \213
# Esc, \215 F1, \216 F2, \217 F3).
printf '\001jjjj\r3600\rs' >"$C/editor/hand-edit-save"
printf '\000S\025new.truck\r' >"$C/editor/hand-save-as"
printf '\003o\201\201\r' >"$C/editor/hand-open-picker"
printf '\005q' >"$C/editor/hand-quit-asks"
printf '\001jjjjjjjjjjj\203\203\202uu\022\022' >"$C/editor/hand-valves-undo"
printf '\000\r1e999\r\033-5\r\377\000\000\077?' >"$C/editor/hand-bad-values"
printf '\001o\201\r\r' >"$C/editor/hand-open-bad"
printf '\000jj\r\177\177\177\177\17711999\r' >"$C/editor/hand-unsprung"
n=$(find "$C" -type f | wc -l)
echo "seed.sh: $n seeds in $C"

# Designs at the corners of the allowed range and in between: two bytes
# a position per input, then three bytes of "0 where allowed" bits.
design_seed() { # NAME BYTE-FOR-POSITIONS BYTE-FOR-ZERO-BITS
	{ i=0; while [ $i -lt 36 ]; do printf "\\$2"; i=$((i + 1)); done
	  printf "\\$3\\$3\\$3"; } >"$C/design/$1"
}
design_seed low 000 000
design_seed low-zero 000 377
design_seed high 377 000
design_seed middle 200 000
design_seed quarter 100 125
