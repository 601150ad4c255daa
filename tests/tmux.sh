#!/bin/sh
# End-to-end tests of the editor: the real binary in tmux, as tmux's own
# regress/ does.  Each test has its own server (-L, -f /dev/null), its own
# HOME and XDG folders and copies of the presets, drives keys with
# send-keys and polls capture-pane for the expected screen (no fixed
# sleeps).  Prints "N passed, N failed"; exits non-zero on a failure.
# The tests are in tests/tmux/, a file a topic, run in the order of their
# names in this one shell with the helpers of tests/tmux/lib.sh; a new
# topic is a new file.
#   sh tests/tmux.sh [TOPIC...]   e.g. "sh tests/tmux.sh 80-plot-units"
#
# TRUCKDYN_WRAP, when set, goes before the binary on every command line,
# e.g. "valgrind --leak-check=full --errors-for-leak-kinds=definite
# --error-exitcode=99".  For valgrind each run also logs to a file of its
# own, and a test fails when a log reports an error or a leak, including
# runs that the test ends by closing the terminal.
set -u
TMUX_TESTS=$(cd "$(dirname "$0")" && pwd)/tmux
. "$TMUX_TESTS/lib.sh"

if [ $# -gt 0 ]; then
	for t in "$@"; do
		if [ -f "$TMUX_TESTS/${t%.sh}.sh" ]; then
			. "$TMUX_TESTS/${t%.sh}.sh"
		else
			echo "FAIL: no topic $t in $TMUX_TESTS"
			fail=$((fail + 1))
		fi
	done
else
	for t in "$TMUX_TESTS"/[0-9]*.sh; do
		. "$t"
	done
fi

echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
