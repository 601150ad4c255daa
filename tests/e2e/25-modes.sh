# End-to-end tests (tests/e2e.sh runs this file; the helpers are in lib.sh):
# the table of modes: --help and the usage errors name every mode.
# ---- the modes in --help and in the messages ----
run --help
sed -n 's/^  truckdyn \(--[a-z-]*\).*/\1/p' "$T/out" | sort >"$T/modes"
[ "$(lines "$T/modes")" -ge 9 ] && ok || bad "--help lists $(lines "$T/modes") modes"
run --batch --self-test
check "mode conflict" 64 "--self-test cannot be combined with another mode ("
sed -n 's/.*another mode (\(.*\))$/\1/p' "$T/err" | tr -d ' ' | tr , '\n' | sort >"$T/named"
cmp -s "$T/modes" "$T/named" && ok ||
    bad "the mode conflict names other modes than --help: $(tr '\n' ' ' <"$T/named")"
# each mode's own argument and an option it does not take
while read -r mode; do
	case $mode in
	--table) set -- --table - ;;
	--sweep) set -- --sweep wheel_base=70:80:2 ;;
	--solve) set -- --solve wheel_base --target roll_hz=0.6 ;;
	--optimize) set -- --optimize hunting_mph --vary wheel_base=70:80 ;;
	--compare) set -- --compare lightweight lightweight ;;
	--locus) set -- --locus 60:70:2 ;;
	--plot) set -- --plot "$T/p" ;;
	--completion) set -- --completion bash ;;
	--tolerance) set -- --tolerance car_weight=+-5 ;;
	*) set -- "$mode" ;;
	esac
	run "$@" --step 5
	if [ "$mode" = --sensitivity ]; then
		check "$mode takes --step" 0
	else
		check "$mode refuses --step" 64 "--step goes with --sensitivity"
	fi
done <"$T/modes"
run --write "$T/x.truck"
check "--write in the editor" 64 "--write goes with --batch, --solve or --optimize"
run --format json
check "--format in the editor" 64 "--format goes with --batch, --table, --sweep, --sensitivity, --cases, --tolerance, --solve, --optimize, --compare or --locus"
