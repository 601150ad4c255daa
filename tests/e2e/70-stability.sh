# End-to-end tests (tests/e2e.sh runs this file; the helpers are in lib.sh):
# onset, wavelengths, bands, --locus and --plot.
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
