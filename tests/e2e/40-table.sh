# End-to-end tests (tests/e2e.sh runs this file; the helpers are in lib.sh):
# --table.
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
sed -n 3p "$T/out" | grep -q '^,12000,.*,,,,,error,error,error,error,,error,,,,,,,error,,,,,$' && ok || bad "error row: $(sed -n 3p "$T/out")"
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
