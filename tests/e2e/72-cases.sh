# End-to-end tests (tests/e2e.sh runs this file; the helpers are in lib.sh):
# --cases and --case: every load case, the worst cases, the verdict as the
# exit status, the three formats, --set and --units, the 10 000-case limit.
# ---- load cases ----
sed 's/^yaw_damping = 761000$/&\
\
[cases]\
car_weight   = 71820, 85000, 98000   # empty, seated, crush\
coning_ratio = 0.05, 0.25            # new, worn/' "$SRC/presets/lightweight.truck" >"$T/loads.truck"
run --cases "$T/loads.truck"
check "--cases: a case fails" 1 "6 load cases (car_weight x 3, coning_ratio x 2)"
grep -q '^    6       98000          0.25  1.009        0.440 LOW    29.489 mph       0.369 LOW   crush + worn$' "$T/out" &&
    ok || bad "--cases: the row of case 6: $(grep '^    6' "$T/out")"
grep -q '^  lowest hunting speed         29.489 mph     LOW       case 6: crush + worn$' "$T/out" &&
    grep -q '^  lowest roll frequency        0.440 Hz       LOW       case 5: crush + new$' "$T/out" &&
    grep -q '^Verdict: FAIL: 6 of 6 cases violate a band or the margin; 0 are invalid$' "$T/out" &&
    ok || bad "--cases: the worst cases and the verdict: $(tail -n 10 "$T/out")"
# every case passes: exit 0
run --cases --case car_weight=71820,85000 design-example
check "--cases: every case passes" 0 "Verdict: pass: every case holds its bands and the required margin"
# --case implies --cases, and replaces the preset's line of its key
run --case coning_ratio=0.05 "$T/loads.truck"
check "--case replaces a line" 1 "3 load cases (car_weight x 3, coning_ratio x 1)"
run --case wheel_base=82,90 "$T/loads.truck"
check "--case adds a line" 1 "12 load cases (car_weight x 3, coning_ratio x 2, wheel_base x 2)"
# without any line the design itself is the one case
run --cases
check "--cases without cases" 1 "Table 1 lightweight truck: 1 load case"
grep -q ' nominal$' "$T/out" && ok || bad "--cases: the nominal case"

# CSV: case, case_name, then the --batch columns; each row is that of
# --batch with the case's values set
run --cases --format csv "$T/loads.truck"
check "--cases CSV" 1
run --batch --format csv
head -n 1 "$T/out" >"$T/batch-head"
run --cases --format csv "$T/loads.truck"
[ "$(head -n 1 "$T/out")" = "case,case_name,$(cat "$T/batch-head")" ] && ok ||
    bad "--cases CSV header: $(head -n 1 "$T/out")"
[ "$(lines "$T/out")" = 7 ] && ok || bad "--cases CSV: $(lines "$T/out") lines"
cp "$T/out" "$T/cases.csv"
k=0
for w in 71820 85000 98000; do
	for c in 0.05 0.25; do
		k=$((k + 1))
		run --batch --format csv --set car_weight=$w --set coning_ratio=$c
		sed -n "$((k + 1))p" "$T/cases.csv" | sed 's/^[0-9]*,"[^"]*",//' >"$T/row"
		tail -n 1 "$T/out" | cmp -s - "$T/row" && ok || bad "--cases CSV row $k differs from --batch"
	done
done
sed -n 7p "$T/cases.csv" | grep -q '^6,"crush + worn",98000,' && ok || bad "--cases CSV: case and name"

# JSON: "cases", "worst", "verdict"
run --cases --format json "$T/loads.truck"
check "--cases JSON" 1
"$JSONCHECK" cases cases.5.name worst.hunting_mph_min.case worst.hunting_mph_min.value \
    worst.roll_unstable verdict <"$T/out" >"$T/j" 2>&1 &&
    [ "$(tr '\n' ' ' <"$T/j")" = "array 6 crush + worn 6 29.489064324977939 null fail " ] &&
    ok || bad "--cases JSON: $(tr '\n' ' ' <"$T/j")"

# an invalid case fails the verdict and says why
run --cases --case unsprung_weight=4000,13000
check "--cases: an invalid case" 1 "invalid: unsprung_weight = 13000 must be less than truck_weight = 12000"
grep -q '; 1 is invalid$' "$T/out" && ok || bad "--cases: the invalid count"

# --set first, then the cases; --units for bare numbers and the output;
# a value with its unit
run --cases --set coning_ratio=0.25 --case car_weight=71820,98000
check "--cases with --set" 1 "29.489 mph"
run --cases --units si --format csv --case car_weight=32577,44452 --case 'coning_ratio=0.05,0.25 mm/mm'
check "--cases --units si" 1 '"car_weight=44452 kg, coning_ratio=0.25",44452,'
head -n 1 "$T/out" | grep -q '^case,case_name,car_weight (kg),' && ok || bad "--cases SI header"
run --cases --case 'car_weight=32577 kg, 98000 lb'
check "--cases: units on values" 1 "car_weight=71819.99"

# the limit: 10 000 cases run, 10 001 do not
run --cases --format csv --case car_weight=7e4,7.1e4,7.2e4,7.3e4,7.4e4,7.5e4,7.6e4,7.7e4,7.8e4,7.9e4 \
    --case truck_weight=1e4,1.05e4,1.1e4,1.15e4,1.2e4,1.25e4,1.3e4,1.35e4,1.4e4,1.45e4 \
    --case lateral_spring_rate=1e3,1.5e3,2e3,2.5e3,3e3,3.5e3,4e3,4.5e3,5e3,5.5e3 \
    --case coning_ratio=0.01,0.02,0.03,0.04,0.05,0.06,0.07,0.08,0.09,0.1
check "10000 cases" 1
[ "$(lines "$T/out")" = 10001 ] && ok || bad "10000 cases: $(lines "$T/out") lines"
run --cases --case car_weight=7e4,7.1e4,7.2e4,7.3e4,7.4e4,7.5e4,7.6e4,7.7e4,7.8e4,7.9e4 \
    --case truck_weight=1e4,1.05e4,1.1e4,1.15e4,1.2e4,1.25e4,1.3e4,1.35e4,1.4e4,1.45e4 \
    --case lateral_spring_rate=1e3,1.5e3,2e3,2.5e3,3e3,3.5e3,4e3,4.5e3,5e3,5.5e3 \
    --case coning_ratio=0.01,0.02,0.03,0.04,0.05,0.06,0.07,0.08,0.09,0.1 --case wheel_base=82,90
check "10001 cases and more" 65 "--case: too many cases: 10 x 10 x 10 x 10 x 2 is more than 10000"
[ ! -s "$T/out" ] && ok || bad "too many cases: output written"
