#!/bin/sh
# topology.sh - both topologies in one design, through the command language.
#
# There and back restores the first topology's points exactly (the saved
# point lines are the same bytes as before the switch); a second round trip
# saves the same bytes as the first; a file with both sets loads and saves
# back to the same bytes; an old one-topology file loads, and its other
# topology is built; `keep` reads the points literally; the built
# wishbone's C lies on the strut's steering axis A-C0 (checked here from
# the printed coordinates); compare topology's second column is what type
# builds, matched figures differ by 0; compare names the live design by
# its file or preset; bad input fails in one line, with file:line in a
# command file, and leaves the design unchanged.
#
# Environment (Makefile.am): HARDPOINT, srcdir.

: "${HARDPOINT:?HARDPOINT must name the program}" "${srcdir:?srcdir must name the source tree}"
. "${srcdir:-.}/tests/tap.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/topology.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT HUP INT TERM
cd "$tmp" || exit 1
hp() { "$HARDPOINT" "$@"; }
lines() { wc -l < "$1" | tr -d ' '; }

for p in peugeot405 suv; do
	hp -c "preset $p; save a.hp; type $( [ $p = suv ] && echo macpherson || echo wishbone ); save x.hp" >out 2>err
	other=$( [ $p = suv ] && echo macpherson || echo wishbone )
	own=$( [ $p = suv ] && echo wishbone || echo macpherson )
	hp -c "load x.hp; type $own; save b.hp; type $other; save y.hp; type $own; save c.hp" >out 2>err
	ok $? "$p: there and back twice runs"
	grep -v " $other\$" b.hp > b-active.hp
	cmp -s a.hp b-active.hp
	ok $? "$p: there and back restores every point and setting byte for byte"
	[ "$(grep -c " $other\$" b.hp)" -ge 2 ]
	ok $? "$p: the saved design keeps the $other's own points ($(grep -c " $other\$" b.hp) lines)"
	cmp -s b.hp c.hp && cmp -s x.hp y.hp
	ok $? "$p: a second round trip saves the same bytes as the first"
	hp -c "load b.hp; save d.hp" && cmp -s b.hp d.hp
	ok $? "$p: a file with both topologies loads and saves back to the same bytes"
	hp -c "load a.hp; type $other; save e.hp" >out 2>err && cmp -s x.hp e.hp
	ok $? "$p: an old one-topology file loads and builds the same $other"
done

# The built wishbone's C is on the strut's steering axis A-C0.
hp -c 'type wishbone; point C; point A; point C0 macpherson' 2>err | grep -E '^(A|C|C0) ' >pts
awk '{ for (i = 2; i <= 4; i++) v[NR, i] = $i }
	END { # distance of C (row 1) from the line A (row 2) - C0 (row 3), mm
		for (i = 2; i <= 4; i++) { d[i] = v[3, i] - v[2, i]; w[i] = v[1, i] - v[2, i] }
		cx = d[3] * w[4] - d[4] * w[3]; cy = d[4] * w[2] - d[2] * w[4]; cz = d[2] * w[3] - d[3] * w[2]
		dist = sqrt(cx * cx + cy * cy + cz * cz) / sqrt(d[2] ^ 2 + d[3] ^ 2 + d[4] ^ 2)
		exit !(NR == 3 && dist < 2e-3) }' pts
ok $? "the built wishbone's C lies on the strut's axis A-C0 (to the printed 3 decimals)"

# keep: today's literal reading, nothing built, nothing kept.
hp -c 'preset peugeot405; type wishbone keep; save k.hp' >out 2>err
hp -c 'preset peugeot405; save a.hp' >out 2>err
sed 's/^type wishbone$/type macpherson/' k.hp | cmp -s - a.hp
ok $? "type wishbone keep changes the type line only"
grep -q '^type wishbone$' k.hp && ! grep -q ' macpherson$' k.hp
ok $? "keep builds and keeps nothing"

# show points names each set.
hp -c 'type wishbone; show points' >out 2>err
grep -q '^shared by the topologies:' out && grep -q "^wishbone's own:" out &&
	grep -q "^macpherson's own, kept (type macpherson restores them):" out
ok $? "show points shows the shared points, the active topology's and the kept ones"

# Bad input: one line, the design unchanged, file:line in a command file.
for bad in 'type wishbone bogus' 'type macpherson build' 'point A 1 2 3 wishbone' \
	'point C 1 2 wishbone' 'type hexapod'; do
	rc=0; hp -c "save before.hp; $bad; save after.hp" >out 2>err || rc=$?
	[ $rc -ne 0 ] && [ "$(lines err)" -eq 1 ] && [ ! -e after.hp ]
	ok $? "'$bad' fails in one line ($(head -c 120 err))"
	rm -f before.hp after.hp
