#!/bin/sh
# loop.sh - loops and variables in command files, -c and standard input.
#
# The values of list and range loops (decimals as given, counting down),
# nesting, ${VAR} and $$; a loop is the same commands unrolled (a study's
# CSV from `export csv FILE append` is, row for row, the unrolled exports
# with the loop columns put in front by awk here); a loop spans lines in a
# file and on standard input; errors name the file, line and iteration and
# stop the run; over-long and runaway loops are refused at once, also with
# -k; a file that ends inside a loop is an error at its `for`.  The
# bad-input corpus (tests/bad/loop-*.hp) has one case per error.
#
# Environment (Makefile.am): HARDPOINT, srcdir.

: "${HARDPOINT:?HARDPOINT must name the program}" "${srcdir:?srcdir must name the source tree}"
. "${srcdir:-.}/tests/tap.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/loop.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT HUP INT TERM
cd "$tmp" || exit 1
hp() { "$HARDPOINT" "$@"; }
same() { [ "$1" = "$2" ] || { echo "# got:  $1"; echo "# want: $2"; return 1; }; }

same "$(hp -c 'for w in a "b c" 3 { echo [$w] }' | tr '\n' ' ')" "[a] [b c] [3] "
ok $? "a list loop runs once per word, in order"
same "$(hp -c 'for t = -0.3 0.3 0.1 { echo $t }' | tr '\n' ' ')" "-0.3 -0.2 -0.1 0.0 0.1 0.2 0.3 "
ok $? "a range loop gives FROM..TO by STEP with the decimals given (0.0, not 5.6e-17)"
same "$(hp -c 'for i = 5 1 2 { echo $i }' | tr '\n' ' ')" "5 3 1 "
ok $? "a range with TO < FROM counts down"
same "$(hp -c 'for a in x y { for b = 1 2 1 { echo ${a}$b$$ } }' | tr '\n' ' ')" 'x1$ x2$ y1$ y2$ '
ok $? "nested loops, \${VAR} next to text and \$\$ for a dollar"
same "$(hp -c 'for n = 1 3 1 { for m = 1 $n 1 { echo $n$m } }' | tr '\n' ' ')" "11 21 22 31 32 33 "
ok $? "an inner loop's range may use the outer variable"

# A file loop over lines, and the same on standard input.
cat >study.hp <<'X'
# camber study
for r in 300 310 {
    for c = -1 1 1 {   # static camber
        set radius $r
        set static-camber $c
        sweep travel -20 20 10
        export csv study.csv append
    }
}
echo done
X
hp -f study.hp >/dev/null 2>err
ok $? "a loop over several lines of a file runs"
# The same study unrolled, each export on its own, columns added by awk.
: >want.csv
for r in 300 310; do
	for c in -1 0 1; do
		hp --csv -c "set radius $r; set static-camber $c; sweep travel -20 20 10; export csv -" 2>/dev/null |
			awk -v r=$r -v c=$c -v first="$([ -s want.csv ] || echo 1)" \
				'NR == 1 { if (first) print "r,c," $0; next } { print r "," c "," $0 }' >>want.csv
	done
done
cmp -s study.csv want.csv
ok $? "the study's CSV is the unrolled exports with columns r,c in front (one header)"
[ "$(wc -l <study.csv)" -eq 31 ] && head -n 1 study.csv | grep -q '^r,c,travel_mm,rack_mm,camber_deg'
ok $? "one header r,c,travel_mm,... and 6 x 5 rows"
rm -f study.csv
hp <study.hp >out 2>err && cmp -s study.csv want.csv && grep -qx done out
ok $? "the same loop read from standard input"
rm -f study.csv
hp --csv -c 'for r in 300 310 { set radius $r; sweep travel -20 20 10; export csv - append }' >out 2>/dev/null
[ "$(grep -c '^r,' out)" -eq 1 ] && [ "$(wc -l <out)" -eq 11 ]
ok $? "export csv - append in a loop: one header on standard output, then every row"

