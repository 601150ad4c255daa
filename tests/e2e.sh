#!/bin/sh
# End-to-end tests of the truckdyn binary: every option, every exit code,
# and the bad-input catalogue (tests/catalogue.tsv).
set -u
BIN=${TRUCKDYN:-./truckdyn}
JSONCHECK=${JSONCHECK:-build/jsoncheck}
SRC=$(cd "$(dirname "$0")/.." && pwd)
T=$(mktemp -d /tmp/truckdyn-e2e.XXXXXX)
trap 'chmod -R u+w "$T" 2>/dev/null; rm -rf "$T"' EXIT
# Each test sees only its own folders, never the user's.
export HOME="$T/home" XDG_DATA_HOME="$T/home/data" XDG_STATE_HOME="$T/home/state"
mkdir -p "$HOME"
unset NO_COLOR
pass=0
fail=0
tab=$(printf '\t')

ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }

# run ARGS...: runs the binary from the source folder; sets rc, out, err.
run() {
	(cd "$SRC" && "$BIN" "$@") >"$T/out" 2>"$T/err"
	rc=$?
}
# check NAME EXPECTED_RC [FRAGMENT [FILE]]: FRAGMENT must appear in FILE
# (default: stdout and stderr).
check() {
	name=$1 want=$2
	if [ "$rc" != "$want" ]; then
		bad "$name: exit $rc, expected $want; stderr: $(head -c 300 "$T/err")"
		return
	fi
	if [ $# -ge 3 ]; then
		if [ $# -ge 4 ]; then where=$4; else cat "$T/out" "$T/err" >"$T/both"; where=$T/both; fi
		if ! grep -qF -- "$3" "$where"; then
			bad "$name: '$3' not found in: $(head -c 400 "$where")"
			return
		fi
	fi
	ok
}
lines() { wc -l <"$1" | tr -d ' '; }

# ---- the catalogue ----
grep -v '^car_weight' "$SRC/presets/lightweight.truck" >"$T/bad.truck"
while IFS="$tab" read -r name want frag kind data; do
	case $name in '#'*|'') continue ;; esac
	f=$T/case
	case $kind in
	preset) sed "$data" "$SRC/presets/lightweight.truck" >"$f"; set -- --batch "$f" ;;
	raw) printf '%b' "$data" >"$f"; set -- --batch "$f" ;;
	bigline) { printf 'name = '; head -c "$data" /dev/zero | tr '\0' x; echo; } >"$f"
		set -- --batch "$f" ;;
	csv) printf '%b' "$data" >"$f"; set -- --table "$f" ;;
	args) eval "set -- $(printf '%s' "$data" | sed "s|@T|$T|g")" ;;
	*) bad "$name: unknown kind $kind"; continue ;;
	esac
	frag=$(printf '%s' "$frag" | sed "s|@F|$f|g; s|@T|$T|g")
	run "$@"
	check "catalogue $name" "$want" "$frag"
	# A bad row still gives an output row, marked as an error.
	if [ "$kind" = csv ] && [ "$want" = 65 ] && [ "$(lines "$T/out")" -gt 1 ]; then
		if grep -q ',error,error,error,error,,error,,,,$' "$T/out"; then ok; else bad "$name: no error row"; fi
	fi
done <"$SRC/tests/catalogue.tsv"

# Each key missing, and each key out of range, from the one declaration.
keys=$(cd "$SRC" && "$BIN" --batch --format csv | head -n 1 | cut -d, -f1-18 | tr , ' ')
[ "$(echo $keys | wc -w)" = 18 ] && ok || bad "18 keys in the CSV header"
for k in $keys; do
	sed "/^$k =/d" "$SRC/presets/lightweight.truck" >"$T/m.truck"
	run --batch "$T/m.truck"
	check "missing $k" 65 "$T/m.truck: missing 1 key: $k"
	sed "s/^$k = .*/$k = -1/" "$SRC/presets/lightweight.truck" >"$T/r.truck"
	run --batch "$T/r.truck"
	check "out of range $k" 65 "$k = -1 is out of range; allowed: "
done

# The man page's key table matches the declaration.
i=0
for k in $keys; do
	i=$((i + 1))
	grep -qF ".BR $k \" ($i)\"" "$SRC/man/truckdyn-preset.5" && ok ||
	    bad "truckdyn-preset.5 lacks key $k as item $i"
done

