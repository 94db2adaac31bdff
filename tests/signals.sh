#!/bin/sh
# signals.sh - signals in the full-screen view and the REPL, driven for
# real in tmux.
#
# A hang-up (SIGHUP) ends the view, keeps the unsaved design in a recovery
# file of the session's own in the state directory, gives the terminal
# back (echo and canonical mode, checked by stty after the program) and
# ends the program by the signal (status 129); the next interactive start
# says how many designs wait and where, inside the view under --tui.  A
# second hang-up keeps its own file beside the first.  The recovery write
# never follows a symlink planted in the directory, and a directory that
# others may write in, or another user owns, is refused.  Ctrl-\ (SIGQUIT)
# is the q key: with unsaved changes it asks first.  A crash (SIGSEGV)
# gives the terminal back too.  The REPL keeps unsaved work the same way
# on SIGHUP, at the prompt and during a command.  Prints TAP; skips
# without tmux.
#
# Environment (Makefile.am): HARDPOINT, srcdir, TMUX_BIN.

: "${HARDPOINT:?HARDPOINT must name the program}" "${srcdir:?srcdir must name the source tree}"
. "${srcdir:-.}/tests/tap.sh"
[ "${TMUX_BIN+set}" = set ] || TMUX_BIN=$(command -v tmux || true)
if [ -z "$TMUX_BIN" ] || [ ! -x "$TMUX_BIN" ]; then
	echo "1..0 # SKIP tmux not found"
	exit 0
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/hp-signals.XXXXXX") || exit 1
sock=hp-sig-$$
unset TMUX TMUX_PANE HARDPOINT_RECOVERY
TMUX_TMPDIR=$tmp
export TMUX_TMPDIR
tm() { "$TMUX_BIN" -L "$sock" -f /dev/null "$@"; }
trap 'tm kill-server >/dev/null 2>&1; rm -rf "$tmp"' EXIT
trap 'exit 1' HUP INT TERM
poll() { i=0; while [ $i -lt 100 ]; do "$@" && return 0; sleep 0.1; i=$((i + 1)); done; return 1; }
shows() { tm capture-pane -p -J -t "$1" 2>/dev/null | grep -qF -- "$2"; }
exists() { [ -s "$1" ]; }
rdir=$tmp/state/hardpoint
env="env HOME='$tmp' XDG_STATE_HOME='$tmp/state' TERM=xterm"
# run NAME OUT: the view in session NAME; stty -a after it goes to OUT,
# its exit status to OUT.rc.  The wrapping shell ignores SIGQUIT (without
# job control Ctrl-\ reaches it too); the view installs its own handler.
run() {
	tm new-session -d -s "$1" -x 100 -y 30 \
		"$env sh -c 'trap \"\" QUIT; \"$HARDPOINT\" --tui; echo \$? >\"$2.rc\"; stty -a >\"$2\"; sleep 60'" || return 1
	poll shows "$1" 'Hard points'
}
view_pid() { pgrep -f -n "^$HARDPOINT --tui\$"; }
repl_pid() { pgrep -f -n "^$HARDPOINT -q\$"; }
# repl NAME OUT: the REPL in session NAME; stty -a after it goes to OUT.
repl() {
	tm new-session -d -s "$1" -x 100 -y 30 \
		"$env sh -c '\"$HARDPOINT\" -q 2>\"$2.err\"; echo \$? >\"$2.rc\"; stty -a >\"$2\"; sleep 60'" || return 1
	poll shows "$1" 'hardpoint>'
}
# files: the recovery files in the state directory, one a line.
files() { ls "$rdir" 2>/dev/null | grep '^recovered-.*\.hp$'; }
nfiles() { files | wc -l; }
# recovered FILE Z: FILE (if empty, the newest recovery file) loads and
# has A at z = Z (the preset's is 191.5).
recovered() {
	f=${1:-$rdir/$(files | tail -n 1)}
	[ -s "$f" ] && "$HARDPOINT" -q -c "load $f; diff preset peugeot405" >"$tmp/diff" 2>&1 &&
		grep -q "^+ point A 503.46 687.25 $2\$" "$tmp/diff"
}
sane() { grep -q ' echo ' "$1" && grep -q ' icanon ' "$1"; }

if ! run a "$tmp/stty-hup"; then
	echo "1..0 # SKIP tmux cannot start the view"
	exit 0
