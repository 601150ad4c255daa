# Editor tests in tmux (tests/tmux.sh runs this file; the helpers are in
# lib.sh): no usable terminal.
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

t_no_terminal
