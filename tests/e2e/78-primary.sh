# End-to-end tests (tests/e2e.sh runs this file; the helpers are in lib.sh):
# the rigid-frame truck, a flexible primary suspension in the hunting model:
# the preset, the model named in text and JSON, the rigid-primary
# comparison, the errors of the four inputs.
run --batch rigid-frame
check "rigid-frame: hunting speed" 0 " 4. Hunting speed (mph)                                 155.600  linear critical speed, rigid-frame truck"
check "rigid-frame: the rigid-primary comparison" 0 "    With a rigid primary (mph)                           63.719  the thesis's 2-DOF truck, same design"
check "rigid-frame: onset" 0 " 6. Hunting frequency at onset (Hz)                       4.256"
check "rigid-frame: the model in words" 0 "rigid-frame truck: primary 15000 lb/in lateral, 15000 lb/in longitudinal per axle box, 59 in apart, wheelset yaw radius 29.5 in (frame and two wheelsets, 6 DOF"
run --batch rigid-frame --format json
check "rigid-frame JSON" 0 '"hunting_model": {"name": "rigid-frame", "dof": 6'
check "rigid-frame JSON: the rigid comparison" 0 '"rigid_primary_hunting_mph": 63.7192818701'
"$JSONCHECK" <"$T/out" >/dev/null 2>&1 && ok || bad "rigid-frame JSON does not parse"
run --batch --format json
check "thesis JSON names its model" 0 '"hunting_model": {"name": "thesis", "dof": 2'
# Table 1 with both rates set on the command line
run --batch --set primary_lateral_rate=15000 --set primary_longitudinal_rate=15000
check "--set: Table 1 with 15000 lb/in" 0 "165.245  linear critical speed, rigid-frame truck"
check "--set: Table 1's onset" 0 " 6. Hunting frequency at onset (Hz)                       4.488"
run --batch --set primary_lateral_rate=1e7 --set primary_longitudinal_rate=1e7
check "--set: 1e7 lb/in" 0 "74.545  linear critical speed, rigid-frame truck"
run --batch --set "primary_lateral_rate=2626.90252 N/mm" --set "primary_longitudinal_rate=2626.90252 N/mm"
check "--set: the SI form" 0 "165.245  linear critical speed, rigid-frame truck"
# the errors: one rate alone, spacing or radius alone, no frame yaw inertia
grep -v '^primary_longitudinal_rate' "$SRC/presets/rigid-frame.truck" >"$T/one.truck"
run --batch "$T/one.truck"
check "one rate alone" 65 "one.truck:61: primary_lateral_rate needs primary_longitudinal_rate"
grep -v '^primary_l' "$SRC/presets/rigid-frame.truck" >"$T/sp.truck"
echo 'wheelset_yaw_radius = 30' >>"$T/sp.truck"
run --batch "$T/sp.truck"
check "radius without rates" 65 "wheelset_yaw_radius is used only with primary_lateral_rate and primary_longitudinal_rate"
sed 's/^truck_yaw_radius = 36$/truck_yaw_radius = 29/' "$SRC/presets/rigid-frame.truck" >"$T/split.truck"
run --batch "$T/split.truck"
check "no frame yaw inertia" 65 "split.truck:19: the mass split leaves the frame no yaw inertia (I_f <= 0)"
check "no frame yaw inertia: the inputs to change" 65 "raise truck_yaw_radius = 29 above 29.162 in, or lower wheelset_yaw_radius, wheel_base or unsprung_weight"
# without the rates nothing changes
run --batch lightweight
check "Table 1 stays the thesis's" 0 " 4. Hunting speed (mph)                                  67.437  linear critical speed"
# --locus: all twelve roots at each speed, named by body; the least
# damped crosses zero between 155 and 156 mph (155.600)
run --locus 155:156:2 rigid-frame
check "--locus of the rigid-frame truck" 0 "speed_mph,mode,real,imag,frequency_hz,damping_ratio"
[ "$(grep -c '^155,' "$T/out")" = 12 ] && [ "$(grep -c '^156,' "$T/out")" = 12 ] && ok ||
    bad "--locus: not twelve roots a speed: $(head -c 300 "$T/out")"