# The man page's key table matches the editor's key table.
if [ -n "${MANKEYS:-}" ]; then
	"$MANKEYS" >"$T/keys"
	while IFS= read -r row; do
		grep -qxF -- "$row" "$SRC/man/truckdyn.1" && ok || bad "truckdyn.1 lacks the key row: $row"
	done <"$T/keys"
	[ "$(lines "$T/keys")" -gt 15 ] && ok || bad "key table too short"
	# each input's allowed range, in the paragraph of its key
	"$MANKEYS" ranges | while IFS="$tab" read -r k allowed; do
		sed -n "/^\.BR $k \"/,/^\.TP/p" "$SRC/man/truckdyn-preset.5" |
		    grep -qxF -- "$allowed" || echo "$k: $allowed"
	done >"$T/ranges"
	[ ! -s "$T/ranges" ] && ok || bad "truckdyn-preset.5 lacks the ranges: $(cat "$T/ranges")"
else
	bad "MANKEYS not set: the man page key table is not checked"
fi

# An unreadable file: as root, permissions do not stop a read, so use a
# file whose read fails.
if [ "$(id -u)" = 0 ]; then
	run --batch /proc/self/mem
	check "unreadable file" 66 "/proc/self/mem: cannot read"
else
	cp "$SRC/presets/lightweight.truck" "$T/noread.truck"; chmod 000 "$T/noread.truck"
	run --batch "$T/noread.truck"
	check "unreadable file" 66 "noread.truck: cannot open: Permission denied"
fi

# ---- help, version, usage ----
run --help
check "--help" 0 "Usage: truckdyn [OPTIONS] [PRESET]"
run -h
check "-h" 0 "--sweep KEY=FROM:TO:N"
run --version
check "--version" 0 "truckdyn 1.0.0"
run --batch --self-test
check "usage hint" 64 "Try 'truckdyn --help' for more information."
(cd "$SRC" && "$BIN" </dev/null >"$T/out" 2>"$T/err"); rc=$?
check "editor without a terminal" 64 "use 'truckdyn --batch' for a report" "$T/err"

# ---- batch report ----
run --batch
check "text report" 0 "Hunting speed (mph)                                  67.437  linear critical speed"
for want in "1.178  ok (1.00-1.20 Hz)" "0.539  ok (0.45-0.65 Hz)" "118.268" \
    "linear critical speed of the uncoupled 2-DOF truck model" "Source: built-in" \
    "14. Roll vertical spring rate (lb/in/spring)" "1693.9"; do
	grep -qF -- "$want" "$T/out" && ok || bad "text report lacks '$want'"
done
run --batch presets/lightweight.truck
check "report of a preset file" 0 "Source: presets/lightweight.truck"
run --batch design-example
check "preset by bare name" 0 "90.238"
grep -qF "0.603  ok" "$T/out" && ok || bad "design example roll 0.603"
run --batch new-wheels.truck
check "preset by name with suffix" 0 "96.871"
mkdir -p "$XDG_DATA_HOME/truckdyn/presets"
sed 's/^wheel_base = .*/wheel_base = 90/' "$SRC/presets/lightweight.truck" >"$XDG_DATA_HOME/truckdyn/presets/mine.truck"
run --batch mine
check "preset from the user's folder" 0 "Source: $XDG_DATA_HOME/truckdyn/presets/mine.truck"

run --batch --set coning_ratio=0
check "stable at all speeds in words" 0 "none  stable at all speeds (linear model)"
run --batch --set level_valves=2 --set roll_spring_rate=100
check "unstable in roll in words" 0 "UNSTABLE: unstable in roll"
run --batch --set vertical_spring_rate=4000
check "band HIGH" 0 "1.476  HIGH (1.00-1.20 Hz)"
run --batch --set lateral_spring_rate=3600
check "--set changes the result" 0 "88.220"
run -s lateral_spring_rate=1 -s lateral_spring_rate=3600 --batch
check "later --set wins" 0 "88.220"

# JSON: parses, full precision, null for results that do not exist.
run --batch --format json
check "json" 0
"$JSONCHECK" results.hunting_mph results.roll_status results.hunting_status \
    results.vertical_band results.roll_band inputs.roll_spring_rate name <"$T/out" >"$T/j" 2>&1 &&
    [ "$(tr '\n' ' ' <"$T/j")" = "67.437466161861565 ok critical ok ok 1693.9000000000001 Table 1 lightweight truck " ] &&
    ok || bad "json values: $(cat "$T/j")"
