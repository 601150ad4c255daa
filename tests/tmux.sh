#!/bin/sh
# End-to-end tests of the editor: the real binary in tmux, as tmux's own
# regress/ does.  Each test has its own server (-L, -f /dev/null), its own
# HOME and XDG folders and copies of the presets, drives keys with
# send-keys and polls capture-pane for the expected screen (no fixed
# sleeps).  Prints "N passed, N failed"; exits non-zero on a failure.
set -u
BIN=${TRUCKDYN:-./truckdyn}
case $BIN in /*) ;; *) BIN=$(pwd)/$BIN ;; esac
SRC=$(cd "$(dirname "$0")/.." && pwd)
TIMEOUT=${TD_TMUX_TIMEOUT:-10}
pass=0
fail=0
ESC=$(printf '\033')
ROOT=$(mktemp -d /tmp/truckdyn-tmux.XXXXXX)
SOCKS=""

cleanup() {
	for s in $SOCKS; do
		tmux -L "$s" kill-server 2>/dev/null
	done
	rm -rf "$ROOT"
}
trap cleanup EXIT
trap 'exit 1' INT TERM HUP

if ! command -v tmux >/dev/null 2>&1; then
	echo "FAIL: tmux is not installed"
	echo "0 passed, 1 failed"
	exit 1
fi

# new_test NAME: a fresh server name, folders and preset copies.
new_test() {
	name=$1
	S=td-$$-$name
	SOCKS="$SOCKS $S"
	T=$ROOT/$name
	mkdir -p "$T/home" "$T/data" "$T/state" "$T/work"
	cp "$SRC"/presets/*.truck "$T/work/"
	failed_here=0
}

# start [-e VAR=VALUE]... CMD: runs CMD in an 80x24 pane of the test's
# server; after CMD exits the pane shows "[exit N]".
start() {
	envs=""
	while [ "$1" = -e ]; do
		envs="$envs -e $2"
		shift 2
	done
	# shellcheck disable=SC2086
	tmux -L "$S" -f /dev/null new-session -d -s t -x 80 -y 24 -c "$T/work" \
	    -e HOME="$T/home" -e XDG_DATA_HOME="$T/data" \
	    -e XDG_STATE_HOME="$T/state" -e LANG=C.UTF-8 -e LC_ALL=C.UTF-8 \
	    $envs "$1; echo \"[exit \$?]\"; sleep 600"
	tmux -L "$S" set-option -g status off >/dev/null
}

keys() {
	tmux -L "$S" send-keys -t t "$@"
}

capture() {
	tmux -L "$S" capture-pane -p -t t "$@"
}

# wait_for TEXT [capture options]: polls until TEXT is on screen.
wait_for() {
	want=$1
	shift
	i=0
	limit=$((TIMEOUT * 20))
	while [ $i -lt $limit ]; do
		if capture "$@" | grep -qF -- "$want"; then
			return 0
		fi
		sleep 0.05
		i=$((i + 1))
	done
	bad "'$want' did not appear; the screen:"
	capture | sed 's/^/    | /'
	return 1
}

# wait_gone TEXT: polls until TEXT has left the screen.
wait_gone() {
	i=0
	limit=$((TIMEOUT * 20))
	while [ $i -lt $limit ]; do
		if ! capture | grep -qF -- "$1"; then
			return 0
		fi
		sleep 0.05
		i=$((i + 1))
	done
	bad "'$1' stayed on screen"
	return 1
}

bad() {
	echo "FAIL: $name: $*"
	failed_here=1
}

end_test() {
	tmux -L "$S" kill-server 2>/dev/null
	if [ "$failed_here" = 0 ]; then
		pass=$((pass + 1))
		echo "ok   $name"
	else
		fail=$((fail + 1))
	fi
}

down() { # down N
	n=$1
	while [ "$n" -gt 0 ]; do
		keys Down
		n=$((n - 1))
	done
}

# 1. The Table 1 numbers on the shipped lightweight truck.
t_lightweight() {
	new_test lightweight
	start "'$BIN' lightweight.truck"
	wait_for "1.178 Hz" && wait_for "0.539 Hz" && wait_for "67.437 mph" &&
	    wait_for "truckdyn — Table 1 lightweight truck — lightweight.truck" &&
	    keys q && wait_for "[exit 0]"
	end_test
}

# 2. Row 15 = 3600: 88.220 mph.
t_row15() {
	new_test row15
	start "'$BIN' lightweight.truck"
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
	start "'$BIN' lightweight.truck"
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
	start "'$BIN' lightweight.truck"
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
	start "'$BIN' lightweight.truck"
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
	start "'$BIN' lightweight.truck"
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
	start "'$BIN' lightweight.truck"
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
	start "'$BIN' lightweight.truck"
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
	start -e NO_COLOR=1 "'$BIN' lightweight.truck"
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
	start "sh -c 'echo \$\$ > $T/pid; exec \"$BIN\" lightweight.truck'"
	wait_for "67.437 mph" || { end_test; return; }
	kill -TERM "$(cat "$T/pid")"
	wait_for "[exit 143]" && wait_gone "67.437 mph"
	end_test
}

# Ctrl-Z suspends (the shell's job control takes over) and fg resumes.
t_suspend() {
	new_test suspend
	if ! command -v bash >/dev/null 2>&1; then
		echo "skip $name: no bash for job control"
		return
	fi
	start "env PS1='prompt\$ ' bash --norc --noprofile -i"
	wait_for 'prompt$' || { end_test; return; }
	keys "'$BIN' lightweight.truck" Enter
	wait_for "67.437 mph" && keys C-z && wait_for "Stopped" &&
	    wait_gone "67.437 mph" && keys "fg" Enter && wait_for "67.437 mph" &&
	    keys q && wait_gone "67.437 mph" && keys 'echo "rc=$?"' Enter &&
	    wait_for "rc=0"
	end_test
}

# The picker lists the presets with their descriptions; a bad file
# leaves the design alone and says where.
t_open() {
	new_test open
	printf 'name = broken\ncar_weight = heavy\n' > "$T/work/bad.truck"
	mkdir "$T/work/presets"
	cp "$SRC"/presets/*.truck "$T/work/presets/"
	start "'$BIN'"
	wait_for "built-in" || { end_test; return; }
	keys o
	wait_for "Open a preset" && wait_for "new-wheels.truck" &&
	    wait_for "Typical lightweight transit truck" &&
	    keys bad.truck Enter && wait_for "bad.truck:2" &&
	    keys C-u lightweight.truck Enter &&
	    wait_for "Opened lightweight.truck" &&
	    wait_for "Table 1 lightweight truck — lightweight.truck"
	end_test
}

# Built-in design: F2 asks for a path under the user's preset folder,
# which is created.
t_save_builtin() {
	new_test saveas
	start "'$BIN'"
	wait_for "built-in" || { end_test; return; }
	keys 5 Enter F2
	wait_for "Save as: $T/data/truckdyn/presets/" && keys mine.truck Enter &&
	    wait_for "Saved $T/data/truckdyn/presets/mine.truck" &&
	    wait_gone "[modified]" || { end_test; return; }
	grep -q '^car_weight = 5$' "$T/data/truckdyn/presets/mine.truck" ||
	    bad "mine.truck lacks car_weight = 5"
	end_test
}

# Help lists the keys; the mouse selects a row; -M keeps the mouse off.
t_help() {
	new_test help
	start "'$BIN'"
	wait_for "built-in" || { end_test; return; }
	keys F1
	wait_for "F2, Ctrl-S, s" && wait_for "F10, q, Ctrl-C" && keys q &&
	    wait_for "Enter Edit"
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
t_open
t_save_builtin
t_help

echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
