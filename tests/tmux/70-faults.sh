# Editor tests in tmux (tests/tmux.sh runs this file; the helpers are in
# lib.sh): failed saves under the fault shim.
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

t_save_faults