run --batch --format json --set coning_ratio=0 --set level_valves=2 --set roll_spring_rate=100
"$JSONCHECK" results.hunting_mph results.roll_hz results.roll_band results.hunting_status <"$T/out" >"$T/j" 2>&1 &&
    [ "$(tr '\n' ' ' <"$T/j")" = "null null unstable stable " ] && ok || bad "json nulls: $(cat "$T/j")"
printf 'name = He said "hi" \\ back\ttab\n' >"$T/n.truck"
grep -v '^name' "$SRC/presets/lightweight.truck" >>"$T/n.truck"
run --batch --format json "$T/n.truck"
"$JSONCHECK" name <"$T/out" >"$T/j" 2>&1 && [ "$(cat "$T/j")" = "$(printf 'He said "hi" \\ back\ttab')" ] &&
    ok || bad "json string escapes: $(cat "$T/out" | head -c 200)"

run --batch --format csv
check "csv report" 0 "car_weight,truck_weight,"
[ "$(lines "$T/out")" = 2 ] && ok || bad "csv report has header and one row"
grep -q ',ok,critical,ok,ok,0.84296832702326[0-9]*,low,1.16896909349721[0-9]*,84.6115[0-9]*,,81.478[0-9]*$' "$T/out" && ok || bad "csv statuses"

# The locale never changes numbers.
if locale -a 2>/dev/null | grep -qi '^de_DE\.utf-\?8$'; then
	(cd "$SRC" && LC_ALL=de_DE.UTF-8 "$BIN" --batch --format csv) >"$T/de" 2>&1
	run --batch --format csv
	cmp -s "$T/de" "$T/out" && ok || bad "output differs under LC_ALL=de_DE.UTF-8"
	(cd "$SRC" && LC_ALL=de_DE.UTF-8 "$BIN" --batch --set roll_spring_rate=1693.9) >"$T/de" 2>&1 &&
	    grep -qF 1693.9 "$T/de" && ok || bad "decimal point read under de_DE"
else
	bad "locale de_DE.UTF-8 missing (.ci/deps check installs it)"
fi

# --write saves atomically, and reading back gives the same design.
run --batch --set lateral_spring_rate=3600 --write "$T/w.truck"
check "--write" 0 "88.220"
run --batch --format json "$T/w.truck"
"$JSONCHECK" inputs.lateral_spring_rate results.hunting_mph <"$T/out" | head -n 1 | grep -qx 3600 &&
    ok || bad "written preset"
ls -A "$T" | grep -q '^\.w\.truck\.' && bad "temporary file left" || ok
run --batch --write "$T/w.truck" "$T/w.truck"
check "read then write the same file" 0
cmp -s "$T/w.truck" "$SRC/presets/lightweight.truck" && bad "name kept" || ok
grep -q '^lateral_spring_rate = 3600$' "$T/w.truck" && ok || bad "value kept"

# A full disk while writing output.
(cd "$SRC" && "$BIN" --batch >/dev/full) 2>"$T/err"; rc=$?
check "stdout on a full disk" 74 "cannot write output: No space left on device" "$T/err"
# A closed pipe ends quietly.
( (cd "$SRC" && "$BIN" --sweep car_weight=1000:100000:200000 2>"$T/err"); echo $? >"$T/rc") | head -c 1 >/dev/null
rc=$(cat "$T/rc")
check "closed pipe" 74
[ -s "$T/err" ] && bad "closed pipe printed: $(cat "$T/err")" || ok
# and in --table mode, whose output is written row by row as input comes
awk 'BEGIN { print "wheel_base"; for (i = 0; i < 200000; i++) print 70 + i % 30 }' |
    ( (cd "$SRC" && "$BIN" --table - 2>"$T/err"); echo $? >"$T/rc") | head -c 1 >/dev/null
rc=$(cat "$T/rc")
check "closed pipe in --table" 74
[ -s "$T/err" ] && bad "closed pipe in --table printed: $(cat "$T/err")" || ok
# --batch | head -c1: the report may fit in the pipe before head closes
# it, so 0 or 74, but always quietly
( (cd "$SRC" && "$BIN" --batch 2>"$T/err"); echo $? >"$T/rc") | head -c 1 >/dev/null
rc=$(cat "$T/rc")
{ [ "$rc" = 0 ] || [ "$rc" = 74 ]; } && [ ! -s "$T/err" ] && ok || bad "--batch | head -c1: exit $rc, $(cat "$T/err")"
# a closed standard output
(cd "$SRC" && "$BIN" --batch >&- 2>"$T/err"); rc=$?
check "closed standard output" 74 "cannot write output" "$T/err"

