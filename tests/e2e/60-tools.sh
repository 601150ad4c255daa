# End-to-end tests (tests/e2e.sh runs this file; the helpers are in lib.sh):
# --sensitivity, --solve, --compare and the Markdown report.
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
grep -q "hunting_mph (mph) *67.437 *90.238 *+22.800 *+33.81%  has a critical speed -> has a critical speed$" "$T/out" && ok || bad "compare hunting"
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