done
printf 'preset peugeot405\ntype wishbone frobnicate\n' > bad.hp
rc=0; hp -f bad.hp >out 2>err || rc=$?
[ $rc -ne 0 ] && grep -q '^bad.hp:2: ' err
ok $? "a bad type line in a command file names file:line ($(head -c 80 err))"
# a build that cannot be made says why and changes nothing
rc=0; hp -c 'point C0 525.478 583.66 403.968; save before.hp; type wishbone' >out 2>err || rc=$?
hp -c 'point C0 525.478 583.66 403.968; save now.hp' >/dev/null 2>&1
[ $rc -ne 0 ] && grep -q 'cannot build the wishbone: strut points C and C0 coincide' err &&
	cmp -s before.hp now.hp
ok $? "an unbuildable design is refused with its reason ($(head -c 100 err))"

# compare topology: the second column is the design that type builds (its
# statics as show statics gives them, its cost as cost gives it); every
# row matched at design differs by zero; the live design is unchanged.
for p in peugeot405 suv; do
	hp -c "preset $p; save a.hp; compare topology; save b.hp" >cmp 2>err
	ok $? "$p: compare topology runs"
	cmp -s a.hp b.hp
	ok $? "$p: compare topology leaves the design as it was"
	other=$( [ $p = suv ] && echo macpherson || echo wishbone )
	hp -c "preset $p; type $other; show statics; cost" >ref 2>err
	awk 'FILENAME == ARGV[1] && $1 ~ /^(caster|kpi|scrub|trail)$/ && $2 ~ /^-?[0-9.]+$/ { want[$1] = $2; next }
		FILENAME == ARGV[1] && /^cost / { cost = $2; next }
		FILENAME == ARGV[1] { next }
		/^statics at design/ { sec = 1 } /^over wheel/ { sec = 0 }
		sec && ($1 in want) { n++; if ($(NF - 1) - want[$1] > 0.0015 || want[$1] - $(NF - 1) > 0.0015) bad++ }
		/^  cost  / { n++; if ($(NF - 1) - cost > 2e-6 || cost - $(NF - 1) > 2e-6) bad++ }
		END { exit !(n == 5 && bad == 0) }' ref cmp
	ok $? "$p: the other column's statics and cost are those of type $other"
	awk '/^  at design/ { on = 1; next } /^  second order/ { on = 0 }
		on { n++; if ($NF + 0 != 0) bad++ } END { exit !(n == 17 && bad == 0) }' cmp
	ok $? "$p: the 17 figures matched at design differ by 0"
	awk '/^  camber [-+]80/ { if ($NF + 0 != 0) k++ } END { exit !(k >= 1) }' cmp
	ok $? "$p: camber at +-80 mm differs"
done

# compare names the live design by the preset it was loaded as, never "loaded".
hp -c 'compare preset sports' >cmp 2>err && head -1 cmp | grep -q '^compare peugeot405 with sports$'
ok $? "an unsaved design is named by its preset ($(head -1 cmp))"
hp -c 'move A 0 0 1; compare preset sports' >cmp 2>err &&
	head -1 cmp | grep -q '^compare peugeot405 (modified) with sports$' && ! grep -q loaded cmp
ok $? "a changed one is marked modified ($(head -1 cmp))"
hp -c 'save mine.hp; compare preset sports' >cmp 2>err && head -1 cmp | grep -q '^compare mine.hp with sports$'
ok $? "a saved one is named by its file ($(head -1 cmp))"
rc=0; hp -c 'compare topology hexapod' >cmp 2>err || rc=$?
[ $rc -ne 0 ] && [ "$(lines err)" -eq 1 ]
ok $? "compare topology with an unknown type fails in one line ($(head -c 100 err))"

# plot ... with topology draws the other topology beside the live one.
if command -v gnuplot >/dev/null 2>&1; then
	hp -c 'term png p.png; plot camber with topology' >out 2>err && [ -s p.png ] && [ ! -s err ]
	ok $? "plot camber with topology draws ($(head -c 80 err))"
else
	skip "gnuplot is not installed"
fi

