#!/bin/sh
# signals.sh - signals in the full-screen view, driven for real in tmux.
#
# A hang-up (SIGHUP) ends the view, keeps the unsaved design in the
# recovery file ($HARDPOINT_RECOVERY here) and gives the terminal back
# (echo and canonical mode, checked by stty after the program); the next
# interactive start says where the design is.  Ctrl-\ (SIGQUIT) is the q
# key: with unsaved changes it asks first.  A crash (SIGSEGV) gives the
# terminal back too.  The REPL keeps unsaved work the same way on SIGHUP,
# at the prompt and during a command, and gives the terminal back.
# Prints TAP; skips without tmux.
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
unset TMUX TMUX_PANE
TMUX_TMPDIR=$tmp
export TMUX_TMPDIR
tm() { "$TMUX_BIN" -L "$sock" -f /dev/null "$@"; }
trap 'tm kill-server >/dev/null 2>&1; rm -rf "$tmp"' EXIT
trap 'exit 1' HUP INT TERM
poll() { i=0; while [ $i -lt 100 ]; do "$@" && return 0; sleep 0.1; i=$((i + 1)); done; return 1; }
shows() { tm capture-pane -p -t "$1" 2>/dev/null | grep -qF -- "$2"; }
exists() { [ -s "$1" ]; }
rec=$tmp/recovered.hp
env="env HOME='$tmp' XDG_STATE_HOME='$tmp/state' TERM=xterm HARDPOINT_RECOVERY='$rec'"
# run NAME OUT: the view in session NAME; stty -a after it goes to OUT.
# The wrapping shell ignores SIGQUIT (without job control Ctrl-\ reaches
# it too); the view installs its own handler.
run() {
	tm new-session -d -s "$1" -x 100 -y 30 \
		"$env sh -c 'trap \"\" QUIT; \"$HARDPOINT\" --tui; stty -a >\"$2\"; sleep 60'" || return 1
	poll shows "$1" 'Hard points'
}
view_pid() { pgrep -f -n "^$HARDPOINT --tui\$"; }
repl_pid() { pgrep -f -n "^$HARDPOINT -q\$"; }
# repl NAME OUT: the REPL in session NAME; stty -a after it goes to OUT.
repl() {
	tm new-session -d -s "$1" -x 100 -y 30 \
		"$env sh -c '\"$HARDPOINT\" -q 2>\"$2.err\"; stty -a >\"$2\"; sleep 60'" || return 1
	poll shows "$1" 'hardpoint>'
}
# recovered WHAT: the recovery file loads and has A moved by 1 mm in z.
recovered() {
	[ -s "$rec" ] && "$HARDPOINT" -q -c "load $rec; diff preset peugeot405" >"$tmp/diff" 2>&1 &&
		grep -q '^+ point A 503.46 687.25 192.5' "$tmp/diff"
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
[ -s "$rec" ] && "$HARDPOINT" -q -c "load $rec; diff preset peugeot405" >"$tmp/diff" 2>&1 &&
	grep -q '^+ point A' "$tmp/diff"
ok $? "SIGHUP keeps the unsaved design (A moved) in the recovery file, which loads"
tm new-session -d -s b -x 100 -y 30 "$env \"$HARDPOINT\"; sleep 60"
poll shows b "left its unsaved design in"
ok $? "the next interactive start says where the unsaved design is"

rm -f "$rec"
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

rm -f "$rec"
repl e "$tmp/stty-repl"
tm send-keys -t e 'move A 0 0 1' Enter
poll shows e 'hardpoint*>'
tm send-keys -t e 'sol'
kill -HUP "$(repl_pid)"
poll exists "$tmp/stty-repl" && sane "$tmp/stty-repl"
ok $? "after SIGHUP at the REPL's prompt the terminal has echo and canonical mode back"
recovered && grep -q "hung up; the unsaved design is in $rec" "$tmp/stty-repl.err"
ok $? "SIGHUP at the REPL's prompt keeps the unsaved design in the recovery file, and says so"
tm new-session -d -s f -x 100 -y 30 "$env \"$HARDPOINT\"; sleep 60"
poll shows f "left its unsaved design in"
ok $? "the next REPL start says where the unsaved design is"

rm -f "$rec"
repl g "$tmp/stty-repl2"
# an optimization of about 30 s, which the hang-up must cut short
tm send-keys -t g 'move A 0 0 1; free C 20; optimize global starts 1000 maxeval 10000000' Enter
sleep 0.5
kill -HUP "$(repl_pid)"
poll exists "$tmp/stty-repl2" && sane "$tmp/stty-repl2" && recovered
ok $? "SIGHUP during a long command (optimize) stops it at once and keeps the unsaved design"
echo "1..$n"
