#!/bin/sh
# reliability.sh - the defects of issue 16 that batch mode can show, as TAP.
#
# Designs that must save and load back; files that are not regular files
# (FIFOs, devices, directories) refused in one line without reading them;
# -k going on at ';'; the number grammar (tiny numbers are numbers,
# hexadecimal is refused); write errors and a closed pipe on standard
# output; save and export through symlinks, onto devices and hard links;
# stale temporary files; long names; and the speed of a long -f script
# against load of the same file (compared side by side, not timed).
# Each check runs under `timeout` only as a guard against a hang.
#
# Environment (Makefile.am): HARDPOINT, srcdir.

: "${HARDPOINT:?HARDPOINT must name the program}" "${srcdir:?srcdir must name the source tree}"
. "${srcdir:-.}/tests/tap.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/reliability.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT HUP INT TERM
cd "$tmp" || exit 1
hp() { timeout 60 "$HARDPOINT" "$@"; }
one_line() { [ "$(wc -l <err)" -eq 1 ] && grep -q -- "$1" err; }

# --- 1: every state saves into a file that loads back ----------------------------
hp -q -c 'preset family-step1; move A 0 0 150; save f.hp' >out 2>err &&
	hp -q -c 'load f.hp; save g.hp' 2>err && cmp -s f.hp g.hp
ok $? "a move outside the free bounds saves a file that loads back to the same bytes"
grep -q 'widen to \[91.5, 341.5\]' out && grep -qx 'free A.z 91.5 341.5' f.hp
ok $? "the move widens the free bounds to hold the point, and says so"
hp -q -c 'point A 999999 687.25 191.5; free A.x; save r.hp' 2>err && hp -q -c 'load r.hp' 2>err &&
	grep -qx 'free A.x 999899 1000000' r.hp
ok $? "free near 1e6: the bounds stop at +-1e6 and the file loads"
hp -q -c 'preset family-step1; move A 0 0 150; optimize maxeval 30' >out 2>err
! grep -q 'refused' out err
ok $? "optimize after such a move does not say NLopt refused the problem"

# --- 2, 7: only regular files are read --------------------------------------------
mkfifo fifo
for c in load source diff 'plot camber with'; do
	hp -q -c "$c fifo" >out 2>err
	[ $? -eq 1 ] && one_line "cannot read 'fifo': not a regular file"
	ok $? "$c FIFO fails at once with one line (no wait for a writer)"
done
mkdir dir
hp -q -c 'load dir' >out 2>err
[ $? -eq 1 ] && one_line "cannot read 'dir': it is a directory"
ok $? "load DIR fails with one line"
hp -q -c 'load dir; save kept.hp' >out 2>err
[ ! -e kept.hp ]
ok $? "after load DIR the batch stops: no empty design is saved"
head -c 300000 /dev/zero | tr '\0' 'x' >long-line.hp
hp -q -f long-line.hp >out 2>err
[ $? -eq 1 ] && one_line 'line longer than 4096 bytes'
ok $? "a file of one 300 kB line fails with one line"

# --- 6: -k at ';' --------------------------------------------------------------------
hp -q -k -c 'nosuch; echo after' >out 2>err
[ $? -eq 1 ] && [ "$(cat out)" = after ] && one_line "unknown command 'nosuch'"
ok $? "-k -c 'nosuch; echo after' runs after and exits 1"
printf 'nosuch; echo after\necho next\n' >k.hp
hp -q -k -f k.hp >out 2>err
[ $? -eq 1 ] && [ "$(cat out)" = "$(printf 'after\nnext')" ]
ok $? "-k -f: a failed command within a line goes on at ';'"
hp -q -c 'nosuch; echo after' >out 2>err
[ $? -eq 1 ] && [ ! -s out ]
ok $? "without -k a failed command stops the rest of the line"

# --- 10: numbers -----------------------------------------------------------------------
hp -q -c 'point A 1e-310 4.9e-324 1e-400; save tiny.hp' 2>err && hp -q -c 'load tiny.hp; save tiny2.hp' &&
	cmp -s tiny.hp tiny2.hp && grep -qx 'point A 9.99999999999997e-311 4.94065645841247e-324 0' tiny.hp
