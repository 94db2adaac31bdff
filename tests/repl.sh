#!/bin/sh
# tests/repl.sh - the interactive REPL, driven for real in tmux: tab
# completion, history across restarts, Ctrl-C at the prompt and during a
# command, the unsaved-changes question on quit and Ctrl-D, and exit.
#
# Each check types keys with send-keys and polls capture-pane (every 0.1 s,
# up to REPL_TEST_POLLS tries, default 50) for the screen line those keys
# must produce; the expected lines are written out here by hand.  The
# program runs in its own tmux server (socket hp-test-PID) with HOME,
# XDG_STATE_HOME and the history file in a temporary directory.  Prints
# TAP; skips when tmux is missing.  REPL_TEST_WRAP runs the program under a
# wrapper, e.g. REPL_TEST_WRAP='valgrind -q --log-file=/tmp/vg.%p'.

: "${HARDPOINT:?HARDPOINT must name the hardpoint binary}"
[ "${TMUX_BIN+set}" = set ] || TMUX_BIN=$(command -v tmux || true)
if [ -z "$TMUX_BIN" ] || [ ! -x "$TMUX_BIN" ]; then
	echo "1..0 # SKIP tmux not found"
	exit 0
fi
POLLS=${REPL_TEST_POLLS:-50}
WRAP=${REPL_TEST_WRAP:-}
PROMPT='hardpoint>'
DIRTY='hardpoint*>'
QUESTION='The design has unsaved changes. Quit anyway? [y/N]'

tmp=$(mktemp -d "${TMPDIR:-/tmp}/hp-repl.XXXXXX") || exit 1
sock=hp-test-$$
unset TMUX TMUX_PANE
TMUX_TMPDIR=$tmp
export TMUX_TMPDIR
cleanup() { "$TMUX_BIN" -L "$sock" kill-server >/dev/null 2>&1; rm -rf "$tmp"; }
trap cleanup EXIT
trap 'exit 1' HUP INT TERM

mkdir "$tmp/home" "$tmp/work" "$tmp/data" "$tmp/data/help"
printf 'A help topic that only this test has.\n' >"$tmp/data/help/zebra-topic.txt"
: >"$tmp/work/design-one.hp"
cat >"$tmp/tmux.conf" <<'EOF'
set -g remain-on-exit on
set -g status off
set -g history-limit 200
EOF

# ---- driving tmux ---------------------------------------------------------

tm() { "$TMUX_BIN" -L "$sock" -f "$tmp/tmux.conf" "$@"; }
keys() { target=$1; shift; tm send-keys -t "$target" "$@"; }
screen() { tm capture-pane -p -t "$1" | sed 's/ *$//'; }
cursor_line() {
	y=$(tm display-message -p -t "$1" '#{cursor_y}') || return 1
	screen "$1" | sed -n "$((y + 1))p"
}