# optimize topologies: the live design unchanged; the active topology's
# run is plain optimize's; the other's result, typed in by hand from the
# printed coordinates, has the cost reported; the strut's free C frees
# the wishbone's C, its top mount C0 the pivots F and G, each within its
# range as an offset (100 mm, 50 mm) from its start.
hp -c 'preset sports-study; save a.hp; free C0 50; optimize topologies; undo; save b.hp' >opt 2>err
ok $? "optimize topologies runs on the sports study"
cmp -s a.hp b.hp
ok $? "optimize topologies leaves the design as it was"
hp -c 'preset sports-study; free C0 50; optimize; cost' >plain 2>err
awk 'FILENAME == ARGV[1] && /^cost / { want = $2; next } FILENAME == ARGV[1] { next }
	/^macpherson: cost/ { got = $5 } END { exit !(want != "" && got == want) }' plain opt
ok $? "the strut's run is plain optimize's (cost $(awk '/^cost .* = /{print $2}' plain))"
awk '/^wishbone: cost/ { on = 1; next } /^[a-z]/ { on = 0 }
	on && $1 ~ /\./ { split($1, p, "."); moved[p[1]]++; d = $4 - $2; if (d < 0) d = -d
		lim = p[1] == "F" || p[1] == "G" ? 50 : 100; if (d > lim + 1e-4) bad++ }
	END { exit !(moved["C"] == 3 && moved["F"] == 3 && moved["G"] == 3 && !("C0" in moved) && bad == 0) }' opt
ok $? "the wishbone frees C for C, F and G for the top mount C0, within their offsets"
# the wishbone's optimized points, from its section of the report
awk '/^wishbone: cost/ { on = 1; next } /^[a-z]/ { on = 0 }
	on && $1 ~ /\./ { split($1, p, "."); v[p[1], p[2]] = $4; n[p[1]] = 1 }
	END { print "preset sports-study"; print "type wishbone"
		for (k in n) print "point", k, v[k, "x"], v[k, "y"], v[k, "z"]; print "cost" }' opt > apply.hp
hp -f apply.hp >applied 2>err
awk 'FILENAME == ARGV[1] && /^cost / { got = $2; next } FILENAME == ARGV[1] { next }
	/^wishbone: cost/ { want = $5 } END { r = (got - want) / want; if (r < 0) r = -r; exit !(got != "" && r < 1e-3) }' applied opt
ok $? "the wishbone result typed in by hand costs what was reported ($(awk '/^cost /{print $2}' applied))"
hp -c 'preset suv-study; optimize topologies maxeval 300' >opt 2>err
awk '/^macpherson: cost/ { on = 1; next } /^[a-z]/ { on = 0 } on && $1 ~ /^C0\./ { k++ } END { exit !(k == 3) }' opt
ok $? "the SUV wishbone's free C0 frees the strut's top mount C0"
grep -q '^lower cost: \(macpherson\|wishbone\) (' opt
ok $? "optimize topologies names the topology with the lower cost"

# undo takes a switch back.
hp -c 'save a.hp; type wishbone; undo; save u.hp' >out 2>err && cmp -s a.hp u.hp
ok $? "undo takes the switch back"

# Kept points restored after a shared point moved: one warning naming it.
hp -c 'type wishbone; type macpherson; move A 0 0 5; move B 1 0 0; type wishbone' >out 2>err
ok "$([ $? -eq 0 ] && [ "$(lines err)" -eq 1 ] &&
	grep -q "warning: A, B moved since the wishbone's points were kept.*type wishbone build rebuilds it" err &&
	grep -q 'restored as kept' out; echo $?)" "a restore after A and B moved warns once, naming them ($(head -c 160 err))"
hp -c 'type wishbone; type macpherson; move A 0 0 5; compare topology' >out 2>err
ok "$([ $? -eq 0 ] && [ "$(grep -c 'warning: A moved since' err)" -eq 1 ]; echo $?)" "compare topology warns the same"
for quiet in 'type wishbone; type macpherson; type wishbone' \
	'type wishbone; type macpherson; move A 0 0 5; move A 0 0 -5; type wishbone' \
	'type wishbone; type macpherson; move A 0 0 5; type wishbone build' \
	'type wishbone; type macpherson; point C 513 650 404 wishbone; move A 0 0 5; type wishbone' \
	'type wishbone; type macpherson; move A 0 0 5; save s.hp; load s.hp; type wishbone'; do
	hp -c "$quiet" >out 2>err
	ok "$([ $? -eq 0 ] && [ ! -s err ]; echo $?)" "no warning: $quiet ($(head -c 100 err))"
done

echo "1..$n"
[ "$failed" -eq 0 ]