ok $? "1e-310, 4.9e-324 and 1e-400 are tiny numbers (the nearest double; 1e-400 is 0) and save exactly"
hp -q -c 'point A 0x10 0 0' >out 2>err
[ $? -eq 1 ] && one_line "'0x10' is hexadecimal; only decimal numbers are read"
ok $? "hexadecimal is refused, and the message says so"
hp -q -c 'point A 1e400 0 0' >out 2>err
[ $? -eq 1 ] && one_line "'1e400' is out of range"
ok $? "1e400 is out of range"


# --- 3: standard output ------------------------------------------------------------------
hp -q -c 'show all' >/dev/full 2>err
[ $? -eq 1 ] && one_line 'cannot write standard output: No space left on device'
ok $? "output to /dev/full: exit 1 with one line on stderr"
hp -q -c 'show all' >&- 2>err
[ $? -eq 1 ] && one_line 'cannot write standard output: it is closed'
ok $? "output to a closed standard output: exit 1 with one line on stderr"
hp -q -c 'save closed.hp' >&- 2>err
[ $? -eq 0 ] && [ ! -s err ] && [ "$(head -n 1 closed.hp)" = '# hardpoint design' ] && hp -q -c 'load closed.hp'
ok $? "with standard output closed and nothing printed, save works and writes only the design"
{ hp -q -c 'sweep travel -100 100 0.01' -c 'save after-pipe.hp' 2>err; echo $? >st; } | head -n 1 >/dev/null
[ "$(cat st)" = 141 ] && [ ! -e after-pipe.hp ] && [ ! -s err ]
ok $? "| head -1: the run ends quietly at the broken pipe (status 141), the commands after it do not run"

# --- 4: what save replaces ----------------------------------------------------------------
echo old >target.hp
ln -s target.hp link.hp
hp -q -c 'save link.hp' 2>err && [ -L link.hp ] && [ "$(head -n 1 target.hp)" = '# hardpoint design' ]
ok $? "save through a symlink replaces the file it names and keeps the link"
ln -s new-target.hp dangling.hp
hp -q -c 'save dangling.hp' 2>err && [ -L dangling.hp ] && [ -f new-target.hp ]
ok $? "save through a dangling symlink creates the file it names"
hp -q -c 'sweep travel -10 10 5; export csv link.hp' >out 2>err && [ -L link.hp ] && grep -q '^travel' target.hp
ok $? "export csv through a symlink writes the file it names too"
if mkdir dev && mknod dev/null c 1 3 2>/dev/null; then
	hp -q -c 'save dev/null' >out 2>err
	[ $? -eq 1 ] && one_line "cannot write 'dev/null': not a regular file" && [ -c dev/null ]
	ok $? "save onto a device node refuses in one line and leaves the node"
	hp -q -c 'sweep travel -10 10 5; export csv dev/null' >out 2>err
	[ $? -eq 1 ] && one_line 'not a regular file' && [ -c dev/null ]
	ok $? "export csv onto a device node refuses too"
else
	skip "device nodes: mknod needs root"
	skip "device nodes: mknod needs root"
fi
echo old >h1.hp
ln h1.hp h2.hp
hp -q -c 'save h1.hp' >out 2>err
[ $? -eq 1 ] && one_line 'other hard links' && [ "$(cat h1.hp)" = old ] && [ "$(cat h2.hp)" = old ]
ok $? "save onto a file with other hard links refuses in one line, and all its names keep the old content"

# --- 9: temporary files --------------------------------------------------------------------
hp -q -c 'save t.hp'
: >t.hp.tmp.AbC123
touch -d '5 minutes ago' t.hp.tmp.AbC123
: >t.hp.tmp.XyZ789
: >t.hp.tmp.notours
touch -d '5 minutes ago' t.hp.tmp.notours
hp -q -c 'save t.hp' && [ ! -e t.hp.tmp.AbC123 ] && [ -e t.hp.tmp.XyZ789 ] && [ -e t.hp.tmp.notours ]
ok $? "the next save of FILE removes stale FILE.tmp.XXXXXX, not fresh ones nor other names"
rm -f t.hp.tmp.*
i=0
while [ $i -lt 40 ]; do
	"$HARDPOINT" -q -c 'preset suv; save k.hp' 2>/dev/null &
	pid=$!
	sleep "0.0$((i % 10))"
	kill -9 $pid 2>/dev/null
	wait $pid 2>/dev/null
	i=$((i + 1))
