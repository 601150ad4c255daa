# Writes candidate rows for the held-in designs of tests/data/designs.csv
# (all 18 inputs, thesis order); see gen-designs.sh, which keeps 2 000 of
# them.  The files are committed; this only records how they were made
# (mawk, seed 1976).
#
# Rows 1-900: every input within +-30 % of Table 1, written with 1 to 17
# significant digits.  Rows 901-1700: the whole allowed range of every
# input, log-uniform from 1e-9 of its maximum to the maximum (from 1e-300
# for a fifth of the inputs of rows 1501 on), zeros where allowed.  Rows 1701-2000: the same range in the notations a CSV cell may
# hold (exponents, signs, leading zeros, blanks, quotes, long mantissas,
# unit suffixes) and some invalid cells and rows.
function u() { return rand() }
function num(x,   p) {
	p = 1 + int(u() * 17)
	return sprintf("%." p "g", x)
}
# an odd but valid way of writing x, or an invalid cell now and then
function odd(x,   k, s) {
	k = int(u() * 16)
	if (k == 0) return sprintf("%.6e", x)
	if (k == 1) return sprintf("%.17g", x)
	if (k == 2) return sprintf("+%.9g", x)
	if (k == 3) return sprintf(" %.5g ", x)
	if (k == 4) return sprintf("\"%.7g\"", x)
	if (k == 5) return sprintf("%.3E", x)
	if (k == 6) { s = sprintf("%.4f", x); return "000" s }
	if (k == 7) return sprintf("%.20f", x)
	if (k == 8) return sprintf("%.0f.", x)
	if (k == 9) return sprintf("%.25g", x)
	if (k == 10 && x < 1) { s = sprintf("%.8f", x); sub(/^0/, "", s); return s }
	if (k == 11) return sprintf("%de%d", int(x * 1000 + 0.5), -3)
	if (k == 12 && u() < 0.15) {
		s = int(u() * 6)
		if (s == 0) return "x" int(x)
		if (s == 1) return ""
		if (s == 2) return "1e999"
		if (s == 3) return "1e-999"
		if (s == 4) return "-" int(x)
		return "nan"
	}
	return num(x)
}
BEGIN {
	srand(1976)
	n = split("car_weight truck_weight unsprung_weight car_roll_radius " \
	    "truck_yaw_radius vertical_spring_spacing cg_to_lateral_spring " \
	    "wheel_diameter track_gauge wheel_base coning_ratio level_valves " \
	    "vertical_spring_rate roll_spring_rate lateral_spring_rate " \
	    "yaw_spring_rate lateral_damping yaw_damping", key, " ")
	split("71820 12000 4000 50 30 71 29 28 59 82 0.05 3 2550 1693.9 2066 " \
	    "529000 413 761000", def, " ")
	split("1e12 1e12 1e12 1e9 1e9 1e9 1e9 1e9 1e9 1e9 1e5 4 1e12 1e12 1e12 " \
	    "1e18 1e12 1e18", max, " ")
	# inputs that may be zero
	ge0[11] = ge0[16] = ge0[17] = ge0[18] = 1
	line = key[1]
	for (i = 2; i <= n; i++) line = line "," key[i]
	print line
	for (r = 1; r <= 2100; r++) {
		for (i = 1; i <= n; i++) {
			if (i == 12) { v[i] = 2 + int(u() * 3); continue }
			if (r <= 900)
				v[i] = def[i] * (0.7 + 0.6 * u())
			else if (ge0[i] && u() < 0.05)
				v[i] = 0
			else
				v[i] = max[i] * exp(log(r > 1500 && u() < 0.2 ? 1e-300 : 1e-9) * u())
		}
		# the unsprung weight below the truck weight, mostly
		if (v[3] >= v[2] && u() < 0.9) v[3] = v[2] * u()
		line = ""
		for (i = 1; i <= n; i++) {
			if (i == 12) s = v[i]
			else if (r <= 1700) s = num(v[i])
			else s = odd(v[i])
			if (r > 1700 && i == 8 && u() < 0.1) s = sprintf("%.6g in", v[i])
			if (r > 1700 && i == 1 && u() < 0.05) s = sprintf("%.6g kg", v[i] * 0.45359237)
			line = line (i > 1 ? "," : "") s
		}
		print line
	}
}
