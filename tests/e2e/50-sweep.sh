# End-to-end tests (tests/e2e.sh runs this file; the helpers are in lib.sh):
# --sweep.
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
sed -n 2p "$T/out" | grep -q 'error,error,error,error,,error,,,,,,,error,,,,,$' && ok || bad "--sweep error row"
sed -n 3p "$T/out" | grep -q ',stable,' && ok || bad "--sweep zero coning stable"
run --sweep yaw_damping=0:1e7:3 design-example
check "--sweep on a preset" 0 ",11500,"
