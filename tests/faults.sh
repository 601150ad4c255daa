#!/bin/sh
# Faults while saving: `truckdyn --batch --set ... --write FILE FILE` with
# write, fsync, close, rename or the temporary file's creation failing
# (tests/faults/shim.c, loaded with LD_PRELOAD), and with the process
# killed at fixed points of the save.  After each failure: the documented
# exit code, a message naming the file, the old file byte for byte, and
# no temporary file left beside it.  After a kill: the old file or the
# complete new one, never anything else.
set -u
BIN=${TRUCKDYN:-./truckdyn}
SRC=$(cd "$(dirname "$0")/.." && pwd)
SHIM=${FAULT_SHIM:-$SRC/build/faults/shim.so}
T=$(mktemp -d /tmp/truckdyn-faults.XXXXXX)
trap 'chmod -R u+w "$T" 2>/dev/null; rm -rf "$T"' EXIT
export HOME="$T/home" XDG_DATA_HOME="$T/home/data" XDG_STATE_HOME="$T/home/state"
# A binary built with gcc's shared AddressSanitizer wants to be first.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0"
mkdir -p "$HOME" "$T/d"
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }

if [ ! -f "$SHIM" ]; then
	bad "no fault shim at $SHIM (make builds it)"
	echo "$pass passed, $fail failed"
	exit 1
fi

F=$T/d/design.truck
cp "$SRC/presets/lightweight.truck" "$T/old.truck"
# The new version: the same design saved with no fault.
"$BIN" --batch --set lateral_spring_rate=3600 --write "$T/new.truck" \
    "$T/old.truck" >/dev/null 2>"$T/err" || bad "saving without a fault: $(cat "$T/err")"
cmp -s "$T/old.truck" "$T/new.truck" && bad "the new version equals the old one"

# save [ENV=VALUE...]: the old file in place, then a save under the shim;
# sets rc and leaves stderr in $T/err and the shim's log in $T/log.
save() {
	cp "$T/old.truck" "$F"
	rm -f "$T/log"
	env LD_PRELOAD="$SHIM" TD_FAULT_LOG="$T/log" "$@" \
	    "$BIN" --batch --set lateral_spring_rate=3600 --write "$F" "$F" \
	    >"$T/out" 2>"$T/err"
	rc=$?
}
temps() { ls -A "$T/d" | grep '^\.design\.truck\.' ; }
# injected WHAT: the shim's log says the fault happened.
injected() {
	if [ -f "$T/log" ] && grep -q "^$1 " "$T/log"; then ok
	else bad "$name: the fault '$1' was not injected; log: $(cat "$T/log" 2>/dev/null)"; fi
}

# failure NAME RC FRAGMENT ENV...: a save that must fail cleanly.
failure() {
	name=$1 want=$2 frag=$3
	shift 3
	save "$@"
	[ "$rc" = "$want" ] && ok || bad "$name: exit $rc, expected $want; stderr: $(cat "$T/err")"
	grep -qF -- "truckdyn: $F: " "$T/err" && ok || bad "$name: message does not name the file: $(cat "$T/err")"
	grep -qF -- "$frag" "$T/err" && ok || bad "$name: '$frag' not in: $(cat "$T/err")"
	[ "$(wc -l <"$T/err")" = 1 ] && ok || bad "$name: more than one line: $(cat "$T/err")"
	cmp -s "$F" "$T/old.truck" && ok || bad "$name: the old file changed"
	[ -z "$(temps)" ] && ok || bad "$name: temporary file left: $(temps)"
	rm -f "$T"/d/.design.truck.*
}

# The shim alone changes nothing.
save
[ "$rc" = 0 ] && cmp -s "$F" "$T/new.truck" && [ -z "$(temps)" ] && ok ||
    bad "a save under the shim with no fault: exit $rc, $(cat "$T/err")"
[ ! -f "$T/log" ] && ok || bad "the shim logged a fault that was not asked for"

old="the old file is unchanged"
nospc="No space left on device"
eio="Input/output error"
for e in ENOSPC EIO; do
	msg=$nospc; [ $e = EIO ] && msg=$eio
	failure "write $e" 74 "cannot write the new file: $msg; $old" TD_FAULT=write:$e
	injected write
	failure "fsync $e" 74 "cannot sync the new file: $msg; $old" TD_FAULT=fsync:$e
	injected fsync
	failure "close $e" 74 "cannot close the new file: $msg; $old" TD_FAULT=close:$e
	injected close
	failure "rename $e" 74 "cannot rename the new file: $msg; $old" TD_FAULT=rename:$e
	injected rename