# poll CMD...: run CMD every 0.1 s until it succeeds or POLLS tries pass.
poll() {
	i=0
	while [ "$i" -lt "$POLLS" ]; do
		"$@" && return 0
		sleep 0.1
		i=$((i + 1))
	done
	return 1
}
is_cursor() { [ "$(cursor_line "$1")" = "$2" ]; }
has_line() { screen "$1" | grep -qxF -- "$2"; }
has_re() { screen "$1" | grep -qE -- "$2"; }
line_count() { [ "$(screen "$1" | grep -cxF -- "$2")" -eq "$3" ]; }
is_dead() { [ "$(tm display-message -p -t "$1" '#{pane_dead}')" = 1 ]; }
# The pane is dead and its process has ended (gone, or a zombie: tmux 3.3
# here sometimes never reaps it, and then never learns the status), with
# status 0 whenever tmux knows it.
is_exit0() {
	set -- $(tm display-message -p -t "$1" '#{pane_dead} #{pane_pid} #{pane_dead_status}')
	[ "$1" = 1 ] || return 1
	[ $# -eq 3 ] && { [ "$3" = 0 ]; return; }
	state=$(cut -d' ' -f3 "/proc/$2/stat" 2>/dev/null)
	[ -z "$state" ] || [ "$state" = Z ]
}
cursor() { poll is_cursor "$1" "$2"; }
line() { poll has_line "$1" "$2"; }
re() { poll has_re "$1" "$2"; }
dead() { poll is_dead "$1"; }
exit0() { poll is_exit0 "$1"; }
only_prompt() { [ "$(screen "$1" | grep -c .)" -eq 1 ]; }

# fresh NAME: clear the screen (readline's C-l), leaving the prompt alone
# at the top, so that no earlier line can satisfy the next check.
fresh() { keys "$1" C-l && poll only_prompt "$1"; }

# start NAME VAR=VALUE...: the program in a new 100x30 session.
start() {
	name=$1
	shift
	tm new-session -d -s "$name" -x 100 -y 30 -c "$tmp/work" \
		"exec env -u HARDPOINT_HISTFILE TERM=xterm HOME='$tmp/home' \
		 XDG_STATE_HOME='$tmp/state' HARDPOINT_DATADIR='$tmp/data' $* $WRAP '$HARDPOINT'"
}

# ---- TAP ------------------------------------------------------------------

n=0
# check NAME DESCRIPTION CMD...: one test; on failure the screen goes to
# the log as a TAP comment.
check() {
	name=$1 desc=$2
	shift 2
	n=$((n + 1))
	if "$@"; then
		echo "ok $n - $desc"
	else
		echo "not ok $n - $desc"
		tm display-message -p -t "$name" \
			'# pane dead=#{pane_dead} status=#{pane_dead_status} signal=#{pane_dead_signal}' 2>/dev/null
		screen "$name" 2>/dev/null | sed 's/^/# | /'
	fi
}

# ---- session 1: completion, Ctrl-C, the quit question ---------------------

# A tree of command files that sources 10^7 comment lines: a command that
# runs for minutes unless Ctrl-C interrupts it.
for i in 1 2 3 4 5 6 7; do
	for k in 0 1 2 3 4 5 6 7 8 9; do echo "source l$((i + 1)).hp"; done >"$tmp/work/l$i.hp"
done
echo '# leaf' >"$tmp/work/l8.hp"
echo 'echo next-command' >"$tmp/work/next.hp"

start s1 HARDPOINT_HISTFILE="$tmp/h1"
banner() { re "$1" "^hardpoint [0-9.]+: Peugeot 405 loaded\. Type 'help' for commands\.\$" && cursor "$1" "$PROMPT"; }
check s1 "banner, then the prompt" banner s1

fresh s1; keys s1 'sho' Tab
check s1 "sho<Tab> completes to show" cursor s1 "$PROMPT show"
keys s1 C-u

fresh s1; keys s1 'ech' Tab 'done-a' Enter
check s1 "the completed command runs: ech<Tab>done-a prints done-a" line s1 'done-a'

fresh s1; keys s1 'point C' Tab Tab
check s1 "point C<Tab><Tab> lists C, C0 and C2" re s1 '^C +C0 +C2$'
keys s1 C-u

fresh s1; keys s1 'preset su' Tab
check s1 "preset su<Tab> completes to the common prefix suv" cursor s1 "$PROMPT preset suv"
keys s1 Tab Tab
check s1 "then <Tab><Tab> lists suv, suv-fivelink and suv-optimized" re s1 '^suv +suv-fivelink +suv-optimized( |$)'
keys s1 C-u

fresh s1; keys s1 'echo one;sho' Tab
check s1 "after ';' a new command completes: echo one;sho<Tab>" cursor s1 "$PROMPT echo one;show"
keys s1 C-u

fresh s1; keys s1 'set si' Tab 'l' Tab
check s1 "set si<Tab>l<Tab> completes setting and value: set side left" cursor s1 "$PROMPT set side left"
keys s1 C-u

fresh s1; keys s1 'help zeb' Tab
check s1 "help completes topics from the help directory" cursor s1 "$PROMPT help zebra-topic"
keys s1 C-u

fresh s1; keys s1 'load desi' Tab
check s1 "load completes file names" cursor s1 "$PROMPT load design-one.hp"
keys s1 C-u

fresh s1; keys s1 'export csv desi' Tab
check s1 "export csv FILE completes file names in the second word" cursor s1 "$PROMPT export csv design-one.hp"
keys s1 C-u

fresh s1; keys s1 'point desi' Tab 'X'
check s1 "point names do not fall back to file names" cursor s1 "$PROMPT point desiX"
keys s1 C-u

fresh s1; keys s1 'echo half-typed'
cursor s1 "$PROMPT echo half-typed"
keys s1 C-c
check s1 "Ctrl-C cancels the half-typed line and gives a new prompt" \
	eval 'cursor s1 "$PROMPT" && has_line s1 "$PROMPT echo half-typed^C"'
keys s1 'echo after-ctrl-c' Enter
check s1 "the REPL still runs commands after Ctrl-C, and the cancelled line never ran" \
	eval 'line s1 after-ctrl-c && ! has_line s1 half-typed && ! is_dead s1'

fresh s1; keys s1 'point A 1 2 3' Enter
check s1 "unsaved changes show in the prompt: hardpoint*>" cursor s1 "$DIRTY"

fresh s1; keys s1 'source l1.hp' Enter
cursor s1 ''
keys s1 C-c
check s1 "Ctrl-C during a long command interrupts it and returns to the prompt" \
	eval 're s1 "^l[1-8]\.hp:[0-9]+: interrupted" && cursor s1 "$DIRTY"'
check s1 "the terminal's ^C echo ends its line before the message" has_line s1 '^C'
fresh s1; keys s1 'point A' Enter
check s1 "the design survives the interrupted command" \
	re s1 '^A +1\.000 +2\.000 +3\.000$'
keys s1 'source next.hp' Enter
check s1 "the next command is not interrupted (source polls the flag)" line s1 'next-command'

# A loop of 10^6 grid sweeps (hours) stops at Ctrl-C, naming its iteration.
fresh s1; keys s1 'for a = 1 1000 1 { for b = 1 1000 1 { sweep grid -80 80 2 -60 60 2 } }' Enter
cursor s1 ''
keys s1 C-c
check s1 "Ctrl-C stops a running loop and says in which iteration" \
	eval 're s1 "in loop a = 1 \(1 of 1000\), b = [0-9]+ \([0-9]+ of 1000\): interrupted" && cursor s1 "$DIRTY"'

fresh s1; keys s1 'quit' Enter
check s1 "quit with unsaved changes asks first" cursor s1 "$QUESTION"
keys s1 'n' Enter
cursor s1 "$DIRTY"
keys s1 'echo still-alive' Enter
check s1 "answering n keeps the session alive" eval 'line s1 still-alive && ! is_dead s1'

fresh s1; keys s1 C-d
check s1 "Ctrl-D with unsaved changes asks too" cursor s1 "$QUESTION"
keys s1 Enter
check s1 "the default answer (Enter) keeps the session" \
	eval 'cursor s1 "$DIRTY" && ! is_dead s1'

keys s1 C-d
cursor s1 "$QUESTION"
keys s1 C-c
check s1 "Ctrl-C at the question answers no" eval 'cursor s1 "$DIRTY" && ! is_dead s1'

keys s1 'quit force' Enter
check s1 "quit force leaves; the pane is dead with status 0" exit0 s1
check s1 "history has the commands typed, not the cancelled line or the answers" \
	eval 'grep -qxF "point A 1 2 3" "$tmp/h1" && grep -qxF "quit force" "$tmp/h1" &&
	      ! grep -q half-typed "$tmp/h1" && ! grep -qxF n "$tmp/h1"'

# ---- sessions 2 and 3: history file, duplicates, recall after restart ----

start s2 HARDPOINT_HISTFILE="$tmp/h2"
cursor s2 "$PROMPT"
keys s2 'echo hist-1' Enter
line s2 hist-1
keys s2 'echo dup' Enter
line s2 dup
keys s2 'echo dup' Enter
poll line_count s2 dup 2
keys s2 Enter '   ' Enter 'quit' Enter
dead s2
printf 'echo hist-1\necho dup\nquit\n' >"$tmp/h2.want"
check s2 "history file after quit: no repeated or blank lines" cmp -s "$tmp/h2" "$tmp/h2.want"

start s3 HARDPOINT_HISTFILE="$tmp/h2"
cursor s3 "$PROMPT"
keys s3 Up
check s3 "after a restart Up recalls the last command" cursor s3 "$PROMPT quit"
keys s3 Up Up
check s3 "three Ups recall the first" cursor s3 "$PROMPT echo hist-1"
keys s3 Enter
line s3 hist-1
keys s3 C-d
check s3 "Ctrl-D with nothing unsaved leaves at once" dead s3
printf 'echo hist-1\necho dup\nquit\necho hist-1\n' >"$tmp/h2.want"
check s3 "a second session appends to the history file" cmp -s "$tmp/h2" "$tmp/h2.want"

# ---- sessions 4 to 6: where the history file lives ------------------------

start s4
cursor s4 "$PROMPT"
keys s4 'echo xdg' Enter 'quit' Enter
dead s4
check s4 "default file \$XDG_STATE_HOME/hardpoint/history (directory created)" \
	grep -qxF 'echo xdg' "$tmp/state/hardpoint/history"

start s5 XDG_STATE_HOME=
cursor s5 "$PROMPT"
keys s5 'echo local-state' Enter 'quit' Enter
dead s5
check s5 "XDG_STATE_HOME empty: ~/.local/state/hardpoint/history" \
	grep -qxF 'echo local-state' "$tmp/home/.local/state/hardpoint/history"

: >"$tmp/blocker"
start s6 XDG_STATE_HOME="$tmp/blocker"
cursor s6 "$PROMPT"
keys s6 'echo fallback' Enter 'quit' Enter
dead s6
check s6 "when the state directory cannot be made: ~/.hardpoint_history" \
	grep -qxF 'echo fallback' "$tmp/home/.hardpoint_history"

# ---- session 7: the history file is capped at 1000 lines ------------------

awk 'BEGIN { for (i = 1; i <= 1500; i++) print "echo old-" i }' >"$tmp/h7"
start s7 HARDPOINT_HISTFILE="$tmp/h7"
cursor s7 "$PROMPT"
keys s7 Up
check s7 "a long history file loads: Up recalls its last line" cursor s7 "$PROMPT echo old-1500"
keys s7 C-u 'echo newest' Enter 'quit' Enter
dead s7
# 1500 + 2 lines cut to the last 1000: old-503 .. old-1500, then the two.
check s7 "the history file is cut to its last 1000 lines" \
	eval '[ "$(wc -l <"$tmp/h7")" -eq 1000 ] && [ "$(head -n 1 "$tmp/h7")" = "echo old-503" ] &&
	      [ "$(tail -n 2 "$tmp/h7" | tr "\n" ,)" = "echo newest,quit," ]'

echo "1..$n"
exit 0
