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
echo "1..$n"
[ "$failed" -eq 0 ]