# A loop is the commands unrolled: the design after it, and its undo steps.
hp -c 'for p in A C { move $p 0 0 1 }; save loop.hp' &&
	hp -c 'move A 0 0 1; move C 0 0 1; save unrolled.hp' && cmp -s loop.hp unrolled.hp
ok $? "the design after a loop is the design after its commands unrolled"
same "$(hp -c 'for z in 1 2 3 { move A 0 0 $z }; undo; undo; point A' | awk '{ print $4 }')" "192.500"
ok $? "each command in a loop is its own undo step"
# The undo history keeps the last 256 changes (SESSION_HISTORY), across its
# growth from a few states: A.z starts at 191.5 and each move adds 1.
same "$(hp -c 'for i = 1 300 1 { move A 0 0 1 }; for i = 1 256 1 { undo }; point A' | awk '{ print $4 }')" "235.500" &&
	! hp -c 'for i = 1 300 1 { move A 0 0 1 }; for i = 1 256 1 { undo }; undo' >/dev/null 2>&1
ok $? "300 changes: 256 of them undo, back to A.z = 191.5 + 44, and no 257th"
same "$(hp -c 'for i = 1 300 1 { move A 0 0 1 }; for i = 1 256 1 { undo }; for i = 1 256 1 { redo }; point A' | awk '{ print $4 }')" "491.500" &&
	same "$(hp -c 'for i = 1 5 1 { move A 0 0 1 }; undo; undo; undo; redo; redo; point A; undo; point A' | awk '{ print $4 }' | tr '\n' ' ')" "195.500 194.500 "
ok $? "and redo brings them back, in order"

# Errors: where, which iteration, and the run stops.
printf 'echo start\nfor r in 300 x 320 {\n  echo r=$r\n  set radius $r\n}\necho end\n' >err.hp
hp -f err.hp >out 2>err
rc=$?
[ $rc -eq 1 ] && [ "$(cat err)" = "err.hp:4: in loop r = x (2 of 3): set: radius: expected a number, got 'x' (see 'help set')" ]
ok $? "an error in a loop names file:line and the iteration, exit 1"
same "$(tr '\n' ' ' <out)" "start r=300 r=x "
ok $? "and stops there: iteration 3 and what follows do not run"
hp -k -f err.hp >out 2>err
[ $? -eq 1 ] && same "$(tr '\n' ' ' <out)" "start r=300 r=x r=320 end "
ok $? "with -k the loop goes on with its next command and iteration"

start=$(date +%s)
hp -k -c 'for a = 1 10000 1 { for b = 1 10000 1 { for c in 1 2 { echo ran } } }' >out 2>err
[ $? -eq 1 ] && [ ! -s out ] && [ "$(wc -l <err)" -eq 1 ] && grep -q 'at most 1000000' err
ok $? "a runaway nest of loops is refused before its body runs, once, even with -k"
[ $(( $(date +%s) - start )) -lt 30 ]
ok $? "and the refusal is immediate (no hang)"
printf 'echo before\nfor r in 1 2 {\n  echo in\n' >open.hp
hp -f open.hp >out 2>err
[ $? -eq 1 ] && [ "$(cat err)" = "open.hp:2: this 'for' has no closing '}' before the end of open.hp" ] &&
	[ "$(cat out)" = before ]
ok $? "a file that ends inside a loop: an error at its for line, the body never runs"
hp -c 'for r in 1 2 {' 2>err
[ $? -eq 1 ] && grep -q "'{' without its '}' on this line" err
ok $? "-c: a loop must close on its line"
hp -c 'for i = 1 3 1 { echo $i }; echo $i' >out 2>err
[ $? -eq 1 ] && grep -q "unknown variable '\$i'" err && [ "$(tr '\n' ' ' <out)" = "1 2 3 " ]
ok $? "a loop variable does not outlive its loop"
printf 'echo from-source-$k\n' >inner.inc
same "$(hp -c 'for k in 1 2 { source inner.inc }' | tr '\n' ' ')" "from-source-1 from-source-2 "
ok $? "a sourced file sees the loop's variable"