# ---- --table ----
printf 'lateral_spring_rate,truck_weight\n2066,12000\n3600,11500\n' >"$T/t.csv"
run --table "$T/t.csv"
check "--table" 0
[ "$(lines "$T/out")" = 3 ] && ok || bad "--table rows"
sed -n 3p "$T/out" | grep -q '^71820,11500,.*,3600,.*,90.23' && ok || bad "--table values: $(sed -n 3p "$T/out")"
(cd "$SRC" && "$BIN" --table - new-wheels <"$T/t.csv") >"$T/out" 2>"$T/err"; rc=$?
check "--table from stdin with a PRESET" 0 ",0.025," "$T/out"
printf 'car_weight\n70000\nbad\n75000\n' >"$T/e.csv"
run --table "$T/e.csv"
check "--table goes on after a bad row" 65 "$T/e.csv:3: car_weight = 'bad'"
[ "$(lines "$T/out")" = 4 ] && ok || bad "--table keeps every row"
sed -n 4p "$T/out" | grep -q '^75000,.*,ok,critical,ok,ok,[0-9.]*,low,' && ok || bad "row after the bad one"
sed -n 3p "$T/out" | grep -q '^,12000,.*,,,,,error,error,error,error,,error,,,,$' && ok || bad "error row: $(sed -n 3p "$T/out")"
# The output of --sweep read back as a table gives the same results.
run --sweep wheel_base=70:100:7
cp "$T/out" "$T/s.csv"
run --table "$T/s.csv"
check "--table reads --sweep output" 0
cmp -s "$T/out" "$T/s.csv" && ok || bad "--table of --sweep output differs"
# A record holds at most 64 KiB: a longer one ends the run with its line
# named, and /dev/zero (no line end at all) does not grow without limit.
{ echo car_weight; echo 70000; head -c 70000 /dev/zero | tr '\0' 1; echo; echo 75000; } >"$T/long.csv"
run --table "$T/long.csv"
check "--table line over 64 KiB" 65 "$T/long.csv:3: line longer than 65536 bytes; reading stops here" "$T/err"
[ "$(lines "$T/out")" = 2 ] && ok || bad "--table rows before the long line: $(lines "$T/out")"
(cd "$SRC" && timeout 20 /usr/bin/time -f %M -o "$T/rss0" "$BIN" --table /dev/zero) >"$T/out" 2>"$T/err"; rc=$?
check "--table /dev/zero" 65 "/dev/zero:1: line longer than 65536 bytes" "$T/err"
[ "$(tail -n 1 "$T/rss0")" -lt 20000 ] && ok || bad "--table /dev/zero peak RSS $(tail -n 1 "$T/rss0") KiB"

# The held-in designs (tests/data/gen-designs.sh): today's output, byte for
# byte, messages included, in both units; and the same for --sweep.
same_as() { # same_as NAME FILE EXPECTED
	cmp -s "$2" "$3" && ok || bad "$1 differs from $3: $(cmp "$2" "$3" 2>&1 | head -c 200)"
}
run --table tests/data/designs.csv
check "--table on the held-in designs" 65
same_as "--table on the held-in designs" "$T/out" "$SRC/tests/data/designs.out"
same_as "--table messages on the held-in designs" "$T/err" "$SRC/tests/data/designs.err"
run --table tests/data/designs.csv --units si
same_as "--table --units si on the held-in designs" "$T/out" "$SRC/tests/data/designs-si.out"
run --sweep lateral_spring_rate=1000:5000:401
same_as "--sweep held-in" "$T/out" "$SRC/tests/data/sweep.out"
run --sweep coning_ratio=-0.01:0.2:211
same_as "--sweep held-in with errors" "$T/out" "$SRC/tests/data/sweep-errors.out"
same_as "--sweep held-in messages" "$T/err" "$SRC/tests/data/sweep-errors.err"
run --sweep wheel_diameter=600:800:201 --units si
same_as "--sweep --units si held-in" "$T/out" "$SRC/tests/data/sweep-si.out"
# Streaming: memory stays flat with the number of rows.
awk 'BEGIN { print "wheel_base"; for (i = 0; i < 200000; i++) print 70 + i % 30 }' >"$T/big.csv"
/usr/bin/time -f %M -o "$T/rss1" sh -c "cd '$SRC' && '$BIN' --table '$T/big.csv' >/dev/null"
awk 'BEGIN { print "wheel_base"; for (i = 0; i < 1000; i++) print 70 + i % 30 }' >"$T/small.csv"
/usr/bin/time -f %M -o "$T/rss2" sh -c "cd '$SRC' && '$BIN' --table '$T/small.csv' >/dev/null"
[ $(( $(tail -n 1 "$T/rss1") - $(tail -n 1 "$T/rss2") )) -lt 1024 ] && ok ||
    bad "--table memory grows with rows: $(tail -n 1 "$T/rss2") KiB -> $(tail -n 1 "$T/rss1") KiB"

