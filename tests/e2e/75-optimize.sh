# End-to-end tests (tests/e2e.sh runs this file; the helpers are in lib.sh):
# --optimize, the thesis's design study as one command, and the design
# map of --plot --plot-map.
STUDY="--vary truck_weight=11500:12000 --vary lateral_spring_rate=2066:3600"

# ---- the thesis's study: both inputs at their bounds, 90.238 mph ----
# shellcheck disable=SC2086
run --optimize hunting_mph $STUDY lightweight
check "optimize: the thesis's study" 0 "Optimum of hunting_mph=max: 67.437 mph -> 90.238 mph"
for want in "  truck_weight                  12000 -> 11500 lb/truck (-4.17%)" \
    "  lateral_spring_rate            2066 -> 3600 lb/in/truck (+74.25%)" \
    "  truck_weight at its lower bound 11500 lb/truck" \
    "  lateral_spring_rate at its upper bound 3600 lb/in/truck" \
    "Table 1 lightweight truck (optimised: hunting_mph=max)" \
    " 4. Hunting speed (mph)                                  90.238  linear critical speed" \
    " 2. Roll natural frequency (Hz)                           0.603  ok (0.45-0.65 Hz)"; do
	grep -qxF -- "$want" "$T/out" && ok || bad "optimize: the study lacks the line '$want'"
done
# The same as JSON: the "optimize" member, and the design it describes.
# shellcheck disable=SC2086
run --optimize hunting_mph $STUDY --format json lightweight
check "optimize: JSON" 0
"$JSONCHECK" optimize.status optimize.objective optimize.sense \
    optimize.inputs.truck_weight optimize.inputs.lateral_spring_rate \
    inputs.truck_weight inputs.lateral_spring_rate optimize.active \
    optimize.active.0 optimize.unmet <"$T/out" >"$T/got" 2>&1
printf '%s\n' optimal hunting_mph max 11500 3600 11500 3600 "array 2" \
    "truck_weight at its lower bound 11500 lb/truck" "array 0" >"$T/want"
cmp -s "$T/got" "$T/want" && ok || bad "optimize: JSON members: $(cat "$T/got")"
v=$("$JSONCHECK" optimize.value <"$T/out")
h=$("$JSONCHECK" results.hunting_mph <"$T/out")
awk -v v="$v" -v h="$h" 'BEGIN { exit !(v == h && v > 90.2375 && v < 90.2385) }' &&
    ok || bad "optimize: JSON value $v, hunting_mph $h, expected 90.238"
# CSV: the header and the optimised design's row.
# shellcheck disable=SC2086
run --optimize hunting_mph $STUDY --format csv lightweight
check "optimize: CSV" 0
[ "$(lines "$T/out")" = 2 ] && ok || bad "optimize: CSV has $(lines "$T/out") lines"
[ "$(sed -n 2p "$T/out" | cut -d, -f2,15)" = "11500,3600" ] && ok ||
    bad "optimize: CSV row $(sed -n 2p "$T/out" | cut -c1-80)"
# Markdown: the design report, then the optimisation.
# shellcheck disable=SC2086
run --optimize hunting_mph $STUDY --format markdown lightweight
check "optimize: Markdown" 0 "| \`lateral_spring_rate\` | 2066 | 3600 | lb/in/truck |"
grep -qxF "## Optimisation" "$T/out" && grep -q "^# Table 1 lightweight truck (optimised" "$T/out" &&
    ok || bad "optimize: Markdown sections"

# --write saves the optimum under a name that says so; it reads back.
# shellcheck disable=SC2086
run --optimize hunting_mph $STUDY --write "$T/opt.truck" lightweight
check "optimize: --write" 0
grep -qxF "name = Table 1 lightweight truck (optimised: hunting_mph=max)" "$T/opt.truck" &&
    grep -qxF "lateral_spring_rate = 3600" "$T/opt.truck" &&
    grep -qxF "truck_weight = 11500" "$T/opt.truck" && ok ||
    bad "optimize: the file written: $(grep -E '^(name|truck_weight|lateral)' "$T/opt.truck")"
run --batch "$T/opt.truck"
check "optimize: the file reads back" 0 "90.238"

