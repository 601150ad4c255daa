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

# ---- self-test ----
run --self-test
check "--self-test" 0 " 0 failed"
grep -q '^FAIL' "$T/out" && bad "self-test has a failing line" || ok

echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