# ---- --sweep ----
run --sweep lateral_spring_rate=1000:5000:5
check "--sweep" 0
[ "$(lines "$T/out")" = 6 ] && ok || bad "--sweep rows"
cut -d, -f15 "$T/out" | tr '\n' ' ' | grep -qx 'lateral_spring_rate 1000 2000 3000 4000 5000 ' && ok ||
    bad "--sweep values: $(cut -d, -f15 "$T/out" | tr '\n' ' ')"
run --sweep lateral_spring_rate=5000:1000:3
check "--sweep downwards" 0
cut -d, -f15 "$T/out" | tr '\n' ' ' | grep -qx 'lateral_spring_rate 5000 3000 1000 ' && ok || bad "--sweep downwards values"
run --sweep coning_ratio=0.05:0.05:1
check "--sweep of one point" 0 "67.4374661618"
run --sweep coning_ratio=-0.05:0.05:3
check "--sweep through invalid values" 65 "--sweep row 1: coning_ratio = -0.05 is out of range"
sed -n 2p "$T/out" | grep -q 'error,error,error,error,,error,,,,$' && ok || bad "--sweep error row"
sed -n 3p "$T/out" | grep -q ',stable,' && ok || bad "--sweep zero coning stable"
run --sweep yaw_damping=0:1e7:3 design-example
check "--sweep on a preset" 0 ",11500,"

# ---- design tools (issue: sensitivity, goal seeking, comparison, reports) ----
run --sensitivity --format csv
check "--sensitivity csv" 0
[ "$(head -n 1 "$T/out")" = "key,change,vertical_pct,roll_pct,hunting_pct,note" ] && ok || bad "sensitivity header"
[ "$(lines "$T/out")" = 37 ] && ok || bad "sensitivity rows: $(lines "$T/out")"
grep -q '^level_valves,=2,0,-8.64[0-9]*,0,""$' "$T/out" && grep -q '^level_valves,=4,' "$T/out" && ok ||
    bad "level valves rows: $(grep level_valves "$T/out")"
# the +10 % column against the notes' Table 2, to 0.05 percentage points
awk -F, 'BEGIN {
	split("car_weight:-4.65:-5.81:-0.14 truck_weight:0:0:-4.86 wheel_base:0:0:7.88 lateral_spring_rate:0:2.44:4.61 vertical_spring_spacing:0:6.40:0", rows, " ")
	for (i in rows) { split(rows[i], f, ":"); v[f[1]] = f[2]; r[f[1]] = f[3]; h[f[1]] = f[4] }
}
$2 == "+10%" && ($1 in v) {
	n++
	if ((($3 - v[$1]) ^ 2 > 0.0025) || (($4 - r[$1]) ^ 2 > 0.0025) || (($5 - h[$1]) ^ 2 > 0.0025)) bad++
}
END { exit !(n == 5 && bad == 0) }' "$T/out" && ok || bad "sensitivity +10% against Table 2"
run --sensitivity --step 5
check "--sensitivity text, 5 %" 0 "the 5 strongest levers on the hunting speed: wheel_base, truck_weight"
grep -q ' +5%' "$T/out" && ok || bad "5 % step rows"
run --sensitivity --format json --set level_valves=2 --set roll_spring_rate=440
check "--sensitivity json" 0
"$JSONCHECK" rows step_pct hunting_levers.0 <"$T/out" >"$T/j" 2>&1 &&
    [ "$(tr '\n' ' ' <"$T/j")" = "array 36 10 wheel_base " ] && ok || bad "sensitivity json: $(cat "$T/j")"