grep -v '^speed' "$T/out" | cut -d, -f2 | grep -vqxE 'leading_wheelset|trailing_wheelset|wheelsets|frame' &&
    bad "--locus: a root not named by a body" || ok
[ "$(grep '^155,' "$T/out" | cut -d, -f6 | grep -c '^-')" = 0 ] &&
    [ "$(grep '^156,' "$T/out" | cut -d, -f6 | grep -c '^-')" = 2 ] && ok ||
    bad "--locus: the pair does not cross between 155 and 156 mph"
# where a tool steps an input and the step leaves the frame no yaw
# inertia, that step alone is invalid, with the reason
run --sweep truck_yaw_radius=28:31:4 rigid-frame
check "--sweep: a step without frame yaw inertia" 65 "--sweep row 1: the mass split leaves the frame no yaw inertia"
cp "$T/out" "$T/sweep"
# the valid row holds every digit of the design's own report (165.245 mph)
run --batch rigid-frame --set truck_yaw_radius=30 --format json
h30=$(grep -o '"hunting_mph": [0-9.e+-]*' "$T/out" | head -n 1 | cut -d' ' -f2)
case $h30 in 165.245*) ok ;; *) bad "--batch at 30 in: hunting_mph $h30" ;; esac
[ "$(cut -d, -f5,22 "$T/sweep" | sed -n 4p)" = "30,$h30" ] && ok ||
    bad "--sweep: the valid rows: $(cut -d, -f5,22 "$T/sweep"), not 30,$h30"
run --sensitivity --set primary_lateral_rate=15000 --set primary_longitudinal_rate=15000
check "--sensitivity: the invalid step" 0 " 5  truck_yaw_radius             -10%          -          -          -  invalid: the mass split leaves the frame no yaw inertia"
check "--sensitivity: the valid step on the 6-DOF model" 0 " 5  truck_yaw_radius             +10%     +0.00%     +0.00%     -2.85%"
run --cases --case truck_yaw_radius=28,36 rigid-frame
check "--cases: the invalid case" 1 "1 is invalid"
check "--cases: the valid case on the 6-DOF model" 1 "lowest hunting speed         155.600 mph"
# --compare names the primary one side has
run --compare lightweight rigid-frame
check "--compare: the primary" 0 "  primary_lateral_rate                   none -> 15000                      lb/in/box"
check "--compare: the hunting speeds" 0 "  hunting_mph (mph)                     67.437       155.600"
# the rigid-primary figure on both sides (A's is its own hunting speed,
# B's the --batch report's) and each side's model in words
check "--compare: the rigid-primary row" 0 "  rigid_primary_hunting_mph (mph)       67.437        63.719"
check "--compare: A's model" 0 "  A: thesis's 2-DOF truck (rigid primary)"
check "--compare: B's model" 0 "  B: rigid-frame truck: primary 15000 lb/in lateral, 15000 lb/in longitudinal per axle box, 59 in apart, wheelset yaw radius 29.5 in"
run --compare lightweight rigid-frame --format json
"$JSONCHECK" <"$T/out" >/dev/null 2>&1 && ok || bad "--compare JSON with the primary does not parse"
check "--compare JSON: A's model" 0 '"overrides": {}, "hunting_model": {"name": "thesis", "dof": 2'
check "--compare JSON: B's model" 0 '"hunting_model": {"name": "rigid-frame", "dof": 6'
run --compare lightweight rigid-frame --format csv
check "--compare CSV: the models" 0 "model,hunting_model,thesis,rigid-frame,,,,"
check "--compare CSV: the rigid-primary row" 0 "result,rigid_primary_hunting_mph,67.43"
run --compare lightweight rigid-frame --format markdown
check "--compare Markdown: the models" 0 "- B: rigid-frame truck: primary 15000 lb/in lateral"
# two designs of the thesis's model: no rigid-primary row
run --compare lightweight design-example
if grep -q rigid_primary "$T/out"; then bad "--compare of two thesis designs has a rigid-primary row"; else ok; fi
# the modes that go through the evaluation: --solve and --tolerance
run --solve lateral_spring_rate --target hunting_mph=170 rigid-frame
check "--solve on the 6-DOF model" 0 "170.000  linear critical speed, rigid-frame truck"
run --tolerance truck_yaw_radius=+-5 rigid-frame
check "--tolerance on the 6-DOF model" 0 "Invalid samples: none"
check "--tolerance: the 6-DOF hunting speeds" 0 "hunting_mph (mph)              152.550"
# --sensitivity: the primary rates are levers of a rigid-frame design
run --sensitivity rigid-frame
check "--sensitivity: the lateral primary rate" 0 "O5  primary_lateral_rate         +10%     +0.00%     +0.00%     +0.38%"
check "--sensitivity: the longitudinal primary rate, a lever" 0 "O6* primary_longitudinal_rate    -10%     +0.00%     +0.00%     -4.53%"
check "--sensitivity: the levers" 0 "* the 5 strongest levers on the hunting speed: wheel_base, truck_weight, coning_ratio, wheel_diameter, primary_longitudinal_rate"
check "--sensitivity: the model" 0 "Hunting model: rigid-frame truck: primary 15000 lb/in lateral, 15000 lb/in longitudinal per axle box, 59 in apart, wheelset yaw radius 29.5 in (6 DOF, all 12 roots counted)"
run --sensitivity
grep -q primary_ "$T/out" && bad "--sensitivity of the thesis's truck has a primary row" || ok
check "--sensitivity of the thesis's truck: the model" 0 "Hunting model: thesis's 2-DOF truck (rigid primary)"
# the tools that step a design name the model in text and JSON
for mode in "--cases --case car_weight=71820,85000" "--tolerance truck_weight=+-5 --samples 10"; do
	# shellcheck disable=SC2086
	run $mode rigid-frame
	grep -qF "Hunting model: rigid-frame truck: primary 15000 lb/in lateral" "$T/out" && ok ||
	    bad "$mode: no model in the text"
	# shellcheck disable=SC2086
	run $mode rigid-frame --format json
	grep -qF '"hunting_model": {"name": "rigid-frame", "dof": 6' "$T/out" && ok ||
	    bad "$mode: no model in the JSON"
	"$JSONCHECK" <"$T/out" >/dev/null 2>&1 && ok || bad "$mode JSON with the model does not parse"
