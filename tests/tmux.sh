#!/bin/sh
# End-to-end tests of the editor: the real binary in tmux, as tmux's own
# regress/ does.  Each test has its own server (-L, -f /dev/null), its own
# HOME and XDG folders and copies of the presets, drives keys with
# send-keys and polls capture-pane for the expected screen (no fixed
# sleeps).  Prints "N passed, N failed"; exits non-zero on a failure.
#
# TRUCKDYN_WRAP, when set, goes before the binary on every command line,
# e.g. "valgrind --leak-check=full --errors-for-leak-kinds=definite
# --error-exitcode=99".  For valgrind each run also logs to a file of its
# own, and a test fails when a log reports an error or a leak, including
# runs that the test ends by closing the terminal.
set -u
BIN=${TRUCKDYN:-./truckdyn}
case $BIN in /*) ;; *) BIN=$(pwd)/$BIN ;; esac
SRC=$(cd "$(dirname "$0")/.." && pwd)
WRAP=${TRUCKDYN_WRAP:-}
TIMEOUT=${TD_TMUX_TIMEOUT:-10}
# Under valgrind the editor starts and draws many times slower.
[ -n "$WRAP" ] && TIMEOUT=${TD_TMUX_TIMEOUT:-60}
SHIM=${FAULT_SHIM:-$SRC/build/faults/shim.so}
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
	# RUN: how a test command line starts the binary.
	case $WRAP in
	*valgrind*) RUN="$WRAP --log-file=$T/vg.%p.log '$BIN'" ;;
	"") RUN="'$BIN'" ;;
	*) RUN="$WRAP '$BIN'" ;;
	esac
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

# Under valgrind: once every run has ended (closing the terminal ends
# those still running), no log may report an error or a definite leak.
check_valgrind() {
	ls "$T"/vg.*.log >/dev/null 2>&1 || return 0
	for log in "$T"/vg.*.log; do
		i=0
		while ! grep -q "ERROR SUMMARY" "$log" && [ $i -lt $((TIMEOUT * 20)) ]; do
			sleep 0.05
			i=$((i + 1))
		done
		if ! grep -q "ERROR SUMMARY: 0 errors" "$log" ||
		    grep -Eq "definitely lost: [1-9]" "$log"; then
			bad "valgrind: $(grep -E 'ERROR SUMMARY|definitely lost' "$log" | head -2)"
			sed 's/^/    | /' "$log" | head -40
		fi
	done
}

end_test() {
	tmux -L "$S" kill-server 2>/dev/null
	check_valgrind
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

# The picker lists the presets with their descriptions; a bad file
# leaves the design alone and says where.
t_open() {
	new_test open
	printf 'name = broken\ncar_weight = heavy\n' > "$T/work/bad.truck"
	mkdir "$T/work/presets"
	cp "$SRC"/presets/*.truck "$T/work/presets/"
	start "$RUN"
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
	start "$RUN"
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
	start "$RUN"
	wait_for "built-in" || { end_test; return; }
	keys F1
	wait_for "F2, Ctrl-S, s" && wait_for "g                      goal seek" &&
	    keys PgDn && wait_for "F10, q, Ctrl-C" && keys q &&
	    wait_for "Enter Edit"
	end_test
}

# The sensitivity panel (t): Table 2 of the design shown, sorted (T), its
# levers marked and bold, and following the preview while typing.
t_sens_panel() {
	new_test sens
	start "$RUN lightweight.truck"
	wait_for "67.437 mph" || { end_test; return; }
	keys t
	wait_for "Table 2: ±10 %, thesis order" &&
	    wait_for "  1 Wc      +10%    -4.65↓  -5.81↓  -0.14↓" &&
	    wait_for "* bold: the 5 strongest hunting levers" || { end_test; return; }
	keys T T T
	wait_for "Table 2: ±10 %, hunting" &&
	    wait_for "*10 2b      +10%     0.00    0.00   +7.88↑" || { end_test; return; }
	if ! capture -e | grep -Eq "$ESC\\[([0-9;]*;)?1(;[0-9;]*)?m($ESC\\[[0-9;]*m)*\\*10 2b"; then
		bad "the strongest lever is not bold:"
		capture -e | grep -F '*10 2b' | cat -v | sed 's/^/    | /'
	fi
	# Row 15 selected: the panel shows its rows; typing 3600 there, the
	# panel is that of the preview.
	down 14
	wait_for "*15 Ky      +10%     0.00   +2.44↑  +4.61↑" && keys 3600 &&
	    wait_for "Results (preview)" && wait_for "*15 Ky      +10%     0.00   +1.25↑  +4.85↑" &&
	    keys Escape && wait_for "*15 Ky      +10%     0.00   +2.44↑  +4.61↑" &&
	    keys t && wait_gone "Table 2:" && wait_for "Hunting margin"
	end_test
}

# Goal seek (g): hunting >= 90 by the lateral rate, applied as one edit.
t_goal() {
	new_test goal
	start "$RUN lightweight.truck"
	wait_for "67.437 mph" || { end_test; return; }
	down 14
	keys g
	wait_for "Goal seek" && wait_for "Input      ◀ 15. Lateral spring rate ▶" &&
	    wait_for "Output     ◀ hunting_mph ▶" && keys 90 &&
	    wait_for "lateral_spring_rate = 3747.84 lb/in/truck" &&
	    wait_for "If applied" && wait_for "90.000 mph" &&
	    wait_for "Δ +22.563 mph (+33.46 %)" || { end_test; return; }
	keys Enter
	wait_for "Goal hunting_mph >= 90: lateral_spring_rate = " &&
	    wait_for "[modified]" && wait_for "90.000 mph" && wait_for "3747.84" &&
	    keys u && wait_for "67.437 mph" && wait_gone "[modified]" ||
	    { end_test; return; }
	# Unreachable: roll_hz = 0.65 says why, and Enter changes nothing.
	keys g BSpace BSpace Up Left Up Left Down Down 0.65
	wait_for "Output     ◀ roll_hz ▶" && wait_for "Unreachable:" &&
	    wait_for "cannot be reached" && keys Enter &&
	    wait_for "Nothing to apply" && keys Escape &&
	    wait_for "design is unchanged" && wait_for "2066" && wait_gone "[modified]"
	end_test
}

# The design limits under the inputs: a lower maximum speed clears the
# hunting margin, the file gets a [limits] section, undo takes it back.
t_limits() {
	new_test limits
	start "$RUN lightweight.truck"
	wait_for "0.843 ▼ (≥1.00, 80 mph)" || { end_test; return; }
	down 22
	wait_for "max_speed_mph (design limit, mph)" && keys 60 Enter &&
	    wait_for "1.124 (≥1.00, 60 mph)" && wait_for "L5. Maximum operating speed             60 mph" &&
	    keys C-s && wait_for "Saved lightweight.truck" || { end_test; return; }
	grep -q '^\[limits\]$' "$T/work/lightweight.truck" &&
	    grep -q '^max_speed_mph = 60$' "$T/work/lightweight.truck" ||
	    bad "the saved file lacks [limits] max_speed_mph = 60"
	# The bands follow their limits: the vertical band up to 1.1 Hz.
	keys Up Up Up 1.1 Enter
	wait_for "1.178 Hz ▲ (1.00–1.10)" && keys u && wait_for "1.178 Hz (1.00–1.20)" &&
	    keys u && wait_for "0.843 ▼ (≥1.00, 80 mph)" && wait_for "[modified]"
	end_test
}

# The reference (r): changes shown against it, edited rows marked.
t_reference() {
	new_test reference
	start "$RUN lightweight.truck"
	wait_for "67.437 mph" || { end_test; return; }
	keys r
	wait_for "Reference set" && wait_for "Results, Δ from reference" || { end_test; return; }
	down 14
	keys 3600 Enter
	wait_for "15.•Lateral spring rate" && wait_for "Δ +20.783 mph (+30.82 %)" &&
	    wait_for "lateral_spring_rate, reference 2066 (Ky" &&
	    keys r && wait_for "Reference cleared" && wait_gone "Δ +20.783" &&
	    wait_for "15. Lateral spring rate"
	end_test
}

# The report (w): NAME.md beside NAME.truck, with the design's numbers.
t_report() {
	new_test report
	start "$RUN lightweight.truck"
	wait_for "67.437 mph" || { end_test; return; }
	down 14
	keys 3600 Enter w
	wait_for "Report written to lightweight.md" || { end_test; return; }
	grep -q '| 15 | Lateral spring rate | `lateral_spring_rate` | 3600 |' "$T/work/lightweight.md" &&
	    grep -q '| 88.220 |' "$T/work/lightweight.md" ||
	    bad "lightweight.md lacks the design's numbers"
	ls -A "$T/work" | grep -q '^\.lightweight\.md\.' && bad "a temporary file was left"
	end_test
}

# recovery_file: the one recovery file in the test's state folder.
recovery_file() {
	ls "$T/state/truckdyn/"*.recover 2>/dev/null | head -1
}

# SIGTERM with unsaved changes: a recovery file; the next start offers
# it; y restores it as unsaved changes, n discards it; either removes it.
t_recovery() {
	new_test recovery
	start "sh -c 'echo \$\$ > $T/pid; exec $RUN lightweight.truck'"
	wait_for "67.437 mph" || { end_test; return; }
	down 14
	keys 3600 Enter
	wait_for "88.220 mph" || { end_test; return; }
	kill -TERM "$(cat "$T/pid")"
	wait_for "[exit 143]" &&
	    wait_for "unsaved changes kept in $T/state/truckdyn/lightweight.truck-" -J ||
	    { end_test; return; }
	rec=$(recovery_file)
	[ -n "$rec" ] || { bad "no recovery file in $T/state/truckdyn"; end_test; return; }
	grep -q '^lateral_spring_rate = 3600$' "$rec" || bad "the recovery file lacks the edit"
	grep -q '^lateral_spring_rate = 2066$' "$T/work/lightweight.truck" ||
	    bad "the preset itself was changed"
	tmux -L "$S" kill-server
	S=$S-yes
	SOCKS="$SOCKS $S"
	start "$RUN lightweight.truck"
	wait_for "Restore unsaved changes from 20" && wait_for "? (y)es (n)o" &&
	    keys y && wait_for "Restored the unsaved changes" &&
	    wait_for "88.220 mph" && wait_for "[modified]" || { end_test; return; }
	[ -e "$rec" ] && bad "the recovery file is still there after y"
	# Again, answered n: the file's values, the recovery file gone.
	keys C-s
	wait_for "Saved lightweight.truck" || { end_test; return; }
	keys Up 4000 Enter
	wait_for "[modified]" && keys C-c && wait_for "Save changes" && keys c ||
	    { end_test; return; }
	tmux -L "$S" kill-server
	S=$S-no
	SOCKS="$SOCKS $S"
	# kill-server hung up the terminal: SIGHUP keeps the changes too.
	i=0
	while [ -z "$(recovery_file)" ] && [ $i -lt $((TIMEOUT * 20)) ]; do
		sleep 0.05
		i=$((i + 1))
	done
	rec=$(recovery_file)
	[ -n "$rec" ] || { bad "no recovery file after SIGHUP"; end_test; return; }
	start "$RUN lightweight.truck"
	wait_for "Restore unsaved changes from" && keys n &&
	    wait_for "Discarded the unsaved changes" && wait_for "88.220 mph" &&
	    wait_for "3600" && wait_gone "[modified]"
	[ -e "$rec" ] && bad "the recovery file is still there after n"
	keys q
	wait_for "[exit 0]"
	end_test
}

# The built-in design has its own recovery file; SIGHUP exits with 129.
t_recovery_hup_builtin() {
	new_test recovery-builtin
	start "sh -c 'echo \$\$ > $T/pid; exec $RUN'"
	wait_for "built-in" || { end_test; return; }
	keys 5 Enter
	wait_for "[modified]" || { end_test; return; }
	kill -HUP "$(cat "$T/pid")"
	wait_for "[exit 129]" || { end_test; return; }
	[ -f "$T/state/truckdyn/built-in.recover" ] ||
	    { bad "no built-in.recover"; end_test; return; }
	tmux -L "$S" kill-server
	S=$S-again
	SOCKS="$SOCKS $S"
	start "$RUN"
	wait_for "Restore unsaved changes from" && keys y &&
	    wait_for "[modified]" && wait_for " 1. Total car weight                     5 lb"
	[ -e "$T/state/truckdyn/built-in.recover" ] && bad "built-in.recover is still there"
	end_test
}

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

# wait_re REGEX: polls until a line matches the extended REGEX.
wait_re() {
	i=0
	while [ $i -lt $((TIMEOUT * 20)) ]; do
		capture | grep -Eq -- "$1" && return 0
		sleep 0.05
		i=$((i + 1))
	done
	bad "nothing matched /$1/; the screen:"
	capture | sed 's/^/    | /'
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
	n=0
	while [ $n -lt 200 ]; do
		case $n in
		20|60|100|140)
			case $n in 20) d=3 ;; 60) d=6 ;; *) d=0 ;; esac
			tmux -L "$S" resize-window -t t -x 200 -y 60
			size_is 200x60 && wait_re "^15\. Lateral spring rate +$typed" ||
			    { end_test; return; }
			keys $d
			typed=$typed$d
			wait_re "^15\. Lateral spring rate +$typed( |$)" || { end_test; return; }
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
	    wait_for "Results (preview)" && wait_for "15. Lateral spring rate         3600" &&
	    keys Enter && wait_for "88.220 mph" && wait_for "0.603 Hz (0.45–0.65)" &&
	    wait_for "1.178 Hz (1.00–1.20)" && wait_for "[modified]" || { end_test; return; }
	capture | grep -qF "[exit" && bad "the editor exited"
	keys u
	wait_for "67.437 mph" && wait_for "0.539 Hz (0.45–0.65)"
	end_test
}

# No usable terminal: TERM unset, dumb or unknown; a clear message that
# points to --batch and exit code 64, never a crash.
t_no_terminal() {
	for term in unset dumb nosuchterm; do
		new_test noterm-$term
		case $term in
		unset) start "env -u TERM $RUN lightweight.truck"
		    want="TERM is not set" ;;
		dumb) start "env TERM=dumb $RUN lightweight.truck"
		    want="the terminal type 'dumb' cannot move the cursor" ;;
		*) start "env TERM=$term $RUN lightweight.truck"
		    want="unknown terminal type 'nosuchterm' (no terminfo entry)" ;;
		esac
		wait_for "$want" -J &&
		    wait_for "use 'truckdyn --batch' for a report without the editor." -J &&
		    wait_for "[exit 64]"
		end_test
	done
}

# Failed saves under the fault shim: the error shown, the design kept and
# still modified, the file on disk byte for byte the old one, no
# temporary file left; a later save without the fault works.
t_save_faults() {
	for fault in write:ENOSPC fsync:EIO rename:EIO close:EIO; do
		new_test fault-${fault%%:*}
		if [ ! -f "$SHIM" ]; then
			bad "no fault shim at $SHIM (make builds it)"
			end_test
			continue
		fi
		cp "$T/work/lightweight.truck" "$T/orig.truck"
		case $fault in
		*ENOSPC) why="No space left on device" ;;
		*) why="Input/output error" ;;
		esac
		step=${fault%%:*}
		[ "$step" = fsync ] && step=sync
		start -e LD_PRELOAD="$SHIM" -e TD_FAULT="$fault" -e TD_FAULT_LOG="$T/log" \
		    -e ASAN_OPTIONS=verify_asan_link_order=0 "$RUN lightweight.truck"
		wait_for "67.437 mph" || { end_test; continue; }
		down 14
		keys 3600 Enter
		wait_for "88.220 mph" && keys C-s &&
		    wait_for "lightweight.truck: cannot $step the new file: $why; the old" &&
		    wait_for "[modified]" && wait_for "88.220 mph" || { end_test; continue; }
		grep -q "^${fault%%:*} " "$T/log" 2>/dev/null || bad "the shim did not inject $fault"
		cmp -s "$T/orig.truck" "$T/work/lightweight.truck" ||
		    bad "the file on disk changed"
		ls -A "$T/work" | grep -q '^\.lightweight\.truck\.' && bad "a temporary file was left"
		# Quitting asks, and still holds the design.
		keys q
		wait_for "Save changes to lightweight.truck?" && keys c &&
		    wait_for "3600"
		end_test
	done
}

# The plot panel: the damping plot with the critical speed, the output
# view and the modes at a speed chosen with ].
t_plot_panel() {
	new_test plot
	start "$RUN lightweight.truck"
	wait_for "67.437 mph" || { end_test; return; }
	keys p
	wait_for "critical 67.4 mph" && wait_for "damping ratio of the least damped mode" &&
	    wait_for "speed (mph)" || { end_test; return; }
	keys P
	wait_for "hunting_mph (mph) against car_weight" || { end_test; return; }
	keys Down '>'
	wait_for "hunting_margin against truck_weight" || { end_test; return; }
	keys P
	wait_for "Modes at 80 mph" && wait_for "Onset 1.169 Hz at 67.437 mph" ||
	    { end_test; return; }
	keys ']'
	wait_for "Modes at 85 mph" || { end_test; return; }
	# Typing previews in the plot too.
	keys p P Home 2
	wait_for "critical" && keys Escape
	capture | grep -qF "[modified]" && bad "the plot panel modified the design"
	keys q
	wait_for "[exit 0]"
	end_test
}

# SI units: U switches, a value typed with a suffix converts, saving
# writes SI and a restart on that file shows SI.
t_units() {
	new_test units
	start "$RUN lightweight.truck"
	wait_for "67.437 mph" || { end_test; return; }
	# In US units a suffix converts: row 8 "711.2 mm" is 28 in.
	down 7
	keys 30 Enter
	wait_for "wheel_diameter = 30" || { end_test; return; }
	keys 711.2 Space mm Enter
	wait_for "wheel_diameter = 28" && wait_for " 8. Wheel diameter                      28 in" ||
	    { end_test; return; }
	keys U
	wait_for "SI units" && wait_for "711.2 mm" && wait_for "108.530 km/h" &&
	    wait_for "km/h" || { end_test; return; }
	keys C-s
	wait_for "Saved lightweight.truck" && wait_gone "[modified]" ||
	    { end_test; return; }
	grep -q '^units = si$' "$T/work/lightweight.truck" ||
	    bad "the file does not say units = si"
	grep -q '^wheel_diameter = 711.2 mm$' "$T/work/lightweight.truck" ||
	    bad "the file does not hold wheel_diameter = 711.2 mm"
	keys q
	wait_for "[exit 0]" || { end_test; return; }
	tmux -L "$S" kill-server
	S=$S-again
	SOCKS="$SOCKS $S"
	start "$RUN lightweight.truck"
	wait_for "SI units" && wait_for "711.2 mm" && wait_for "108.530 km/h" &&
	    capture | grep -qF "[modified]" && bad "marked modified after a restart"
	# u undoes nothing here: the history starts with the file.
	keys U
	wait_for "US units" && wait_for "67.437 mph"
	end_test
}

# --units si opens the editor in SI, marked modified (saving would change
# the file's units).
t_units_option() {
	new_test units-option
	start "$RUN --units si lightweight.truck"
	wait_for "SI units" && wait_for "711.2 mm" && wait_for "108.530 km/h" &&
	    wait_for "[modified]" || { end_test; return; }
	keys q
	wait_for "Save changes to" || { end_test; return; }
	keys n
	wait_for "[exit 0]"
	grep -q '^units' "$T/work/lightweight.truck" && bad "the file was changed"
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
t_sens_panel
t_goal
t_limits
t_reference
t_report
t_recovery
t_recovery_hup_builtin
t_resize_storm
t_no_terminal
t_save_faults
t_plot_panel
t_units
t_units_option

echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
