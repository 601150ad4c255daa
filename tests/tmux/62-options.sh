# Editor tests in tmux (tests/tmux.sh runs this file; the helpers are in
# lib.sh): the options and variables of the terminal: -M and --no-mouse,
# --no-color and --no-colour, ESCDELAY, Ctrl-L; and every panel opened.
# pane_flag FORMAT: a flag of the pane, as tmux sees the terminal modes
# the program set
pane_flag() {
	tmux -L "$S" display-message -p -t t "$1"
}

# The mouse: on by default (the terminal is asked for mouse reports);
# -M and --no-mouse leave the terminal's mouse modes off.
t_no_mouse() {
	for how in default -M --no-mouse; do
		new_test nomouse$how
		case $how in
		default) start "$RUN lightweight.truck" ;;
		*) start "$RUN $how lightweight.truck" ;;
		esac
		wait_for "67.437 mph" || { end_test; continue; }
		got=$(pane_flag '#{mouse_any_flag}')
		case $how in
		default) [ "$got" = 1 ] || bad "the mouse is not on by default (mouse_any_flag $got)" ;;
		*) [ "$got" = 0 ] || bad "$how: the terminal reports the mouse (mouse_any_flag $got)" ;;
		esac
		keys q && wait_for "[exit 0]"
		end_test
	done
}

# Colours: used by default; none with --no-color or --no-colour, the
# markers still there.
t_no_colour() {
	colour="$ESC\\[([0-9;]*;)?(3[0-8]|4[0-8]|9[0-7]|10[0-7])(;[0-9;]*)?m"
	for how in default --no-color --no-colour; do
		new_test nocolour$how
		case $how in
		default) start "$RUN lightweight.truck" ;;
		*) start "$RUN $how lightweight.truck" ;;
		esac
		wait_for "0.843 ▼" || { end_test; continue; }
		down 12
		keys Enter C-u 4000 Enter
		wait_for "1.476 Hz ▲" || { end_test; continue; }
		if [ "$how" = default ]; then
			capture -e | grep -Eq "$colour" || bad "no colour by default"
		else
			capture -e | grep -Eq "$colour" && bad "$how: colour used:" &&
			    capture -e | grep -E "$colour" | head -3 | cat -v | sed 's/^/    | /'
		fi
		end_test
	done
}

# ms_until TEXT: milliseconds until TEXT is on screen (polling), or
# empty when it did not come within the timeout.
ms_until() {
	t0=$(date +%s%N)
	i=0
	while [ $i -lt $((TIMEOUT * 20)) ]; do
		if capture | grep -qF -- "$1"; then
			echo $((($(date +%s%N) - t0) / 1000000))
			return 0
		fi
		sleep 0.02
		i=$((i + 1))
	done
}

# ESCDELAY: Esc alone is taken after ESCDELAY milliseconds (the rest of
# a key sequence may follow it), 25 unless set, not ncurses' own 1000.
# Unset is measured against ESCDELAY=1000 in the same run, so that a slow
# machine (or valgrind) slows both alike: unset must be at least half a
# second faster.
t_escdelay() {
	ms_unset="" ms_1000=""
	for delay in unset 1000 3000; do
		new_test escdelay-$delay
		case $delay in
		unset) start "env -u ESCDELAY $RUN lightweight.truck" ;;
		*) start "env ESCDELAY=$delay $RUN lightweight.truck" ;;
		esac
		wait_for "67.437 mph" || { end_test; continue; }
		keys Enter
		wait_for "Esc Cancel" || { end_test; continue; }
		keys Escape
		ms=$(ms_until "Enter Edit")
		if [ -z "$ms" ]; then
			bad "ESCDELAY $delay: Esc did not cancel the edit"
		elif [ "$delay" = 3000 ] && [ "$ms" -lt 2500 ]; then
			bad "ESCDELAY=3000: Esc was taken after $ms ms"
		fi
		case $delay in unset) ms_unset=$ms ;; 1000) ms_1000=$ms ;; esac
		end_test
	done
	new_test escdelay-default
	if [ -n "$ms_unset" ] && [ -n "$ms_1000" ] &&
	    [ $((ms_unset + 500)) -gt "$ms_1000" ]; then
		bad "ESCDELAY unset: Esc took $ms_unset ms, with 1000 $ms_1000 ms (25 expected)"
	fi
	end_test
}

# Ctrl-L redraws the whole screen: text written to the terminal behind
# the editor's back stays until then (the editor writes only what
# changed), and is gone after it.
t_ctrl_l() {
	new_test ctrl-l
	start "$RUN lightweight.truck"
	wait_for "67.437 mph" || { end_test; return; }
	printf '\033[5;60HSTRAY-TEXT-ON-SCREEN' >"$(pane_flag '#{pane_tty}')"
	wait_for "STRAY-TEXT-ON-SCREEN" || { end_test; return; }
	keys Down Up
	wait_for "car_weight (Wc, lb)" || { end_test; return; }
	capture | grep -qF "STRAY-TEXT-ON-SCREEN" ||
	    bad "the stray text went without Ctrl-L: the test cannot tell a redraw"
	keys C-l
	wait_gone "STRAY-TEXT-ON-SCREEN" && wait_for "67.437 mph" &&
	    wait_for "1. Total car weight"
	end_test
}

# Every panel, each opened by its key and closed again, at 120x40: Table
# 2 (t), the plot (p), goal seek (g), the load cases (C) and the
# optimiser (O) (the panels of the editor's list, td_panels[]; that the
# screen draws each of them is tests/screen/test_panels.c).  A side
# panel opened closes the one shown before.
t_every_panel() {
	new_test every-panel
	start "$RUN lightweight.truck"
	wait_for "67.437 mph" || { end_test; return; }
	tmux -L "$S" resize-window -t t -x 120 -y 40
	wait_re "lightweight\.truck {30,60}US units\$" || { end_test; return; }
	for p in "t|Table 2: % change at ±10 %" "p|damping ratio of the least damped mode" \
	    "C|Load cases: none" "O|Optimiser: max Hunting speed"; do
		key=${p%%|*} head=${p#*|}
		keys "$key"
		wait_for "$head" || { end_test; return; }
		# the one before it has closed
		[ -n "${last:-}" ] && capture | grep -qF -- "$last" &&
		    bad "$key: the panel before ('$last') is still shown"
		last=$head
	done
	keys O
	wait_gone "Optimiser: max Hunting speed" || { end_test; return; }
	last=""
	# goal seek is a view of its own: Esc leaves it
	keys g
	wait_for "Goal seek" && wait_for "Type the target value" && keys Escape &&
	    wait_gone "Type the target value" && wait_for "1. Total car weight"
	capture | grep -qF "[modified]" && bad "opening the panels modified the design"
	end_test
}

t_no_mouse
t_no_colour
t_escdelay
t_ctrl_l
t_every_panel