# ---- the lightest change that reaches 90 mph ----
run --optimize lateral_spring_rate=min --vary lateral_spring_rate=2066:8000 \
    --vary truck_weight=11500:12000 --require 'hunting_mph>=90' --format json
check "optimize: the lightest change" 0
"$JSONCHECK" inputs.truck_weight inputs.lateral_spring_rate results.hunting_mph \
    optimize.sense <"$T/out" >"$T/got"
awk 'NR == 1 { w = $1 } NR == 2 { k = $1 } NR == 3 { h = $1 } NR == 4 { s = $1 }
    END { exit !(w == 11500 && k > 3575 && k < 3590 && h >= 90 && s == "min") }' "$T/got" &&
    ok || bad "optimize: the lightest change: $(tr '\n' ' ' <"$T/got")"
run --optimize lateral_spring_rate=min --vary lateral_spring_rate=2066:8000 \
    --vary truck_weight=11500:12000 --require 'hunting_mph>=90'
check "optimize: the lightest change in words" 0 "  hunting speed at its required minimum 90 mph"

# ---- no design meets the constraints: exit 1, the constraint and the
# least-violating design; nothing is written ----
run --optimize hunting_mph --vary lateral_spring_rate=2066:8000 \
    --require 'roll_hz>=0.7' --write "$T/none.truck"
check "optimize: infeasible" 1 "roll_hz >= 0.7 Hz (required) cannot be met: the least-violating design within the bounds reaches roll_hz 0.63" "$T/err"
grep -qF "No design within the bounds meets every constraint:" "$T/out" &&
    grep -qF "The least-violating design within the bounds" "$T/out" &&
    grep -qF "(least-violating design)" "$T/out" && ok ||
    bad "optimize: infeasible output: $(head -c 300 "$T/out")"
[ ! -e "$T/none.truck" ] && ok || bad "optimize: an infeasible problem wrote a file"
run --optimize hunting_mph --vary lateral_spring_rate=2066:8000 \
    --require 'roll_hz>=0.7' --format json
check "optimize: infeasible JSON" 1
"$JSONCHECK" optimize.status optimize.unmet <"$T/out" | tr '\n' ' ' >"$T/got"
[ "$(cat "$T/got")" = "infeasible array 1 " ] && ok || bad "optimize: infeasible JSON: $(cat "$T/got")"
# The roll frequency tops out near 0.636 Hz, whatever the lateral rate:
# what the least-violating design reaches is that maximum.
r=$("$JSONCHECK" results.roll_hz <"$T/out")
m=$(cd "$W" && "$BIN" --sweep lateral_spring_rate=2066:8000:400 | cut -d, -f20 |
    sed 1d | sort -g | tail -n 1)
awk -v r="$r" -v m="$m" 'BEGIN { exit !(r >= m - 1e-6 && r < 0.6367) }' && ok ||
    bad "optimize: least-violating roll_hz $r, sweep maximum $m"

# ---- a global optimum: the roll frequency rises and falls with the
# lateral rate, so it has a minimum at each end of the bounds; started
# near the upper one, the lower one (the global) must be found ----
run --set lateral_spring_rate=100000 --optimize roll_hz=min \
    --vary lateral_spring_rate=2000:10000000 --format json
check "optimize: global minimum" 0
[ "$("$JSONCHECK" inputs.lateral_spring_rate <"$T/out")" = 2000 ] && ok ||
    bad "optimize: global minimum at $("$JSONCHECK" inputs.lateral_spring_rate <"$T/out")"
# An oracle: a brute-force sweep over the same bounds finds nothing lower.
r=$("$JSONCHECK" results.roll_hz <"$T/out")
m=$(cd "$W" && "$BIN" --set lateral_spring_rate=100000 \
    --sweep lateral_spring_rate=2000:10000000:2001 | cut -d, -f20 | sed 1d | sort -g | head -n 1)
awk -v r="$r" -v m="$m" 'BEGIN { exit !(r <= m + 1e-9) }' && ok ||
    bad "optimize: roll_hz $r above the sweep's minimum $m"

# ---- the level valves: each count is tried; the best one wins ----
run --optimize roll_hz --vary level_valves=2:4 --format json
check "optimize: level valves" 0
n=$("$JSONCHECK" inputs.level_valves <"$T/out")
r=$("$JSONCHECK" results.roll_hz <"$T/out")
best=$(for c in 2 3 4; do (cd "$W" && "$BIN" --batch --set level_valves=$c --format json) |
    "$JSONCHECK" results.roll_hz; done | sort -g | tail -n 1)
