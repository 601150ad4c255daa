# End-to-end tests (tests/e2e.sh runs this file; the helpers are in lib.sh):
# SI units.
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
check "--solve with an SI target" 0 "Target hunting_kmh >= 145: lateral_spring_rate 361.812 -> 657.7988 N/mm/truck (+81.81%)"
