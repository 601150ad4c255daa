# End-to-end tests (tests/e2e.sh runs this file; the helpers are in lib.sh):
# designs changed on the command line: --compare's baseline, --name and
# --description, the overrides said in every report, numbers for people
# in text and in full in JSON, the Markdown reports, SI for --locus and
# --plot, and --write's target checked before anything is printed.
# ---- --compare: the changes go to B ----
run --compare lightweight design-example --set lateral_spring_rate=2066
check "--compare A B --set changes B" 0 "  truck_weight                          12000 -> 11500"
grep -q "lateral_spring_rate" "$T/out" | grep -v "^B:" && bad "--set changed A too" || ok
grep -qxF "B: Design example: stiffer lateral springs, lighter truck (presets/design-example.truck, with lateral_spring_rate=2066)" "$T/out" &&
    ok || bad "B's source line: $(grep '^B:' "$T/out")"
grep -qxF "A: Table 1 lightweight truck (presets/lightweight.truck)" "$T/out" && ok ||
    bad "A's source line: $(grep '^A:' "$T/out")"
run --compare lightweight --set lateral_spring_rate=3600 --set truck_weight=11500
check "--compare A --set: A with A changed" 0 "  lateral_spring_rate                    2066 -> 3600"
grep -qF "(none: the inputs and limits are the same)" "$T/out" && bad "A and A changed are the same" || ok
grep -q "hunting_mph (mph) *67.437 *90.238 " "$T/out" && ok || bad "A with A changed: the design example's hunting speed"
run --compare --set lateral_spring_rate=3600
check "--compare with no preset: the built-in design" 0 "A: Table 1 lightweight truck (built-in)"
run --compare lightweight lightweight --name Renamed
check "--name goes to B" 0 "B: Renamed (presets/lightweight.truck)"