[ "$r" = "$best" ] && ok || bad "optimize: level_valves $n, roll_hz $r, best count gives $best"

# ---- stable at all speeds, in words ----
run --optimize hunting_mph --vary lateral_damping=413:20000 --vary yaw_damping=761000:20000000
check "optimize: stable at all speeds" 0 "Optimum of hunting_mph=max: 67.437 mph -> stable at all speeds"
grep -qi "inf\|nan" "$T/out" && bad "optimize: inf or nan printed" || ok

# ---- --no-bands: a roll band of at most 0.6 Hz holds the lateral rate;
# without the bands it goes to its bound ----
sed 's/^yaw_damping = .*/&\n[limits]\nroll_hz_max = 0.6/' "$SRC/presets/lightweight.truck" >"$T/band6.truck"
run --optimize hunting_mph --vary lateral_spring_rate=2066:8000 "$T/band6.truck"
check "optimize: held by the roll band" 0 "  roll frequency at its upper band 0.6 Hz"
run --optimize hunting_mph --vary lateral_spring_rate=2066:8000 --no-bands "$T/band6.truck"
check "optimize: --no-bands" 0 "  lateral_spring_rate at its upper bound 8000 lb/in/truck"

# ---- SI: bare numbers of --vary in --units, units suffixes as anywhere ----
run --optimize hunting_mph --vary truck_weight=5216.31:5443.11 \
    --vary 'lateral_spring_rate=2066 lb/in:630.4 N/mm' --units si
check "optimize: SI" 0 "Optimum of hunting_kmh=max: 108.530 km/h -> 145.2"
check "optimize: SI inputs" 0 "  lateral_spring_rate         361.812 -> 630.4 N/mm/truck"

# ---- the design map ----
run --plot "$T/map" --plot-map truck_weight,lateral_spring_rate \
    --vary truck_weight=11000:12000 --vary lateral_spring_rate=2066:8000 \
    --require 'hunting_mph>=90'
check "plot-map" 0 "$T/map/map-truck_weight-lateral_spring_rate.svg"
f=$T/map/map-truck_weight-lateral_spring_rate.svg
if command -v xmllint >/dev/null 2>&1; then
	xmllint --noout "$f" && ok || bad "plot-map: not well-formed XML"
else
	bad "xmllint missing (libxml2-utils)"
fi
for want in ">90 mph<" ">hunting_mph &gt;= 90 mph<" ">optimum<" ">current design<" \
    ">truck_weight (lb/truck)<" ">lateral_spring_rate (lb/in/truck)<"; do
	grep -qF -- "$want" "$f" && ok || bad "plot-map: the SVG lacks $want"
done
grep -qi "nan\|inf" "$f" && bad "plot-map: NaN or infinity in the SVG" || ok
# The default axes: the first two varied inputs; a result with =min.
run --plot "$T/map2" --plot-map ,,roll_hz=min --vary lateral_spring_rate=2000:3000 \
    --vary yaw_spring_rate=400000:600000
check "plot-map: default axes" 0 "$T/map2/map-lateral_spring_rate-yaw_spring_rate.svg"
grep -qF ">roll_hz (Hz)<" "$T/map2/map-lateral_spring_rate-yaw_spring_rate.svg" && ok ||
    bad "plot-map: the roll map has no roll_hz legend"
# --case lines join the cases the optimum holds, and --write saves them
run --optimize hunting_mph --vary lateral_spring_rate=1500:4000 --case car_weight=71820,85000 --write "$T/cased.truck"
check "--optimize --case: over the cases" 0 "Optimum of hunting_mph=max over 2 load cases, the worst of them: 67.268 mph (case 2: car_weight=85000) -> 92.647 mph (case 2: car_weight=85000)"
grep -qx 'car_weight = 71820, 85000' "$T/cased.truck" && ok || bad "--optimize --case --write: no case line in $(cat "$T/cased.truck")"
run --batch "$T/cased.truck"
check "--optimize --case --write: the file reads back" 0 "15. Lateral spring rate (lb/in/truck)                      4000"
