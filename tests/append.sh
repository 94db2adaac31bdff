#!/bin/sh
# append.sh - export csv FILE append (issue 23, item 5), as TAP: two
# processes appending to one file at once lose no row and write the header
# once; a header with CR LF line ends is accepted (and the rows follow in
# CR LF); a file without a final newline gets one before the rows; other
# columns are refused and the file left as it was; a file past the
# reader's size limit still takes rows (only its header and last byte are
# read); a lock held by another process is waited for.
#
# Environment (Makefile.am): HARDPOINT, srcdir.

: "${HARDPOINT:?HARDPOINT must name the program}" "${srcdir:?srcdir must name the source tree}"
. "${srcdir:-.}/tests/tap.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/append.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT HUP INT TERM
cd "$tmp" || exit 1
hp() { timeout 120 "$HARDPOINT" -q "$@" >/dev/null; }

# --- two processes at once -----------------------------------------------------
# Each appends 150 sweeps of 3 rows, its name in the first column.
n_it=150
loop() { echo "for who in $1 { for i = 1 $n_it 1 { sweep travel -10 10 10; export csv both.csv append } }"; }
hp -c "$(loop one)" 2>err1 &
p1=$!
hp -c "$(loop two)" 2>err2 &
p2=$!
wait $p1
r1=$?
wait $p2
r2=$?
[ $r1 -eq 0 ] && [ $r2 -eq 0 ] && [ ! -s err1 ] && [ ! -s err2 ]
ok $? "two processes appending at once both succeed (status $r1 and $r2)"
rows=$((2 * n_it * 3))
[ "$(grep -c '^who,i,travel_mm,' both.csv)" -eq 1 ] && [ "$(head -n 1 both.csv | cut -c1-14)" = 'who,i,travel_m' ]
ok $? "the header is written once, as the first line"
[ "$(wc -l <both.csv)" -eq $((rows + 1)) ]
ok $? "no row lost: $rows rows ($(($(wc -l <both.csv) - 1)) in the file)"
awk -F, -v n="$n_it" 'NR == 1 { nf = NF; next }
	NF != nf || ($1 != "one" && $1 != "two") { bad++ }
	{ seen[$1 "," $2]++ }
	END { for (w = 1; w <= 2; w++) for (i = 1; i <= n; i++) if (seen[(w == 1 ? "one" : "two") "," i] != 3) bad++
	      exit bad > 0 }' both.csv
ok $? "every row whole, and each process's every iteration there with its 3 rows"

# --- CR LF, the final newline, other columns -----------------------------------------
hp -c 'sweep travel -10 10 10; export csv crlf.csv' || exit 1
sed 's/$/\r/' crlf.csv >crlf2.csv && mv crlf2.csv crlf.csv
hp -c 'sweep travel -10 10 10; export csv crlf.csv append' 2>err
[ $? -eq 0 ] && [ "$(wc -l <crlf.csv)" -eq 7 ] && [ "$(grep -c "$(printf '\r')\$" crlf.csv)" -eq 7 ]
ok $? "a CSV with CR LF line ends takes the rows, in CR LF too"
hp -c 'sweep travel -10 10 10; export csv nonl.csv' || exit 1
head -c -1 nonl.csv >nonl2.csv && mv nonl2.csv nonl.csv
hp -c 'sweep travel -10 10 10; export csv nonl.csv append' 2>err
[ $? -eq 0 ] && [ "$(wc -l <nonl.csv)" -eq 7 ] && [ "$(awk -F, '{ print NF }' nonl.csv | sort -u | wc -l)" -eq 1 ]
ok $? "a CSV without a final newline gets one before the new rows"
hp -c 'steer table; export csv other.csv' || exit 1
cp other.csv other.before
hp -c 'sweep travel -10 10 10; export csv other.csv append' 2>err
[ $? -eq 1 ] && [ "$(wc -l <err)" -eq 1 ] && grep -q 'other columns' err && cmp -s other.csv other.before
ok $? "other columns: refused in one line, the file unchanged"

# --- a file past the reader's limit (256 MiB), sparse --------------------------------
hp -c 'sweep travel -10 10 10; export csv big.csv' || exit 1
head -n 1 big.csv >big2.csv && mv big2.csv big.csv
if truncate -s 300M big.csv 2>/dev/null; then
	hp -c 'sweep travel -10 10 10; export csv big.csv append' 2>err
	[ $? -eq 0 ] && [ "$(tail -n 3 big.csv | grep -c '^-\{0,1\}[0-9]')" -eq 3 ] &&
		[ "$(stat -c %s big.csv)" -gt 314572800 ]
	ok $? "a 300 MiB CSV takes rows: only its header and last byte are read"
else
	skip "truncate cannot make a sparse file here"
fi
rm -f big.csv

# --- the lock ------------------------------------------------------------------------
if command -v flock >/dev/null 2>&1; then
	hp -c 'sweep travel -10 10 10; export csv locked.csv' || exit 1
	# The holder writes a line before it lets go: the rows must come after it.
	flock locked.csv sh -c 'sleep 1; echo marker >>locked.csv' &
	lp=$!
	i=0
	while flock -n locked.csv true && [ $i -lt 100 ]; do sleep 0.05; i=$((i + 1)); done
	hp -c 'sweep travel -10 10 10; export csv locked.csv append' 2>err
	rc=$?
	wait $lp
	[ $rc -eq 0 ] && [ "$(wc -l <locked.csv)" -eq 8 ] && [ "$(sed -n 5p locked.csv)" = marker ]
	ok $? "a lock held by another process is waited for, then the rows go in after its line"
else
	skip "no flock(1)"
fi

echo "1..$n"
[ "$failed" -eq 0 ]