done
left=$(ls | grep -c '^k\.hp\.tmp\.')
echo "# $left of 40 kill -9 during save left a temporary file"
[ -z "$(ls k.hp 2>/dev/null)" ] || hp -q -c 'load k.hp'
ok $? "after 40 kill -9 during save, k.hp is absent or a whole design"
for f in k.hp.tmp.*; do [ -e "$f" ] && touch -d '5 minutes ago' "$f"; done
hp -q -c 'save k.hp' && [ -z "$(ls | grep '^k\.hp\.tmp\.')" ]
ok $? "and the next save of k.hp removes what they left (once stale)"

# --- 11: names -------------------------------------------------------------------------------
long=$(printf '%0250d' 0 | tr 0 y).hp
hp -q -c "save $long" 2>err && hp -q -c "load $long" && [ -z "$(ls | grep '\.tmp\.')" ]
ok $? "save to a 253-byte name works (the temporary name is cut to fit)"
mkdir sd
hp -q -c 'save sd/' >out 2>err
[ $? -eq 1 ] && one_line "cannot write 'sd/': the name ends in '/', which names a directory"
ok $? "save DIR/ says it names a directory"
hp -q -c 'save sd' >out 2>err
[ $? -eq 1 ] && one_line "cannot write 'sd': it is a directory"
ok $? "save DIR says it is a directory"


# --- 8: a hostile gnuplot ------------------------------------------------------------------------
gone() { # PID: no such process, or a zombie (nobody reaps orphans in some containers)
	[ ! -e "/proc/$1" ] || [ "$(cut -d' ' -f3 "/proc/$1/stat" 2>/dev/null)" = Z ]
}
printf '#!/bin/sh\nsleep 1000 &\necho $! >flood.pid\nexec yes\n' >flood-gnuplot
printf '#!/bin/sh\nsleep 1000 &\necho $! >dying.pid\nexit 3\n' >dying-gnuplot
chmod +x flood-gnuplot dying-gnuplot
HARDPOINT_GNUPLOT=./flood-gnuplot HARDPOINT_GNUPLOT_TIMEOUT=50 hp -q -c 'plot camber' >out 2>err
[ $? -eq 1 ] && one_line 'gnuplot wrote more than 4194304 bytes for one plot; stopped it'
ok $? "a gnuplot that floods its output is stopped at 4 MiB, long before the timeout"
sleep 0.2
[ -s flood.pid ] && gone "$(cat flood.pid)"
ok $? "and what it started is killed with it (its process group)"
HARDPOINT_GNUPLOT=./dying-gnuplot HARDPOINT_GNUPLOT_TIMEOUT=2 hp -q -c 'plot camber' >out 2>err
st=$?
sleep 0.2
[ $st -eq 1 ] && [ "$(wc -l <err)" -eq 1 ] && [ -s dying.pid ] && gone "$(cat dying.pid)"
ok $? "a gnuplot that exits but leaves a child holding its pipes: the plot fails in one line and the child is killed"

# --- issue 23.1: studies over every coordinate of every point -------------------
# 15 points give 45 coordinates: sensitivity and tolerance once wrote past
# arrays of 30.
hp -q -c 'point L 600 600 200; point L0 610 600 300; point K 620 600 700; sensitivity' >out 2>err
[ $? -eq 0 ] && grep -q '^ *K\.z' out && grep -q '^ *L0\.x' out
ok $? "sensitivity on a MacPherson with L, L0 and K: every coordinate ranked, no crash"
hp -q -c 'preset suv; point F -200 -360 160; point G 200 -360 160; point L -50 -300 -180; point L0 -50 -300 -100; point K -50 -500 -100; point S 0 -300 -150; point S0 0 -320 300; sensitivity all' >out 2>err
[ $? -eq 0 ] && grep -q '^ *S0\.z' out && grep -q '^ *G\.y' out
ok $? "sensitivity on a wishbone with F, G, an anti-roll bar and a spring: every coordinate, no crash"
hp -q -c 'preset suv; point F -200 -360 160; point G 200 -360 160; point L -50 -300 -180; point L0 -50 -300 -100; point K -50 -500 -100; point S 0 -300 -150; point S0 0 -320 300; tolerance 20 +-0.1 toe-range' >out 2>err
[ $? -eq 0 ] && grep -q 'toe-range' out
ok $? "tolerance over every coordinate of 15 points: no crash"

echo "1..$n"
