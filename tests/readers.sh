#!/bin/sh
# readers.sh - every command that reads a file goes through the checked
# reader (issue 23, item 3), as TAP: FIFOs, devices and directories are
# refused at once with one line, a line is never split (a long comment's
# tail never becomes a sample), a line past the limit is an error at
# FILE:LINE, for dynamics csv, import, export csv ... append, the command
# files, and the help topics under HARDPOINT_DATADIR.  tests/one-reader.sh
# checks that no other code opens a file for reading.  Each run is under
# `timeout` only as a guard against a hang (the defects were hangs).
#
# Environment (Makefile.am): HARDPOINT, srcdir.

: "${HARDPOINT:?HARDPOINT must name the program}" "${srcdir:?srcdir must name the source tree}"
. "${srcdir:-.}/tests/tap.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/readers.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT HUP INT TERM
cd "$tmp" || exit 1
hp() { timeout 20 "$HARDPOINT" -q "$@"; }
one_line() { [ "$(wc -l <err)" -eq 1 ] && grep -q -- "$1" err; }

mkfifo fifo
mkdir dir
# --- the readers refuse what is not a regular file, at once ---------------------
for c in 'dynamics csv' 'import points' 'load' 'source' 'diff' 'compare'; do
	for f in /dev/zero fifo dir; do
		hp -c "$c $f" >out 2>err
		rc=$?
		why="not a regular file"
		[ "$f" = dir ] && why="it is a directory"
		[ $rc -eq 1 ] && one_line "cannot read '$f': $why"
		ok $? "$c $f: one line at once, '$why' (status $rc)"
	done
done
hp -c 'sweep travel; export csv fifo append' >out 2>err
[ $? -eq 1 ] && one_line "fifo" && ! grep -q time out
ok $? "export csv FIFO append: refused in one line"

# --- dynamics csv: whole lines ------------------------------------------------------
# A comment of 520 bytes whose tail reads as a sample: split at 511 bytes,
# as before, "0.5,80" became a sample and the steering wheel reached 80 deg.
{
	echo 'time,deg'
	echo '0,0'
	printf '# %s0.5,80\n' "$(printf '%0509d' 0 | tr 0 x)"
	echo '1,10'
	echo '2,10'
} >comment.csv
[ "$(sed -n 3p comment.csv | wc -c)" -gt 512 ] && sed -n 3p comment.csv | grep -q '0\.5,80$'
ok $? "the series has a comment of $(sed -n 3p comment.csv | wc -c) bytes ending in 0.5,80"
hp -c 'set dyn-time 2; dynamics csv comment.csv; export csv series.csv' >out 2>err &&
	awk -F, 'NR > 1 && ($2 > 10.000001 || $2 < -0.000001) { bad++ } NR > 1 { n++ }
		END { exit !(n > 10 && bad == 0) }' series.csv
ok $? "dynamics csv: a long comment stays a comment (the wheel never passes 10 deg)"
{
	echo '0,0'
	printf '# %04100d\n' 0
	echo '1,10'
} >long.csv
hp -c 'dynamics csv long.csv' >out 2>err
[ $? -eq 1 ] && one_line '^long.csv:2: dynamics: line longer than 4096 bytes'
ok $? "dynamics csv: a line past 4096 bytes is an error at FILE:LINE"

# --- import: whole lines, a byte-order mark, control bytes -----------------------------
{ echo 'name,x,y,z'; printf '# %04100d\n' 0; echo 'A,1,2,3'; } >long-points.csv
hp -c 'import points long-points.csv' >out 2>err
[ $? -eq 1 ] && one_line '^long-points.csv:2: import: line longer than 4096 bytes'
ok $? "import: a line past 4096 bytes is an error at FILE:LINE"
printf '\357\273\277name,x,y,z\r\nA,503.46,687.25,200\r\n' >bom.csv
hp -c 'import points bom.csv; point A' >out 2>err && grep -q '^A  *503.460  *687.250  *200.000$' out
ok $? "import: a UTF-8 byte-order mark and CR LF, as spreadsheets write them, are read"
printf 'name,x,y,z\n\033]0;owned\007,1,2,3\n' >esc.csv
hp -c 'import points esc.csv' >out 2>err
[ $? -eq 1 ] && one_line 'unknown point' && ! grep -q "$(printf '\033')" err &&
	! grep -q "$(printf '\007')" err && grep -qF "'\\x1b]0;owned\\x07'" err
ok $? "import: ESC and BEL of a CSV are shown as \\x1b and \\x07 in its error, never sent"

# --- help topics under HARDPOINT_DATADIR ------------------------------------------------
mkdir -p data/help
cp "$srcdir"/help/*.txt data/help/
rm data/help/point.txt
mkfifo data/help/point.txt
HARDPOINT_DATADIR=$tmp/data hp -c 'help point' >out 2>err
[ $? -eq 1 ] && one_line "cannot read '.*/help/point.txt': not a regular file"
ok $? "help TOPIC whose file is a FIFO: one line at once"
HARDPOINT_DATADIR=$tmp/data hp -c 'help -k camber' >out 2>err
[ $? -eq 1 ] && one_line "not a regular file"
ok $? "help -k WORD with a FIFO among the topics: one line at once"
rm data/help/point.txt
HARDPOINT_DATADIR=$tmp/data hp -c 'help point' >out 2>err && head -n 1 out | grep -q '^point'
ok $? "help TOPIC without its file: the usage from the table"

echo "1..$n"
[ "$failed" -eq 0 ]
