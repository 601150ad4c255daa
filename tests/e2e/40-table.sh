# End-to-end tests (tests/e2e.sh runs this file; the helpers are in lib.sh):
# --table.
# ---- --table ----
printf 'lateral_spring_rate,truck_weight\n2066,12000\n3600,11500\n' >"$T/t.csv"
run --table "$T/t.csv"
check "--table" 0
[ "$(lines "$T/out")" = 3 ] && ok || bad "--table rows"
sed -n 3p "$T/out" | grep -q '^71820,11500,.*,3600,.*,90.23' && ok || bad "--table values: $(sed -n 3p "$T/out")"
(cd "$W" && "$BIN" --table - new-wheels <"$T/t.csv") >"$T/out" 2>"$T/err"; rc=$?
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
# A record holds at most 64 KiB: a longer one ends the run with its line
# named, and /dev/zero on standard input (no line end at all) does not
# grow without limit.  (--table /dev/zero itself is refused: 97-hostile.)
{ echo car_weight; echo 70000; head -c 70000 /dev/zero | tr '\0' 1; echo; echo 75000; } >"$T/long.csv"
run --table "$T/long.csv"
check "--table line over 64 KiB" 65 "$T/long.csv:3: line longer than 65536 bytes; reading stops here" "$T/err"
[ "$(lines "$T/out")" = 2 ] && ok || bad "--table rows before the long line: $(lines "$T/out")"
(cd "$W" && timeout 20 /usr/bin/time -f %M -o "$T/rss0" "$BIN" --table - </dev/zero) >"$T/out" 2>"$T/err"; rc=$?
check "--table - </dev/zero" 65 "<stdin>:1: line longer than 65536 bytes" "$T/err"
# against the same binary on a one-row table: the sanitizer build's own
# baseline is 20 MiB, so the bound is the growth, at most 2 MiB
printf 'car_weight\n70000\n' | (cd "$W" && /usr/bin/time -f %M -o "$T/rss1" "$BIN" --table -) >/dev/null 2>&1
[ "$(tail -n 1 "$T/rss0")" -le $(($(tail -n 1 "$T/rss1") + 2048)) ] && ok ||
    bad "--table - </dev/zero peak RSS $(tail -n 1 "$T/rss0") KiB, one row $(tail -n 1 "$T/rss1") KiB"

# The held-in designs (tests/data/gen-designs.sh): today's output, byte for
# byte, messages included, in both units; and the same for --sweep.  These
# are regression files made by the program itself (tests/data/README):
# they catch a change, not a wrong number; tests/thesis.sh compares the
# numbers with the thesis's own program.
same_as() { # same_as NAME FILE EXPECTED
	cmp -s "$2" "$3" && ok || bad "$1 differs from $3: $(cmp "$2" "$3" 2>&1 | head -c 200)"
}
run --table tests/data/designs.csv
check "--table on the held-in designs" 65
same_as "--table on the held-in designs" "$T/out" "$SRC/tests/data/designs.out"
same_as "--table messages on the held-in designs" "$T/err" "$SRC/tests/data/designs.err"
run --table tests/data/designs.csv --units si
same_as "--table --units si on the held-in designs" "$T/out" "$SRC/tests/data/designs-si.out"
run --sweep lateral_spring_rate=1000:5000:401
same_as "--sweep held-in" "$T/out" "$SRC/tests/data/sweep.out"
run --sweep coning_ratio=-0.01:0.2:211
same_as "--sweep held-in with errors" "$T/out" "$SRC/tests/data/sweep-errors.out"
same_as "--sweep held-in messages" "$T/err" "$SRC/tests/data/sweep-errors.err"
run --sweep wheel_diameter=600:800:201 --units si
same_as "--sweep --units si held-in" "$T/out" "$SRC/tests/data/sweep-si.out"
# Streaming: memory stays flat with the number of rows.
awk 'BEGIN { print "wheel_base"; for (i = 0; i < 200000; i++) print 70 + i % 30 }' >"$T/big.csv"
/usr/bin/time -f %M -o "$T/rss1" sh -c "cd '$W' && '$BIN' --table '$T/big.csv' >/dev/null"
awk 'BEGIN { print "wheel_base"; for (i = 0; i < 1000; i++) print 70 + i % 30 }' >"$T/small.csv"
/usr/bin/time -f %M -o "$T/rss2" sh -c "cd '$W' && '$BIN' --table '$T/small.csv' >/dev/null"
[ $(( $(tail -n 1 "$T/rss1") - $(tail -n 1 "$T/rss2") )) -lt 1024 ] && ok ||
    bad "--table memory grows with rows: $(tail -n 1 "$T/rss2") KiB -> $(tail -n 1 "$T/rss1") KiB"