# -k and a broken line inside a loop over several lines: the loop is
# dropped whole, its other lines never run at top level, the run goes on.
printf 'for i in 1 2 {\n  echo in $i\n  "unterminated\n  echo also $i\n}\necho after\n' >broken.hp
hp -q -k -f broken.hp >out 2>err
[ $? -eq 1 ] && [ "$(cat out)" = after ] && [ "$(wc -l <err)" -eq 1 ] &&
	grep -q '^broken.hp:3: unterminated quote; the loop around it is not run$' err
ok $? "-k: a syntax error inside a loop drops the loop (one line), nothing of it runs, the rest does"
printf 'for i in 1 2 {\n for j in a b {\n  echo $i$j\n  "bad {\n }\n echo mid\n}\necho after\n' >broken2.hp
hp -q -k -f broken2.hp >out 2>err
[ $? -eq 1 ] && [ "$(cat out)" = after ] && [ "$(wc -l <err)" -eq 1 ]
ok $? "-k: the same in an inner loop drops the outer one with it, to its '}'"
{ printf 'for i in 1 2 {\n  echo in $i\n  echo %s\n  echo also $i\n}\necho after\n' "$(printf '%05000d' 0)"; } >long.hp
hp -q -k -f long.hp >out 2>err
[ $? -eq 1 ] && [ "$(cat out)" = after ] && grep -q '^long.hp:3: line longer than 4096 bytes$' err
ok $? "-k: a line too long inside a loop drops the loop too"

# The documented limits are the real ones.
max=$(sed -n 's/^#define CMD_MAX_ARGS \([0-9]*\).*/\1/p' "$srcdir/src/cmd/cmd.h")
vals=$((max - 4))
grep -q "$max words: $vals values" "$srcdir/help/for.txt"
ok $? "help for says a list loop takes $vals values ($max words)"
printf 'for x in %s {\n echo $x\n}\n' "$(seq 1 $vals | tr '\n' ' ')" >list.hp
printf 'for x in %s {\n echo $x\n}\n' "$(seq 1 $((vals + 1)) | tr '\n' ' ')" >list2.hp
hp -q -f list.hp >out 2>err && [ "$(wc -l <out)" -eq $vals ] && ! hp -q -f list2.hp >/dev/null 2>&1
ok $? "a list loop takes $vals values and not $((vals + 1))"
i=1
while [ $i -le 9 ]; do
	printf 'for v%d in a b {\n source n%d.hp\n}\n' $i $((i + 1)) >n$i.hp
	i=$((i + 1))
done
echo 'echo bottom' >n10.hp
hp -q -k -f n1.hp >out 2>err
[ $? -eq 1 ] && [ ! -s out ] && [ "$(wc -l <err)" -eq 1 ] && grep -q '^n9.hp:1: .*loops nested more than 8 deep' err
ok $? "loops nest at most 8 deep through source too, refused before the 9th runs"
head -n 8 n1.hp >/dev/null
sed -i 's/source n9.hp/echo deepest/' n8.hp
hp -q -f n1.hp >out 2>err && [ "$(grep -c deepest out)" -eq 256 ]
ok $? "and 8 deep through source runs"
printf 'for a = 1 99 1 {\n for b = 1 10000 1 { }\n}\necho one\nfor a = 1 99 1 {\n for b = 1 10000 1 { }\n}\necho two\n' >budget.hp
hp -q -k -f budget.hp >out 2>err
[ $? -eq 1 ] && [ "$(cat out)" = "one
two" ] && grep -q '^budget.hp:6: .*would pass the 1000000 of one run' err && [ "$(wc -l <err)" -eq 1 ]
ok $? "the 1000000 iterations bound a whole run: the second nest of 990099 is refused"
hp -q -c 'for a = 1 99 1 { for b = 1 10000 1 { } }' -c 'for a = 1 99 1 { for b = 1 10000 1 { } }; echo both' >out 2>err &&
	[ "$(cat out)" = both ]
ok $? "each -c line is a run of its own"

echo "1..$n"
[ "$failed" -eq 0 ]