# ---- --name and --description ----
run --batch --name "  Test truck  " --description "Table 1 with a name"
check "--name in the report" 0 "Test truck"
[ "$(head -n 2 "$T/out")" = "Test truck
Table 1 with a name" ] && ok || bad "name and description lines: $(head -n 2 "$T/out")"
run --batch --name "Änderung" --set wheel_base=80 --write "$T/named.truck"
check "--name with --write" 0
grep -qx "name = Änderung" "$T/named.truck" && grep -qx "wheel_base = 80" "$T/named.truck" && ok ||
    bad "the saved preset lacks its name: $(head -n 5 "$T/named.truck")"
run --batch --format json --name 'quote " and \ backslash'
"$JSONCHECK" name <"$T/out" >"$T/j" 2>&1 && [ "$(cat "$T/j")" = 'quote " and \ backslash' ] && ok ||
    bad "--name in JSON: $(head -c 200 "$T/out")"

# ---- every report says what was changed ----
src="Source: presets/lightweight.truck, with lateral_spring_rate=3600, truck_weight=11500"
set -- --set lateral_spring_rate=3600 --set truck_weight=11500 lightweight
run --batch "$@"
check "text report: the overrides" 0 "$src"
run --batch --format markdown "$@"
check "Markdown report: the overrides" 0 'Source: presets/lightweight.truck, with lateral\_spring\_rate=3600, truck\_weight=11500.'
run --sensitivity "$@"
check "--sensitivity: the overrides" 0 "$src"
run --sensitivity --format markdown "$@"
check "--sensitivity as Markdown" 0 "| **\`wheel_base\`** | +10% |"
grep -qF 'Source: presets/lightweight.truck, with lateral\_spring\_rate=3600' "$T/out" && ok || bad "--sensitivity Markdown source"
run --solve wheel_base --target 'hunting_mph>=95' "$@"
check "--solve: the overrides" 0 "$src"
run --solve wheel_base --target 'hunting_mph>=95' --format markdown "$@"
check "--solve as Markdown" 0 "**Target hunting\_mph \>= 95: wheel\_base 82 -\> 87.34002 in (+6.51%)**"
grep -qF "## Design data" "$T/out" && ok || bad "--solve Markdown: no design data"
# the last value of a key given twice, once
run --batch --set wheel_base=70 --set coning_ratio=0.1 --set wheel_base=75
check "a key set twice" 0 "Source: built-in, with wheel_base=75, coning_ratio=0.1"
# JSON: "source" and "overrides", values in full, in the report's units
for mode in "--batch" "--sensitivity" "--solve wheel_base --target hunting_mph>=95"; do
	# shellcheck disable=SC2086
	run $mode --format json --set lateral_spring_rate=3600.123456789 lightweight
	# valid, read back by a JSON parser; the value's text exact
	"$JSONCHECK" source overrides.lateral_spring_rate <"$T/out" >"$T/j" 2>&1 &&
	    [ "$(head -n 1 "$T/j")" = "presets/lightweight.truck" ] && ok || bad "$mode: JSON: $(cat "$T/j")"
	grep -qF '"source": "presets/lightweight.truck", "overrides": {"lateral_spring_rate": 3600.123456789}' "$T/out" &&
	    ok || bad "$mode JSON: no source and overrides: $(grep -o '"source.*' "$T/out" | head -c 200)"
done
run --batch --format json --units si --set 'lateral_spring_rate=630 N/mm'
grep -qF '"overrides": {"lateral_spring_rate": 630}' "$T/out" && ok || bad "SI overrides: $(grep -o '"overrides.*' "$T/out")"
run --compare lightweight --set lateral_spring_rate=3600 --format json
"$JSONCHECK" b.overrides.lateral_spring_rate <"$T/out" >"$T/j" 2>&1 && [ "$(cat "$T/j")" = 3600 ] &&
    ok || bad "--compare JSON: $(cat "$T/j")"
grep -qF '"a": {"name": "Table 1 lightweight truck", "source": "presets/lightweight.truck", "overrides": {}, "hunting_model": {"name": "thesis"' "$T/out" &&
    grep -qF '"overrides": {"lateral_spring_rate": 3600}, "hunting_model": {"name": "thesis"' "$T/out" && ok || bad "--compare JSON sides: $(head -4 "$T/out")"
run --compare lightweight design-example --format markdown
check "--compare as Markdown" 0 "| \`hunting_mph\` (mph) | 67.437 | 90.238 | +22.800 | +33.81% | has a critical speed → has a critical speed |"
run --compare lightweight design-example --format csv
check "--compare CSV keeps the machine words" 0 "result,hunting_mph,67.43746616186"
grep -q ",critical,critical$" "$T/out" && ok || bad "--compare CSV states"

# ---- numbers for people: at most 7 significant digits ----
run --compare lightweight design-example --units si
check "--compare in SI" 0 "  lateral_spring_rate                 361.812 -> 630.4566          +74.25%  N/mm/truck"
awk '/^  [a-z_]/ { for (i = 2; i <= NF; i++) { x = $i; gsub(/[^0-9]/, "", x); if (length(x) > 7) print } }' "$T/out" >"$T/long"
[ ! -s "$T/long" ] && ok || bad "more than 7 digits in --compare: $(head -2 "$T/long")"
run --batch --units si
awk '/^ ?[0-9]+\./ { x = $(NF - 1); gsub(/[^0-9]/, "", x); if (length(x) > 7) print }' "$T/out" >"$T/long"
[ ! -s "$T/long" ] && ok || bad "more than 7 digits in the SI report: $(head -2 "$T/long")"
run --batch --set car_weight=123456789.123
check "a long input rounded in the text report" 0 " 1. Total car weight (lb)                             123456800  car_weight"
run --batch --format csv --set car_weight=123456789.123
check "and kept in full in CSV" 0 "123456789.123,"

# ---- --locus and --plot in SI ----
run --locus 100:110:2 --units si
check "--locus in km/h" 0 "speed_kmh,mode,real,imag,frequency_hz,damping_ratio"
[ "$(sed -n 2p "$T/out" | cut -d, -f1)" = 100 ] && [ "$(tail -n 1 "$T/out" | cut -d, -f1)" = 110 ] && ok ||
    bad "--locus km/h speeds: $(cut -d, -f1 "$T/out" | sort -u | tr '\n' ' ')"
run --locus 62.1371192237334:62.1371192237334:1
cut -d, -f2- "$T/out" >"$T/mph"
run --locus 100:100:1 --units si
cut -d, -f2- "$T/out" >"$T/kmh"
cmp -s "$T/mph" "$T/kmh" && ok || bad "--locus at 100 km/h is not the same as at 62.137 mph"
run --plot "$T/siplots" --units si --plot-output hunting_kmh
check "--plot with an SI result name" 0 "$T/siplots/hunting_kmh-vs-lateral_spring_rate.svg"
grep -q "km/h" "$T/siplots/damping.svg" && grep -q "km/h" "$T/siplots/hunting_kmh-vs-lateral_spring_rate.svg" &&
    ! grep -q "mph" "$T/siplots/hunting_kmh-vs-lateral_spring_rate.svg" && ok || bad "--plot in SI draws mph"

# ---- --write: the target first ----
mkfifo "$T/wfifo"
run --batch --write "$T/wfifo"
check "a refused target" 73 "$T/wfifo: is a FIFO; not replaced"
[ ! -s "$T/out" ] && ok || bad "the report was printed before the refusal"
run --solve lateral_spring_rate --target 'hunting_mph>=90' --write "$T/nodir/x.truck"
check "a target in a missing folder" 73 "$T/nodir/x.truck: cannot create file in $T/nodir"
[ ! -s "$T/out" ] && ok || bad "--solve printed before the refusal"
# --compare lists every optional input that differs, not only the primary's
run --compare lightweight --set vertical_damping=250
check "--compare: the vertical damper" 0 "  vertical_damping                       none -> 250                        lb-sec/in/spring"
run --compare lightweight --set sidebearer_stiffness=5000 --set sidebearer_spacing=50
check "--compare: a side bearer" 0 "  sidebearer_stiffness                   none -> 5000                       lb/in/bearer"
check "--compare: the yaw rate the side bearers give" 0 "  yaw_spring_rate                      529000 -> 6250000"