done
# The disk fills up part way: a short write, then ENOSPC.
failure "short write then ENOSPC" 74 "cannot write the new file: $nospc" \
    TD_FAULT=write:ENOSPC TD_FAULT_SHORT=1
injected short-write
injected write
failure "quota exceeded" 74 "cannot write the new file: Disk quota exceeded" TD_FAULT=write:EDQUOT
injected write
failure "file too large" 74 "cannot write the new file: File too large" TD_FAULT=write:EFBIG
injected write
# No room even for the temporary file: an I/O error, not "cannot create".
failure "no space for the temporary file" 74 "cannot create file in $T/d: $nospc" \
    TD_FAULT=mkstemp:ENOSPC
injected mkstemp

# A read-only folder.  Root writes into any folder whatever its mode, so
# there the shim makes the temporary file's creation fail as the kernel
# would; otherwise the folder really is read-only.  Either way it runs.
failure "read-only file system" 73 "cannot create file in $T/d: Read-only file system" \
    TD_FAULT=mkstemp:EROFS
injected mkstemp
if [ "$(id -u)" = 0 ]; then
	failure "read-only folder (as root: simulated)" 73 \
	    "cannot create file in $T/d: Permission denied" TD_FAULT=mkstemp:EACCES
	injected mkstemp
else
	cp "$T/old.truck" "$F"
	chmod a-w "$T/d"
	"$BIN" --batch --set lateral_spring_rate=3600 --write "$F" "$F" >"$T/out" 2>"$T/err"
	rc=$?
	chmod u+w "$T/d"
	[ "$rc" = 73 ] && ok || bad "read-only folder: exit $rc, expected 73"
	grep -qF "truckdyn: $F: cannot create file in $T/d: Permission denied" "$T/err" && ok ||
	    bad "read-only folder: $(cat "$T/err")"
	cmp -s "$F" "$T/old.truck" && ok || bad "read-only folder: the old file changed"
	[ -z "$(temps)" ] && ok || bad "read-only folder: temporary file left"
fi

# A new file (none there before) that cannot be written: nothing is left.
rm -f "$T/log"
env LD_PRELOAD="$SHIM" TD_FAULT=write:ENOSPC TD_FAULT_LOG="$T/log" \
    "$BIN" --batch --write "$T/d/fresh.truck" >/dev/null 2>"$T/err"
rc=$?
name="new file, write ENOSPC"
[ "$rc" = 74 ] && ok || bad "$name: exit $rc"
injected write
[ -z "$(ls -A "$T/d" | grep fresh)" ] && ok || bad "$name: left $(ls -A "$T/d" | grep fresh)"

# The folder's own fsync, after the rename, failing loses nothing: the
# save has happened (the second fsync is the folder's).
save TD_FAULT=fsync:EIO TD_FAULT_FILE='*' TD_FAULT_NTH=2
name="fsync of the folder"
[ "$rc" = 0 ] && ok || bad "$name: exit $rc: $(cat "$T/err")"
injected fsync
grep -q " $T/d\$" "$T/log" && ok || bad "$name: the fault hit another file: $(cat "$T/log")"
cmp -s "$F" "$T/new.truck" && ok || bad "$name: the file is not the new version"
[ -z "$(temps)" ] && ok || bad "$name: temporary file left"

# SIGKILL at each point of the save.  The file on disk must be the old
# version before the rename and the new one after it: never a mixture.
for point in mid-write after-write after-fsync before-rename after-rename; do
	name="SIGKILL $point"
	save TD_FAULT=kill:$point
	[ "$rc" = 137 ] && ok || bad "$name: exit $rc, expected 137 (killed)"
	injected kill
	if cmp -s "$F" "$T/old.truck"; then got=old
	elif cmp -s "$F" "$T/new.truck"; then got=new
	else got=neither; fi
	want=old; [ $point = after-rename ] && want=new
	[ "$got" = "$want" ] && ok || bad "$name: the file is the $got version, expected the $want one"
	# A kill before the rename leaves the temporary file (nothing can
	# remove it); it is never the target's name.
	if [ $point = after-rename ]; then
		[ -z "$(temps)" ] && ok || bad "$name: temporary file left"
	fi
	rm -f "$T"/d/.design.truck.*
done

echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