grep -q '"roll_pct": null' "$T/out" && grep -q 'unstable in roll' "$T/out" && ok ||
    bad "sensitivity json: empty cell with its note"

run --solve lateral_spring_rate --target 'hunting_mph>=90'
check "--solve" 0 "Target hunting_mph >= 90: lateral_spring_rate 2066 -> 3747.84"
grep -q "Hunting speed (mph) *90.000" "$T/out" && ok || bad "solved hunting speed shown"
run --solve lateral_spring_rate --target hunting_mph=90 --format json --write "$T/solved.truck"
check "--solve json" 0
"$JSONCHECK" solve.key solve.value results.hunting_mph results.roll_band <"$T/out" >"$T/j" &&
    awk 'NR == 1 && $0 != "lateral_spring_rate" { exit 1 } NR == 3 && ($1 - 90 > 0.001 || 90 - $1 > 0.001) { exit 1 }
	NR == 4 && $0 != "ok" { exit 1 }' "$T/j" && ok || bad "--solve json: $(cat "$T/j")"
v=$(sed -n 2p "$T/j")
grep -q "^lateral_spring_rate = $v\$" "$T/solved.truck" && ok || bad "--solve --write saved $v"
run --solve truck_weight --target 'hunting_mph>=60'
check "--solve already met" 0 "Target hunting_mph >= 60 is already met: truck_weight stays 12000"
run --solve lateral_spring_rate --target roll_hz=0.6 design-example
check "--solve roll on a preset" 0 "0.600  ok"

run --compare lightweight design-example
check "--compare" 0 "truck_weight                          12000 -> 11500              -4.17%  lb/truck"
grep -q "hunting_mph (mph) *67.437 *90.238 *+22.800 *+33.81%  critical -> critical" "$T/out" && ok || bad "compare hunting"
grep -q "hunting_margin *0.843 *1.128 .* low -> ok" "$T/out" && ok || bad "compare margin"
run --compare lightweight lightweight
check "--compare identical" 0 "(none: the inputs and limits are the same)"
run --compare --format csv lightweight design-example
check "--compare csv" 0 "input,lateral_spring_rate,2066,3600,1534,"
grep -q '^result,roll_hz,0.53858[0-9]*,0.60251[0-9]*,0.0639[0-9]*,11.87[0-9]*,ok,ok$' "$T/out" && ok || bad "compare csv result"
run --compare --format json lightweight design-example
"$JSONCHECK" inputs.0.key inputs.1.b results.3.name results.3.b_state <"$T/out" >"$T/j" 2>&1 &&
    [ "$(tr '\n' ' ' <"$T/j")" = "truck_weight 3600 hunting_mph critical " ] && ok || bad "compare json: $(cat "$T/j")"

run --batch --format markdown design-example
check "markdown report" 0 "# Design example: stiffer lateral springs, lighter truck"
# Tables well formed: a header, a separator with as many cells, rows alike.
awk '
/^\|/ {
	n = gsub(/\|/, "|")
	if (!intable) { intable = 1; cols = n; row = 0 }
	row++
	if (n != cols) { print "row " NR " has " n - 1 " cells, header " cols - 1; bad = 1 }
	if (row == 2 && $0 !~ /^(\| *:?-+:? *)+\|$/) { print "no separator at " NR; bad = 1 }
	next
}
{ if (intable && row < 3) { print "table without rows at " NR; bad = 1 } intable = 0 }
END { exit bad }' "$T/out" && ok || bad "markdown tables malformed"
[ "$(grep -c '^|---' "$T/out")" = 3 ] && ok || bad "markdown: three tables"
for want in "| 1 | Total car weight | \`car_weight\` | 71820 | lb |" "| Hunting speed, linear critical speed (mph) | 90.238 | above 80 mph | ok |" \
    "| Roll natural frequency (Hz) | 0.603 | 0.45–0.65 Hz | ok |" "| **\`wheel_base\`** | +10% |" "## Model"; do
	grep -qF -- "$want" "$T/out" && ok || bad "markdown lacks '$want'"
done

