# Editor tests in tmux (tests/tmux.sh runs this file; the helpers are in
# lib.sh): the Table 1 screen, editing, saving, quitting, resizing,
# undo, NO_COLOR, SIGTERM and Ctrl-Z.
# 1. The Table 1 numbers on the shipped lightweight truck.
t_lightweight() {
	new_test lightweight
	start "$RUN lightweight.truck"
	wait_for "1.178 Hz" && wait_for "0.539 Hz" && wait_for "67.437 mph" &&
	    wait_for "truckdyn — Table 1 lightweight truck — lightweight.truck" &&
	    keys q && wait_for "[exit 0]"
	end_test
}

# 2. Row 15 = 3600: 88.220 mph.
t_row15() {
	new_test row15
	start "$RUN lightweight.truck"
	wait_for "67.437 mph" || { end_test; return; }
	down 14
	wait_for "lateral_spring_rate (Ky" && keys 3600 &&
	    wait_for "Results (preview)" && keys Enter &&
	    wait_for "88.220 mph" && wait_for "[modified]" &&
	    wait_gone "Results (preview)"
	end_test
}

# 3. Row 13 = 4000: 1.476 with the marker and an attribute on its cell.
t_row13_marker() {
	new_test row13
	start "$RUN lightweight.truck"
	wait_for "67.437 mph" || { end_test; return; }
	down 12
	keys Enter C-u 4000 Enter
	if wait_for "1.476 Hz ▲"; then
		sgr="$ESC\\[[0-9;]*m"
		if ! capture -e | grep -Eq "$ESC\\[([0-9;]*;)?(1|7|3[1-7])(;[0-9;]*)?m($sgr)*1\\.476 Hz ▲"; then
			bad "no colour, bold or reverse on the 1.476 cell:"
			capture -e | grep -F 1.476 | cat -v | sed 's/^/    | /'
		fi
	fi
	end_test
}

# 4. Save (Ctrl-S), quit, start again: the edit is there.
t_save_restart() {
	new_test save
	start "$RUN lightweight.truck"
	wait_for "67.437 mph" || { end_test; return; }
	down 14
	keys 3600 Enter
	wait_for "[modified]" && keys C-s && wait_for "Saved lightweight.truck" &&
	    wait_gone "[modified]" && keys q && wait_for "[exit 0]" || { end_test; return; }
	grep -q '^lateral_spring_rate = 3600$' "$T/work/lightweight.truck" ||
	    bad "the file does not hold lateral_spring_rate = 3600"
	# A new server for the second run: a dying one may still hold the name.
	tmux -L "$S" kill-server
	S=$S-again
	SOCKS="$SOCKS $S"
	start "$RUN lightweight.truck"
	wait_for "88.220 mph" && wait_for "3600" &&
	    capture | grep -qF "[modified]" && bad "marked modified after a restart"
	# The shipped preset is untouched.
	grep -q '^lateral_spring_rate = 2066$' "$SRC/presets/lightweight.truck" ||
	    bad "presets/lightweight.truck was changed"
	end_test
}

# 5. Quitting with unsaved changes asks; (c)ancel keeps the editor open.
t_quit_cancel() {
	new_test quit
	start "$RUN lightweight.truck"
	wait_for "67.437 mph" || { end_test; return; }
	keys 80000 Enter
	wait_for "[modified]" && keys q &&
	    wait_for "Save changes to lightweight.truck? (y)es (n)o (c)ancel" &&
	    keys c && wait_gone "Save changes" &&
	    wait_for "Not quitting" && wait_for "80000" || { end_test; return; }
	capture | grep -qF "[exit" && bad "the editor quit after (c)ancel"
	# Ctrl-C is q: it asks too; (n)o quits without saving.
	keys C-c && wait_for "(y)es (n)o (c)ancel" && keys n &&
	    wait_for "[exit 0]"
	grep -q '^car_weight = 71820$' "$T/work/lightweight.truck" ||
	    bad "(n)o wrote the file"
	end_test
}

# 6. Resize to 40x12 and back while typing: the edit goes on.
t_resize() {
	new_test resize
	start "$RUN lightweight.truck"
	wait_for "67.437 mph" || { end_test; return; }
	down 14
	keys 36
	wait_for "Results (preview)" || { end_test; return; }
	tmux -L "$S" resize-window -t t -x 40 -y 12
	wait_for "Terminal too small" && wait_for "40x12; needs 60x16" ||
	    { end_test; return; }
	tmux -L "$S" resize-window -t t -x 80 -y 24
	wait_gone "Terminal too small" && wait_for "Results (preview)" &&
	    keys 00 Enter && wait_for "88.220 mph" && wait_for "3600" &&
	    keys u && wait_for "67.437 mph"
	end_test
}

# 7. Undo, then redo.
t_undo_redo() {
	new_test undo
	start "$RUN lightweight.truck"
	wait_for "67.437 mph" || { end_test; return; }
	down 14
	keys 3600 Enter
	wait_for "88.220 mph" && keys u &&
	    wait_for "Undo: lateral_spring_rate = 2066" && wait_for "67.437 mph" &&
	    wait_gone "[modified]" && keys C-r &&
	    wait_for "Redo: lateral_spring_rate = 3600" && wait_for "88.220 mph" &&
	    wait_for "[modified]"
	end_test
}

# 8. NO_COLOR: no colours, the markers still there, bold/reverse instead.
t_no_color() {
	new_test nocolor
	start -e NO_COLOR=1 "$RUN lightweight.truck"
	wait_for "67.437 mph" || { end_test; return; }
	down 12
	keys Enter C-u 4000 Enter
	down 2
	keys Enter C-u 100 Enter
	if wait_for "1.476 Hz ▲"; then
		capture -e | grep -q "$ESC\\[3[0-7]m" &&
		    bad "colour used under NO_COLOR"
		capture -e | grep -Eq "$ESC\\[([0-9;]*;)?7(;[0-9;]*)?m($ESC\\[[0-9;]*m)*1\\.476" ||
		    bad "no reverse video on the out-of-band value"
	fi
	wait_for "Roll natural frequency"
	end_test
}

# The terminal comes back after SIGTERM; the exit code is 128 + 15.
t_sigterm() {
	new_test sigterm
	start "sh -c 'echo \$\$ > $T/pid; exec $RUN lightweight.truck'"
	wait_for "67.437 mph" || { end_test; return; }
	kill -TERM "$(cat "$T/pid")"
	wait_for "[exit 143]" && wait_gone "67.437 mph"
	end_test
}

# Ctrl-Z suspends (the shell's job control takes over) and fg resumes.
t_suspend() {
	new_test suspend
	# bash is part of every Debian system: its absence is a failure.
	if ! command -v bash >/dev/null 2>&1; then
		bad "no bash for job control"
		end_test
		return
	fi
	start "env PS1='prompt\$ ' bash --norc --noprofile -i"
	wait_for 'prompt$' || { end_test; return; }
	# valgrind does not carry out the default action (stop) of a SIGTSTP
	# the program raises, so this one runs the binary on its own.
	keys "'$BIN' lightweight.truck" Enter
	wait_for "67.437 mph" && keys C-z && wait_for "Stopped" &&
	    wait_gone "67.437 mph" && keys "fg" Enter && wait_for "67.437 mph" &&
	    keys q && wait_gone "67.437 mph" && keys 'echo "rc=$?"' Enter &&
	    wait_for "rc=0"
	end_test
}

t_lightweight
t_row15
t_row13_marker
t_save_restart
t_quit_cancel
t_resize
t_undo_redo
t_no_color
t_sigterm
t_suspend