# --columns: the chosen cells of the full output, in their order; names
# checked before anything runs.  --jobs: the same bytes on any number of
# threads.
run --table tests/data/designs.csv
cp "$T/out" "$T/all.csv"
run --table tests/data/designs.csv --columns 'hunting_mph, car_weight,roll_status'
check "--table --columns" 65
awk -F, 'NR == FNR { if (FNR > 1) want[FNR] = $22 "," $1 "," $23; next }
	FNR == 1 && $0 != "hunting_mph,car_weight,roll_status" { exit 1 }
	FNR > 1 && $0 != want[FNR] { exit 1 }' "$T/all.csv" "$T/out" && ok ||
    bad "--columns cells differ from the full output's: $(sed -n 2p "$T/out")"
run --table tests/data/designs.csv --units si --columns hunting_kmh,wheel_diameter
check "--columns in SI" 65 "hunting_kmh,wheel_diameter (mm)"
run --sweep wheel_base=70:100:4 --columns vertical_hz,roll_hz,roll_center_in,hunting_mph
check "--sweep --columns" 0 "1.1783957552964588,0.5385833870856537,118.26753304736789,"
[ "$(lines "$T/out")" = 5 ] && ok || bad "--sweep --columns rows"
run --table - --columns car_wieght
check "--columns unknown name" 64 "--columns: unknown column 'car_wieght' (did you mean 'car_weight'?)"
run --table - --columns hunting_mph,hunting_kmh
check "--columns named twice" 64 "column 'hunting_kmh' is named twice"
run --batch --columns hunting_mph
check "--columns goes with --table and --sweep" 64 "--columns goes with --table or --sweep"
for jobs in 1 2 3; do
	run --table tests/data/designs.csv --jobs $jobs
	cmp -s "$T/out" "$T/all.csv" && cmp -s "$T/err" "$SRC/tests/data/designs.err" && ok ||
	    bad "--table --jobs $jobs differs"
done
# Cells with units that UDUNITS-2 parses (not reentrant) on several
# threads at once: every row read, the same bytes as on one thread.
awk 'BEGIN { print "car_weight,truck_weight,lateral_spring_rate"
	for (i = 0; i < 20000; i++)
		printf "%d kg,12000,%d kN/m\n", 32000 + i % 100, 300 + i % 200 }' >"$T/units.csv"
run --table "$T/units.csv" --jobs 1
cp "$T/out" "$T/units1.csv"
for jobs in 2 4; do
	run --table "$T/units.csv" --jobs $jobs
	check "--table --jobs $jobs, units in the cells" 0
	cmp -s "$T/out" "$T/units1.csv" && [ "$(wc -l <"$T/out")" = 20001 ] && ok ||
	    bad "--table --jobs $jobs with units in the cells differs from one job"
done
run --sweep coning_ratio=-0.01:0.2:211 --jobs 1
same_as "--sweep --jobs 1" "$T/out" "$SRC/tests/data/sweep-errors.out"
run --table - --jobs 0
check "--jobs 0" 64 "--jobs takes a number of threads from 1 to 64, got '0'"
run --sweep wheel_base=70:80:2 --jobs x
check "--jobs x" 64 "--jobs takes a number of threads from 1 to 64, got 'x'"