# ---- stability in depth: onset, wavelengths, bands, locus, plots ----
run --batch --format json
"$JSONCHECK" results.onset_hz results.wavelength_ft results.restabilize_mph \
    results.kinematic_wavelength_ft <"$T/out" >"$T/j" &&
    awk 'NR == 1 && ($1 < 1.1685 || $1 >= 1.1695) { exit 1 } NR == 3 && $0 != "null" { exit 1 }' "$T/j" &&
    ok || bad "onset and wavelengths in JSON: $(cat "$T/j")"
run --batch
check "onset in the report" 0 "6. Hunting frequency at onset (Hz)                       1.169"
grep -q "8. Kinematic wavelength, rigid truck (ft) *81.479" "$T/out" && ok || bad "kinematic wavelength"
run --batch "$SRC/tests/data/band.truck"
check "unstable speed band" 0 "Stable again above (mph)                            140.431  unstable from 2.234 to 140.431 mph"
run --batch --format csv "$SRC/tests/data/band.truck"
grep -q ',2.2337[0-9]*,.*,140.431[0-9]*,' "$T/out" && ok || bad "restabilize_mph in CSV"
run --batch --set coning_ratio=0 --format json
"$JSONCHECK" results.onset_hz results.kinematic_wavelength_ft <"$T/out" | tr '\n' ' ' | grep -qx 'null null ' &&
    ok || bad "no onset, no kinematic wavelength without coning"

run --locus 60:80:3
check "--locus" 0 "speed_mph,mode,real,imag,frequency_hz,damping_ratio"
[ "$(lines "$T/out")" = 13 ] && ok || bad "--locus: four eigenvalues a speed"
awk -F, 'NR > 1 && $2 == "hunting" && $4 > 0 { s[$1] = $3 }
END { exit !(s[60] < 0 && s[70] > 0 && s[80] > 0) }' "$T/out" && ok || bad "--locus hunting pair crosses"
grep -q '^60,lateral,' "$T/out" && grep -q '^60,yaw,' "$T/out" && ok || bad "--locus mode names"
run --locus 1:500:250 --set lateral_damping=20000 --set yaw_damping=2e7
check "--locus heavy damping" 0
awk -F, 'NR > 1 && $3 >= 0 { n++ } END { exit n > 0 }' "$T/out" && ok || bad "heavy damping crosses somewhere"

run --plot "$T/plots" --plot-input wheel_base --plot-output roll_hz
check "--plot" 0 "$T/plots/damping.svg"
for f in damping roll_hz-vs-wheel_base; do
	xmllint --noout "$T/plots/$f.svg" 2>"$T/x" && ok || bad "$f.svg is not well-formed XML: $(cat "$T/x")"
done
grep -q 'critical 67.4 mph' "$T/plots/damping.svg" && grep -q 'maximum 80 mph' "$T/plots/damping.svg" &&
    ok || bad "damping plot marks"
grep -q 'band 0.45 Hz' "$T/plots/roll_hz-vs-wheel_base.svg" && grep -q '<circle' "$T/plots/roll_hz-vs-wheel_base.svg" &&
    ok || bad "output plot band lines and mark"
run --plot "$T/plots2"
check "--plot defaults" 0 "$T/plots2/hunting_mph-vs-lateral_spring_rate.svg"
ls -A "$T/plots2" | grep -q '^\.' && bad "--plot left a temporary file" || ok

# ---- SI units ----
run --batch --units si
check "--units si report" 0 " 8. Wheel diameter (mm)                                   711.2  wheel_diameter"
for want in " 1. Total car weight (kg)                                 32577" \
    "Hunting speed (km/h)                                108.530" "Distance, car C.G. to roll centre (mm)             3003.995" \
    "Hunting wavelength at onset (m)" "16. Yaw spring rate (N·m/rad/truck)"; do
	grep -qF -- "$want" "$T/out" && ok || bad "SI report lacks '$want'"
done
run --batch --units si --format json
"$JSONCHECK" units results.hunting_kmh results.roll_center_mm limits.max_speed_kmh inputs.wheel_diameter <"$T/out" >"$T/j" &&
    awk 'NR == 1 && $0 != "si" { exit 1 } NR == 2 && ($1 - 67.43746616186156 * 1.609344) ^ 2 > 1e-20 { exit 1 }
	NR == 3 && ($1 - 118.26753304736789 * 25.4) ^ 2 > 1e-18 { exit 1 } NR == 4 && $1 != 128.74752 { exit 1 }' "$T/j" &&
    ok || bad "SI JSON: $(cat "$T/j")"
