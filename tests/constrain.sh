#!/bin/sh
# constrain.sh - a constraint on a metric the design cannot evaluate yet.
#
# A metric of the anti-roll bar needs the points L, L0 and K.  Constraining
# it on a design without them is accepted with one warning, and the list
# says NOT DEFINED instead of a sentinel number; once the points exist the
# list's margin is the metric (as `metrics` prints it) minus the bound.
# optimize's before/after table lists the metrics the design defines; a
# range constraint is reached from a start that breaks it.
#
# Environment (Makefile.am): HARDPOINT, srcdir.

: "${HARDPOINT:?HARDPOINT must name the program}" "${srcdir:?srcdir must name the source tree}"
. "${srcdir:-.}/tests/tap.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/constrain.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT HUP INT TERM
cd "$tmp" || exit 1
bar='point L 503 610 205; point L0 503 600 325; point K 283 560 325'

"$HARDPOINT" -c 'preset peugeot405; constrain arb-ratio > 3; constrain' >out 2>err
ok $? "constraining an undefined metric is accepted"
[ "$(wc -l < err)" -eq 1 ] && grep -q "^-c:1: warning: arb-ratio is not defined on this design" err
ok $? "one warning line names the metric and where"
grep -q "arb-ratio > 3 *NOT DEFINED: the left-hand side" out && ! grep -q "e+06" out
ok $? "the list says NOT DEFINED, not a sentinel number"

"$HARDPOINT" -c "preset peugeot405; $bar; constrain arb-ratio > 3; constrain; metrics arb-ratio" >out 2>err
ok $? "with the bar's points the constraint is accepted"
[ ! -s err ]
ok $? "no warning once the metric is defined"
m=$(awk '$1 == "arb-ratio" && NF > 2 && $2 != ">" { print $2 }' out)
margin=$(sed -n 's/.*holds (+\([0-9.]*\)).*/\1/p' out)
awk -v m="$m" -v g="$margin" 'BEGIN { exit !(m != "" && g != "" && (m - 3 - g) ^ 2 < 1e-6) }'
ok $? "the margin is the metric minus the bound ($m - 3 = $margin)"

"$HARDPOINT" -c "preset peugeot405; constrain arb-ratio > 3; $bar; constrain" >out 2>/dev/null
grep -q "arb-ratio > 3 *holds" out
ok $? "adding the points later makes the constraint hold"
# optimize's before/after table: only the metrics the design defines, each a number
"$HARDPOINT" -q -c 'preset peugeot405; free B.x 5; optimize maxeval 40' >out 2>err
ok $? "optimize runs"
! grep -q '^arb-' out && ! grep -Eq 'e-3[0-9][0-9]|nan' out && grep -q '^steer-error ' out
ok $? "without the bar's points its metrics are not in optimize's table, and no row is garbage"
"$HARDPOINT" -q -c "preset peugeot405; $bar; free B.x 5; optimize maxeval 40" >out 2>err
grep -Eq '^arb-ratio +[0-9.]+ +[0-9.]+ ' out
ok $? "with them, arb-ratio is in the table before and after"
# a range constraint from a start far outside it (toe range 0.8 deg)
"$HARDPOINT" -q -c 'preset peugeot405; free B 20; free B0 20; constrain toe-range < 0.05; optimize; metrics toe-range' >out 2>err
ok $? "optimize under constrain toe-range < 0.05 runs"
grep -q '(feasible)' out && ! grep -q 'NO feasible' out
ok $? "from a start that breaks it, the result is feasible and says so"
r=$(awk '$1 == "toe-range" && NF > 3 && $3 == "deg" { v = $2 } END { print v }' out)
awk -v r="$r" 'BEGIN { exit !(r != "" && r <= 0.050001) }'
ok $? "and its toe range ($r, as metrics prints it) holds the bound"

# --- a range constraint: one constraint, listed, saved and loaded as one
"$HARDPOINT" -c 'preset peugeot405; constrain 40 < rc-height < 120; constrain toe-range between 0 0.1; constrain; metrics rc-height; save r1.hp; load r1.hp; save r2.hp' >out 2>err
ok $? "constrain LO < X < HI and X between LO HI are accepted"
[ "$(grep -c '^ *[0-9]  ' out)" -eq 2 ] && grep -q '^ *1  40 < rc-height < 120 .*VIOLATED' out &&
	grep -q '^ *2  0 < toe-range < 0.1 .*VIOLATED' out
ok $? "each range is listed as one constraint, between as LO < X < HI"
rc=$(awk '$1 == "rc-height" && $3 == "mm" { print $2 }' out)
m=$(sed -n 's/^ *1  40 < rc-height < 120 *VIOLATED (\(.*\))$/\1/p' out)
awk -v rc="$rc" -v m="$m" 'BEGIN { exit !(rc != "" && m != "" && (m - (120 - rc)) ^ 2 < 1e-4) }'
ok $? "a range's margin is its nearer bound's ($m = 120 - $rc)"
cmp -s r1.hp r2.hp && [ "$(grep -c '^constrain ' r1.hp)" -eq 2 ] && grep -qx 'constrain 40 < rc-height < 120' r1.hp &&
	grep -qx 'constrain 0 < toe-range < 0.1' r1.hp
