#!/bin/sh
# compare.sh - `compare` against numbers worked out here from other
# commands, and `diff preset NAME`.
#
# A design compared with itself differs by zero everywhere.  For the
# default design beside `preset sports`, and the SUV (a wishbone) beside
# its optimized form: each static equals `show statics` of its design;
# each range row equals the min or max, computed here by awk, of that
# design's own `sweep travel` / `sweep rack` CSV over the live design's
# ranges; the lock rows equal `steer lock`'s left turn; every difference
# is the second column minus the first (to the last printed decimal).  Bad
# arguments fail in one line and leave the design unchanged.
#
# Environment (Makefile.am): HARDPOINT, srcdir.

: "${HARDPOINT:?HARDPOINT must name the program}" "${srcdir:?srcdir must name the source tree}"
. "${srcdir:-.}/tests/tap.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/compare.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT HUP INT TERM
cd "$tmp" || exit 1
hp() { "$HARDPOINT" "$@"; }

# The rows of compare report $1 as "SECTION:LABEL A B DIFF" (label words
# joined by _, units dropped).
rows() {
	awk '/^statics/ { s = "statics" } /^over wheel/ { s = "travel" } /^over rack/ { s = "rack" }
		/^at full/ { s = "lock" } /^cost,/ { s = "cost" }
		/^  / { n = NF; lab = $1; for (i = 2; i <= n - 3; i++) if ($i !~ /^(deg|mm|%)$/) lab = lab "_" $i
			print s ":" lab, $(n - 2), $(n - 1), $n }' "$1"
}

# What compare should print for the design SETUP builds, over travel
# range $2 and rack range $3, as "SECTION:LABEL VALUE".
expected() {
	hp -c "$1; show statics" >st
	hp --csv -c "$1; sweep travel $2; export csv -" >tr 2>/dev/null
	hp --csv -c "$1; sweep rack $3; export csv -" >rk 2>/dev/null
	hp -c "$1; steer lock" >lk
	awk '$1 ~ /^[a-z_]+$/ && $2 ~ /^-?[0-9.]+$/ && NF >= 3 { print "statics:" $1, $2 }
		/tie-rod length/ { print "statics:tie-rod", $3 }' st
	for f in tr rk; do
		awk -F, -v sec=$([ $f = tr ] && echo travel || echo rack) '
			NR == 1 { for (i = 1; i <= NF; i++) { c = $i; sub(/_(mm|deg)$/, "", c); name[i] = c }; next }
			$NF != "ok" { fail++; next }
			{ for (i = 3; i < NF; i++) if ($i != "") {
				if (!(i in lo) || $i + 0 < lo[i]) lo[i] = $i + 0
				if (!(i in hi) || $i + 0 > hi[i]) hi[i] = $i + 0 } }
			END { for (i in lo) { print sec ":" name[i] "_min", lo[i]; print sec ":" name[i] "_max", hi[i] }
				print sec ":unsolved_poses", fail + 0 }' $f
	done
	awk '/left  turn/ { gsub(/[(),]/, " ")
		for (i = 1; i < NF; i++) if ($i ~ /^(rack|inner|outer|error|Ackermann)$/) print "lock:" tolower($i), $(i + 1) + 0 }' lk
}

# Compare the rows of column $2 (2: A, 3: B) of rows file $1 with file $3:
# equal to the printed decimals; prints how many rows were checked.
agree() {
	awk -v col="$2" 'function tol(v,  f) { split(v, f, "."); return 0.51 * 10 ^ -length(f[2]) }
		FILENAME == ARGV[1] { want[$1] = $2; next }
		$col == "-" { next }
		!($1 in want) { if ($1 !~ /^cost:/) { bad = 1; print "# " $1 ": no independent value" }; next }
		{ k++; d = $col - want[$1]; if (d < 0) d = -d
		  if (d > tol($col) + tol(want[$1])) { bad = 1; print "# " $1 ": printed " $col ", expected " want[$1] } }
		END { print "# " k " rows checked"; exit bad || k < 25 }' "$3" "$1"
}

hp -c 'compare preset peugeot405' >self 2>err
ok $? "compare preset peugeot405 on the default design runs"
rows self | awk '$4 != "-" && $4 + 0 != 0 { bad = 1; print "# " $0 } END { exit bad || NR < 40 }'
ok $? "the default design compared with itself: every difference is 0"

for pair in "preset peugeot405:sports" "preset suv:suv-optimized"; do
	setup=${pair%%:*} other=${pair#*:}
	hp -c "$setup; compare preset $other" >cmp 2>err
	ok $? "$setup; compare preset $other runs"
	rows cmp >rows
	awk '$2 != "-" && $3 != "-" { d = $3 - $2 - $4; if (d < 0) d = -d
		split($4, f, "."); if (d > 1.01 * 10 ^ -length(f[2])) { bad = 1; print "# " $0 } }
		END { exit bad }' rows
	ok $? "$other: every difference is the second column minus the first"
	tr=$(hp -c "$setup; show travel" | cut -d' ' -f2-)
	rk=$(hp -c "$setup; show rack" | cut -d' ' -f2-)
	expected "$setup" "$tr" "$rk" >want.a
	expected "preset $other" "$tr" "$rk" >want.b
	agree rows 2 want.a
	ok $? "$setup: statics, ranges and lock agree with show statics, the sweeps and steer lock"
	agree rows 3 want.b
	ok $? "$other: statics, ranges and lock agree with show statics, the sweeps and steer lock"
	for sec in travel rack; do
		f=$([ $sec = travel ] && echo tr || echo rk)
		hp --csv -c "$setup; sweep $sec $([ $sec = travel ] && echo "$tr" || echo "$rk"); export csv -" 2>/dev/null |
			head -1 | tr , '\n' | sed 's/_\(mm\|deg\)$//' >cols
		awk -v sec=$sec -F'[: ]' '$1 == sec && $2 ~ /_min$/ { sub(/_min$/, "", $2); print $2 }' rows >order
		awk 'FILENAME == ARGV[1] { at[$1] = NR; next } { if (!($1 in at) || at[$1] <= last) bad = 1; last = at[$1] }
			END { exit bad || FNR < 5 }' cols order
		ok $? "$setup: the $sec ranges come in the sweep CSV's column order (the table's)"
	done
done

hp -c 'preset sports; save sports.hp' && hp -c 'compare sports.hp' >file && hp -c 'compare preset sports' >pre
rows file >file.rows && rows pre >pre.rows && cmp -s file.rows pre.rows
ok $? "compare FILE and compare preset NAME of the same design print the same rows"

for bad in 'compare nosuch.hp' 'compare preset nosuch' 'compare sports.hp extra' 'compare'; do
	hp -c "move A 0 0 1; $bad" >out 2>err
	[ $? -eq 1 ] && [ "$(wc -l <err)" -eq 1 ]
	ok $? "'$bad' fails with one line: $(cat err)"
done
hp -k -c 'move A 0 0 1' -c 'compare preset nosuch' -c 'diff' >out 2>/dev/null
grep -q '^+ point A' out && [ "$(grep -c '^[-+]' out)" -eq 2 ]
ok $? "a failed compare leaves the design as it was"

hp -c 'diff preset sports' >d
grep -q '^- point A' d && grep -q '^+ point A' d && ! grep -q 'no differences' d
ok $? "diff preset NAME lists the lines that differ from the preset"
hp -c 'diff preset peugeot405' | grep -qx 'no differences'
ok $? "diff preset NAME of the loaded preset: no differences"

echo "1..$n"
[ "$failed" -eq 0 ]