fi
tm send-keys -t a + +
poll shows a 'modified'
kill -HUP "$(view_pid)"
poll exists "$tmp/stty-hup" && sane "$tmp/stty-hup"
ok $? "after SIGHUP the terminal has echo and canonical mode back"
[ "$(cat "$tmp/stty-hup.rc")" = 129 ]
ok $? "a hung-up view ends by the signal: status 129 (got $(cat "$tmp/stty-hup.rc"))"
[ "$(nfiles)" -eq 1 ] && [ -s "$rdir/$(files)" ] && "$HARDPOINT" -q -c "load $rdir/$(files); diff preset peugeot405" >"$tmp/diff" 2>&1 &&
	grep -q '^+ point A' "$tmp/diff"
ok $? "SIGHUP keeps the unsaved design (A moved) in a recovery file of its own, which loads"
[ "$(stat -c %a "$rdir/$(files)")" = 600 ]
ok $? "the recovery file is private (mode 600)"
first=$(files)
tm new-session -d -s b -x 100 -y 30 "$env \"$HARDPOINT\"; sleep 60"
poll shows b "1 session that hung up left its unsaved design in $rdir/$first"
ok $? "the next interactive start says where the unsaved design is"

# A second session hangs up: its own file, beside the first.
repl e "$tmp/stty-repl"
tm send-keys -t e 'move A 0 0 2' Enter
poll shows e 'hardpoint*>'
tm send-keys -t e 'sol'
kill -HUP "$(repl_pid)"
poll exists "$tmp/stty-repl" && sane "$tmp/stty-repl"
ok $? "after SIGHUP at the REPL's prompt the terminal has echo and canonical mode back"
[ "$(cat "$tmp/stty-repl.rc")" = 129 ]
ok $? "a hung-up REPL ends by the signal: status 129 (got $(cat "$tmp/stty-repl.rc"))"
second=$(files | grep -vxF "$first")
[ "$(nfiles)" -eq 2 ] && [ -n "$second" ] && recovered "$rdir/$second" 193.5 &&
	"$HARDPOINT" -q -c "load $rdir/$first; diff preset peugeot405" 2>&1 | grep -q '^+ point A' && grep -q "hung up; the unsaved design is in $rdir/$second" "$tmp/stty-repl.err"
ok $? "a second hang-up keeps its own design beside the first's, both load, and says where"
tm new-session -d -s f -x 100 -y 30 "$env \"$HARDPOINT\"; sleep 60"
poll shows f "2 sessions that hung up left their unsaved designs in $rdir"
ok $? "the next REPL start says that 2 designs wait, and where"
run g "$tmp/stty-g"
poll shows g "2 sessions that hung up left their unsaved designs"
ok $? "under --tui the notice is shown inside the view"
tm send-keys -t g q
poll exists "$tmp/stty-g"

# A symlink planted where the next file would go, under every name this
# session could use in the next few seconds (and its temporary names), is
# not followed: the victim stays, the design goes to a name of its own.
rm -f "$rdir"/recovered-*
echo victim >"$tmp/victim"
repl h "$tmp/stty-h"
pid=$(repl_pid)
now=$(date +%s)
for t in 0 1 2 3 4 5 6 7 8 9; do
	stamp=$(date -d "@$((now + t))" +%Y%m%d-%H%M%S)
	for name in "recovered-$stamp-$pid.hp" "recovered-$stamp-$pid.hp.tmp" "recovered-$stamp-$pid-1.hp.tmp"; do
		ln -s "$tmp/victim" "$rdir/$name"
	done
done
tm send-keys -t h 'move A 0 0 3' Enter
poll shows h 'hardpoint*>'
kill -HUP "$pid"
poll exists "$tmp/stty-h"
kept=$(for f in $(files); do [ -L "$rdir/$f" ] || echo "$f"; done)
[ "$(cat "$tmp/victim")" = victim ] && [ "$(echo "$kept" | grep -c .)" -eq 1 ] &&
	recovered "$rdir/$kept" 194.5 && grep -q "the unsaved design is in $rdir/$kept" "$tmp/stty-h.err"
st=$?
ok $st "planted symlinks are not followed: the victim is intact, the design in a file of its own"
[ $st -eq 0 ] || { ls -la "$rdir" | sed 's/^/# /'; diag "$tmp/stty-h.err" "$tmp/victim"; }
rm -f "$rdir"/recovered-*