ok $? "save -> load -> save keeps each range as one line, byte for byte"
"$HARDPOINT" -q -c 'preset peugeot405; free B 20; free B0 20; constrain 160 < rc-height < 165; optimize; metrics rc-height' >out 2>err
r=$(awk '$1 == "rc-height" && $3 == "mm" && NF > 3 { v = $2 } END { print v }' out)
grep -q '(feasible)' out && awk -v r="$r" 'BEGIN { exit !(r != "" && r >= 160 - 1e-5 && r <= 165 + 1e-5) }'
ok $? "optimize holds both halves of a range (rc-height $r in 160 to 165)"
"$HARDPOINT" -c 'preset family-step1; desired; save d.hp' >out 2>err
grep '^desired ' d.hp | cmp -s - out && [ "$(wc -l < out)" -eq 6 ]
ok $? "desired with no arguments lists every desired curve, as saved"

# --- an infeasible optimization explained: only the tie-rod points free,
# the roll centre cannot come down to 120 mm
inf='preset peugeot405; free B 20; free B0 20; constrain rc-height > 40; constrain rc-height < 120'
"$HARDPOINT" -c "$inf; optimize minimize toe-range" >out 2>err
ok $? "an infeasible optimize is no error"
grep -q '^toe-range 0.805475 at the start: NO feasible design found in [0-9]* evaluations' out && ! grep -qi 'converged' out
ok $? "it says in one line what it did, and never 'converged' beside no feasible design"
grep -q 'constraint 2, rc-height < 120: broken by [0-9.]* mm' out && ! grep -q 'constraint 1,' out
ok $? "it names the broken constraint by number and as constrain lists it, not the one that holds"
best=$(sed -n 's/.*rc-height reaches down to \([0-9.]*\) mm at best.*/\1/p' out)
by=$(sed -n 's/.*constraint 2, rc-height < 120: broken by \([0-9.]*\) mm.*/\1/p' out)
"$HARDPOINT" -q -c 'preset peugeot405; free B 20; free B0 20; optimize algo cobyla minimize rc-height; metrics rc-height' >cob 2>/dev/null
cob=$(awk '$1 == "rc-height" && $3 == "mm" && NF > 3 { v = $2 } END { print v }' cob)
awk -v b="$best" -v c="$cob" 'BEGIN { exit !(b != "" && c != "" && b > 120 && b <= c + 1e-3 && c - b < 0.5) }'
ok $? "the best rc-height within the bounds ($best) is COBYLA's alone ($cob), and above 120"
"$HARDPOINT" -c "$inf; optimize minimize toe-range; show optimize; optimize apply; metrics rc-height; sensitivity rc-height; undo; metrics rc-height" >out2 2>err
ok $? "show optimize and optimize apply run after it"
grep -q '^position  *infeasible  *initial' out2
ok $? "show optimize shows the least infeasible design beside the start"
after=$(awk '$1 == "rc-height" && $3 == "mm" { print $2; exit }' out2)
back=$(awk '$1 == "rc-height" && $3 == "mm" { v = $2 } END { print v }' out2)
awk -v a="$after" -v by="$by" -v b="$best" -v k="$back" 'BEGIN { exit !(a != "" && (a - 120 - by) ^ 2 < 1e-4 && a >= b - 1e-3 && (k - 170.773) ^ 2 < 1e-4) }'
ok $? "optimize apply takes it: rc-height $after breaks the bound by $by as said, no lower than $best; undo goes back"
sens=$(sed -n 's/.*rc-height moves most with (per mm, `sensitivity rc-height`): //p' out)
top2=$(awk 'NF == 2 && $1 ~ /^[A-Z][A-Z0-9]*\.[xyz]$/ && $1 !~ /^B0?\./ { print $1 }' out2 | head -2 | sort | tr '\n' ' ')
ez=$(awk '$1 == "E.z" { print $2 }' out2)
[ "$top2" = "A.z E.z " ] && echo "$sens" | grep -q "^E.z +\{0,1\}$(printf '%.4g' "$ez")" && echo "$sens" | grep -q 'A.z'
ok $? "the coordinates not free that move it most are sensitivity's (A.z, E.z; E.z $ez): $sens"

# Constraints that contradict each other, or a free coordinate's bounds,
# are refused before the optimizer runs (it said "nothing left to gain").
"$HARDPOINT" -q -c 'free A.z; constrain A.z > 500; constrain A.z < 100; optimize' >out 2>err
[ $? -eq 1 ] && [ "$(wc -l <err)" -eq 1 ] && ! grep -q evaluations out &&
	grep -q 'constraints 1 (A.z > 500) and 2 (A.z < 100) contradict each other' err
ok $? "A.z > 500 and A.z < 100: said to contradict each other, before running"
"$HARDPOINT" -q -c 'free A; constrain kpi > 12; constrain 11 > kpi; optimize' >out 2>err
[ $? -eq 1 ] && ! grep -q evaluations out && grep -q 'constraints 1 (kpi > 12) and 2 (11 > kpi) contradict' err
ok $? "the same for a metric, either way round"
"$HARDPOINT" -q -c 'free A.z; constrain A.z > 500; optimize' >out 2>err
[ $? -eq 1 ] && ! grep -q evaluations out && grep -q 'A.z is free from 91.5 to 291.5 mm only' err
ok $? "a free coordinate bounded out of reach of its free bounds: refused before running"
"$HARDPOINT" -q -c 'free A.z; constrain A.z > 150; constrain A.z < 200; constrain A.z > B.z; optimize maxeval 50' >out 2>err
! grep -q contradict err
ok $? "bounds that leave room, and a constraint between two operands, are not refused"

echo "1..$n"
[ "$failed" -eq 0 ]
