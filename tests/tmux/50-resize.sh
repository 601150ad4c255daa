# Editor tests in tmux (tests/tmux.sh runs this file; the helpers are in
# lib.sh): a storm of resizes while typing.
# size WxH: waits until the window has that size.
size_is() {
	i=0
	while [ $i -lt $((TIMEOUT * 20)) ]; do
		[ "$(tmux -L "$S" display -p -t t '#{window_width}x#{window_height}')" = "$1" ] &&
		    return 0
		sleep 0.05
		i=$((i + 1))
	done
	bad "the window is $(tmux -L "$S" display -p -t t '#{window_width}x#{window_height}'), not $1"
	return 1
}

# 200 resizes between 20x6 and 200x60 while typing a value: the editor
# survives and the final 80x24 screen is right.  The digits are typed at
# full size (below 60x16 keys are ignored by design), each seen taken
# before the storm goes on.
t_resize_storm() {
	new_test storm
	start "$RUN lightweight.truck"
	tmux -L "$S" set-option -g window-size manual >/dev/null
	wait_for "67.437 mph" || { end_test; return; }
	down 14
	tmux -L "$S" resize-window -t t -x 20 -y 6
	size_is 20x6 && wait_for "Terminal too small" || { end_test; return; }
	# n, not i: the helpers use i.
	typed=""
	# the row is marked ! while the rate typed is below its typical range
	mark=' '
	n=0
	while [ $n -lt 200 ]; do
		case $n in
		20|60|100|140)
			case $n in 20) d=3 ;; 60) d=6 ;; *) d=0 ;; esac
			tmux -L "$S" resize-window -t t -x 200 -y 60
			# the editor's own frame at 200 columns (its title ends
			# at the right edge), not tmux's copy of an earlier one:
			# a key sent before the editor sees the size could land
			# while it still holds a small one, and be ignored
			size_is 200x60 && wait_re "^.{190,}US units" &&
			    wait_re "^15\.[$mark]Lateral spring rate +$typed" ||
			    { end_test; return; }
			keys $d
			typed=$typed$d
			case $typed in 3600) mark=' ' ;; *) mark='!' ;; esac
			wait_re "^15\.[$mark]Lateral spring rate +$typed( |$)" || { end_test; return; }
			;;
		esac
		if [ $((n % 2)) = 0 ]; then
			w=20 h=6
		else
			w=$((20 + (n * 37) % 181)) h=$((6 + (n * 13) % 55))
		fi
		tmux -L "$S" resize-window -t t -x $w -y $h
		n=$((n + 1))
	done
	size_is $w"x"$h || { end_test; return; }
	tmux -L "$S" resize-window -t t -x 80 -y 24
	size_is 80x24 &&
	    wait_for "Results (preview)" && wait_for "15. Lateral spring rate        3600" &&
	    keys Enter && wait_for "88.220 mph" && wait_for "0.603 Hz (0.45–0.65)" &&
	    wait_for "1.178 Hz (1.00–1.20)" && wait_for "[modified]" || { end_test; return; }
	capture | grep -qF "[exit" && bad "the editor exited"
	keys u
	wait_for "67.437 mph" && wait_for "0.539 Hz (0.45–0.65)"
	end_test
}

t_resize_storm
