# End-to-end tests (tests/e2e.sh runs this file; the helpers are in lib.sh):
# --batch warns on standard error about values outside their typical
# range, and still succeeds; the report itself is unchanged.
run --batch
check "no warning for Table 1" 0
[ ! -s "$T/err" ] && ok || bad "Table 1 gave warnings: $(cat "$T/err")"
cp "$T/out" "$T/table1"
run --batch --set car_weight=1e12
check "a 1e12 lb car" 0 "truckdyn: warning: car_weight = 1e12 lb is above the typical 40000 to 150000 lb" "$T/err"
grep -q "warning" "$T/out" && bad "the warning went to standard output" || ok
run --batch --set truck_weight=40000
check "trucks as heavy as the car" 0 "truckdyn: warning: truck_weight = 40000 lb/truck: the car's two trucks weigh as much as the whole car (car_weight = 71820 lb)" "$T/err"
run --batch --units si --set "wheel_diameter=50 in"
check "in the units shown" 0 "truckdyn: warning: wheel_diameter = 1270 mm is above the typical 508 to 1016 mm" "$T/err"
run --batch --format json --set coning_ratio=0.001
check "JSON stays JSON" 0 "coning_ratio = 0.001 in/in is below the typical 0.01 to 0.5 in/in" "$T/err"
"$JSONCHECK" <"$T/out" >/dev/null 2>&1 && ok || bad "the JSON is not valid with a warning"