done
run --sensitivity rigid-frame --format json
grep -qF '"hunting_model": {"name": "rigid-frame", "dof": 6' "$T/out" && ok || bad "--sensitivity: no model in the JSON"
run --sensitivity rigid-frame --format markdown
check "--sensitivity Markdown: the model" 0 "Hunting model: rigid-frame truck: primary 15000 lb/in lateral"
# the Markdown report names the model and the rigid-primary figure
run --batch rigid-frame --format markdown
check "markdown: the rigid-primary figure" 0 "| With a rigid primary, the thesis's 2-DOF truck (mph) | 63.719 | | same design |"
check "markdown: the model" 0 "Hunting model: the rigid-frame truck: primary 15000 lb/in lateral"
check "markdown: the model paragraph" 0 "This design has a primary suspension: its hunting speed is instead"
# --table: the primary's columns read when present, and written back
printf 'truck_yaw_radius,primary_lateral_rate,primary_longitudinal_rate\n36,15000,15000\n30,15000,15000\n30,,\n' >"$T/p.csv"
(cd "$SRC" && "$BIN" --table "$T/p.csv") >"$T/out" 2>"$T/err"; rc=$?
check "--table with the primary's columns" 0
head -n 1 "$T/out" | grep -q ',primary_lateral_rate,primary_longitudinal_rate,primary_spacing,wheelset_yaw_radius$' && ok ||
    bad "--table: no primary columns in: $(head -n 1 "$T/out")"