# A state directory others may write in is not used, at the hang-up and
# at the start: the design goes to the home directory instead; so for one
# another user owns.  A recovery directory (HARDPOINT_RECOVERY) others
# may write in is refused.
homefiles() { ls -a "$tmp" | grep '^\.hardpoint-recovered-.*\.hp$'; }
chmod 777 "$rdir"
repl i "$tmp/stty-i"
tm send-keys -t i 'move A 0 0 4' Enter
poll shows i 'hardpoint*>'
kill -HUP "$(repl_pid)"
poll exists "$tmp/stty-i"
home1=$(homefiles)
[ "$(nfiles)" -eq 0 ] && [ -n "$home1" ] && recovered "$tmp/$home1" 195.5 &&
	grep -q "the unsaved design is in $tmp/$home1" "$tmp/stty-i.err"
st=$?
ok $st "a state directory others may write in is not written to: the design goes to ~/.hardpoint-recovered-*"
[ $st -eq 0 ] || { ls -la "$rdir" | sed 's/^/# /'; diag "$tmp/stty-i.err"; }
tm new-session -d -s j -x 100 -y 30 "$env \"$HARDPOINT\"; sleep 60"
poll shows j "the state directory $rdir is not used: others may write in it; 1 session that hung up left its unsaved design in $tmp/$home1"
ok $? "the next start says the state directory is not used, and why, and where the design is"
chmod 700 "$rdir"
rm -f "$tmp/$home1"
if [ "$(id -u)" -eq 0 ] && chown nobody "$rdir" 2>/dev/null; then
	repl k "$tmp/stty-k"
	tm send-keys -t k 'move A 0 0 5' Enter
	poll shows k 'hardpoint*>'
	kill -HUP "$(repl_pid)"
	poll exists "$tmp/stty-k"
	[ "$(nfiles)" -eq 0 ] && [ -n "$(homefiles)" ] && grep -q "the unsaved design is in $tmp/.hardpoint-rec" "$tmp/stty-k.err"
	ok $? "a state directory another user owns is not written to either"
	chown 0 "$rdir"
	rm -f "$tmp"/.hardpoint-recovered-*
else
	skip "not root: cannot give the state directory to another user"
fi
mkdir -m 777 "$tmp/open"
chmod 777 "$tmp/open"
env0=$env
env="$env HARDPOINT_RECOVERY='$tmp/open'"
repl o "$tmp/stty-o"
tm send-keys -t o 'move A 0 0 6' Enter
poll shows o 'hardpoint*>'
kill -HUP "$(repl_pid)"
poll exists "$tmp/stty-o"
[ -z "$(ls "$tmp/open")" ] && [ -z "$(homefiles)" ] &&
	grep -q "could not keep the unsaved design: others may write in it" "$tmp/stty-o.err"
ok $? "a recovery directory others may write in is refused, and the hang-up says why"
env=$env0

run c "$tmp/stty-quit"
tm send-keys -t c +
poll shows c 'modified'
tm send-keys -t c 'C-\'
poll shows c 'unsaved'
ok $? "Ctrl-\\ in the view asks about the unsaved changes instead of dying"
tm send-keys -t c y
poll exists "$tmp/stty-quit" && sane "$tmp/stty-quit"
ok $? "answering y leaves, with the terminal back"

run d "$tmp/stty-segv"
kill -SEGV "$(view_pid)"
poll exists "$tmp/stty-segv" && sane "$tmp/stty-segv"
ok $? "a crash (SIGSEGV) in the view gives the terminal back"

rm -f "$rdir"/recovered-*
repl l "$tmp/stty-repl2"
# an optimization of about 30 s, which the hang-up must cut short
tm send-keys -t l 'move A 0 0 1; free C 20; optimize global starts 1000 maxeval 10000000' Enter
sleep 0.5
kill -HUP "$(repl_pid)"
poll exists "$tmp/stty-repl2" && sane "$tmp/stty-repl2" && recovered "" 192.5
ok $? "SIGHUP during a long command (optimize) stops it at once and keeps the unsaved design"

# HARDPOINT_RECOVERY names another directory.
rm -f "$rdir"/recovered-*
env="$env HARDPOINT_RECOVERY='$tmp/elsewhere'"
repl m "$tmp/stty-m"
tm send-keys -t m 'move A 0 0 7' Enter
poll shows m 'hardpoint*>'
kill -HUP "$(repl_pid)"
poll exists "$tmp/stty-m"
[ "$(nfiles)" -eq 0 ] && [ "$(ls "$tmp/elsewhere" | grep -c '^recovered-.*\.hp$')" -eq 1 ] &&
	[ "$(stat -c %a "$tmp/elsewhere")" = 700 ]
ok $? "HARDPOINT_RECOVERY names the directory (made, mode 700) the file goes to"
echo "1..$n"