grep -q '"hunting_mph"' "$T/out" && bad "SI JSON still names hunting_mph" || ok
run --batch --format json
"$JSONCHECK" units <"$T/out" | grep -qx us && ok || bad "JSON says units us"
run --batch --units si --format csv
head -n 1 "$T/out" | grep -q '^car_weight (kg),truck_weight (kg),.*,coning_ratio,level_valves,.*,yaw_damping (N·m·s/rad),vertical_hz,roll_hz,roll_center_mm,hunting_kmh,' &&
    ok || bad "SI CSV header: $(head -n 1 "$T/out")"
# the SI CSV read back by --table gives the same results (to 1e-12: an SI
# decimal cannot always hold a value in inches exactly)
cp "$T/out" "$T/si.csv"
run --table "$T/si.csv" --units si
check "--table reads SI CSV" 0
[ "$(head -n 1 "$T/out")" = "$(head -n 1 "$T/si.csv")" ] && ok || bad "SI CSV header changed"
paste -d, "$T/out" "$T/si.csv" | awk -F, 'NR == 2 { n = NF / 2
	for (i = 1; i <= n; i++) if ($i != $(i + n) && (($i - $(i + n)) / $(i + n)) ^ 2 > 1e-24) bad++ }
	END { exit bad > 0 }' && ok || bad "SI CSV round trip differs"
run --table "$T/si.csv"
check "--table of SI CSV in US output" 0 ",67.4374661618"
# Table 1 through an SI preset and back
run --batch --units si --write "$T/si.truck"
check "--units si --write" 0
grep -q '^units = si$' "$T/si.truck" && grep -q '^wheel_diameter = 711.2 mm$' "$T/si.truck" &&
    grep -q '^car_weight = 32577.0040134 kg$' "$T/si.truck" && ok || bad "SI preset: $(grep -v '^#' "$T/si.truck" | head -8)"
run --batch --format json "$T/si.truck"
# the same results to 1e-9 (the SI file holds 12-digit SI values)
"$JSONCHECK" results.hunting_mph results.roll_hz results.vertical_hz units <"$T/out" >"$T/j" &&
    awk 'function off(a, b) { return (a - b) / b > 1e-9 || (b - a) / b > 1e-9 }
	NR == 1 && off($1, 67.43746616186156) { exit 1 } NR == 2 && off($1, 0.5385833870856537) { exit 1 }
	NR == 3 && off($1, 1.1783957552964588) { exit 1 } NR == 4 && $0 != "us" { exit 1 }' "$T/j" &&
    ok || bad "results through SI: $(cat "$T/j")"
run --batch --write "$T/si2.truck" "$T/si.truck"
cmp -s "$T/si.truck" "$T/si2.truck" && ok || bad "reading then writing an SI preset changed it"
run --batch --units us --write "$T/us.truck" "$T/si.truck"
sed -n '/^[a-z]/p' "$T/us.truck" | grep -v '^name\|^desc' >"$T/us.vals"
sed -n '/^[a-z]/p' "$SRC/presets/lightweight.truck" | grep -v '^name\|^desc' >"$T/t1.vals"
cmp -s "$T/us.vals" "$T/t1.vals" && ok || bad "Table 1 through SI and back differs: $(diff "$T/t1.vals" "$T/us.vals" | head -5)"
run --sweep wheel_diameter=700:720:3 --units si
check "--sweep in SI" 0 "wheel_diameter (mm)"
cut -d, -f8 "$T/out" | tr '\n' ' ' | grep -qx 'wheel_diameter (mm) 700 710 720 ' && ok || bad "SI sweep values"
run --batch --set 'wheel_diameter=711.2 mm'
check "--set with a unit" 0 " 8. Wheel diameter (in)                                      28  wheel_diameter"
run --batch --units si --set wheel_diameter=711.2
check "--set bare number in --units si" 0 " 8. Wheel diameter (mm)                                   711.2"
run --solve lateral_spring_rate --target 'hunting_kmh>=145' --units si
check "--solve with an SI target" 0 "Target hunting_kmh >= 145: lateral_spring_rate 361.8120416 -> 657.79877"

# ---- self-test ----
run --self-test
check "--self-test" 0 " 0 failed"
grep -q '^FAIL' "$T/out" && bad "self-test has a failing line" || ok

echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