cp "$T/out" "$T/table"
run --batch rigid-frame --format json
h36=$(grep -o '"hunting_mph": [0-9.e+-]*' "$T/out" | head -n 1 | cut -d' ' -f2)
case $h36 in 155.599*) ok ;; *) bad "--batch rigid-frame: hunting_mph $h36" ;; esac
run --batch lightweight --format json
ht1=$(grep -o '"hunting_mph": [0-9.e+-]*' "$T/out" | head -n 1 | cut -d' ' -f2)
[ "$(cut -d, -f22 "$T/table" | sed -n 2,4p | tr '\n' ' ')" = "$h36 $h30 $ht1 " ] && ok ||
    bad "--table: the hunting speeds: $(cut -d, -f22 "$T/table" | tr '\n' ' '), not $h36 $h30 $ht1"
# every CSV of a rigid-frame design has the primary's columns, so that
# its row read back by --table is the same truck
run --batch rigid-frame --format csv
cp "$T/out" "$T/rf.csv"
head -n 1 "$T/rf.csv" | grep -q ',primary_lateral_rate,primary_longitudinal_rate,primary_spacing,wheelset_yaw_radius$' &&
    ok || bad "--batch CSV: no primary columns in: $(head -n 1 "$T/rf.csv")"
(cd "$SRC" && "$BIN" --table "$T/rf.csv") >"$T/out" 2>"$T/err"; rc=$?
check "--table of --batch's CSV" 0
[ "$(cut -d, -f22 "$T/out" | sed -n 2p)" = "$h36" ] && ok ||
    bad "--batch CSV read back: hunting_mph $(cut -d, -f22 "$T/out" | sed -n 2p), not $h36"
run --batch rigid-frame --format csv --units si
cp "$T/out" "$T/rfs.csv"
(cd "$SRC" && "$BIN" --table "$T/rfs.csv" --units si) >"$T/out" 2>"$T/err"; rc=$?
check "--table of --batch's SI CSV" 0 "250.4133"
for mode in "--cases --case truck_yaw_radius=35,36" "--tolerance truck_weight=+-5 --samples 2" \
    "--solve lateral_spring_rate --target hunting_mph>=160" \
    "--optimize hunting_mph=max --vary lateral_spring_rate=1500:3000"; do
	# shellcheck disable=SC2086
	run $mode rigid-frame --format csv
	head -n 1 "$T/out" | grep -q ',primary_spacing,wheelset_yaw_radius$' && ok ||
	    bad "$mode CSV: no primary columns in: $(head -n 1 "$T/out" | tail -c 120)"
	grep -q ',15000,15000,,$' "$T/out" && ok || bad "$mode CSV: no primary rates in the rows"
done
# the thesis's truck keeps its columns
run --batch --format csv
head -n 1 "$T/out" | grep -q ',sidebearer_spacing$' && ok || bad "--batch CSV of Table 1: $(head -n 1 "$T/out" | tail -c 80)"
# an optional input as the objective, when it is varied: the softest
# longitudinal primary that keeps 160 mph; --batch at the value reported
# holds the requirement, one lb/in less does not
run --optimize primary_longitudinal_rate=min --vary primary_longitudinal_rate=3000:100000 --require 'hunting_mph>=160' rigid-frame
check "--optimize: an optional input as the objective" 0 "Optimum of primary_longitudinal_rate=min: 15000 lb/in/box -> "
check "--optimize: what holds it" 0 "  hunting speed at its required minimum 160 mph"
kx=$(sed -n 's/^Optimum of primary_longitudinal_rate=min: 15000 lb\/in\/box -> \([0-9]*\) lb\/in\/box$/\1/p' "$T/out")
run --batch rigid-frame --set primary_longitudinal_rate="$kx" --format json
h=$(grep -o '"hunting_mph": [0-9.e+-]*' "$T/out" | head -n 1 | cut -d' ' -f2)
run --batch rigid-frame --set primary_longitudinal_rate="$((kx - 1))" --format json
h1=$(grep -o '"hunting_mph": [0-9.e+-]*' "$T/out" | head -n 1 | cut -d' ' -f2)
awk -v a="$h" -v b="$h1" 'BEGIN { exit !(a >= 160 && b < 160) }' && ok ||
    bad "--optimize: $kx lb/in gives $h mph, $((kx - 1)) gives $h1"
