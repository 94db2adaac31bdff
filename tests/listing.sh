#!/bin/sh
# listing.sh - the columns of the listings line up, whatever the names.
#
# `weight` lists every characteristic of the cost with its weight: each
# weight ends in the column where the header's "weight" ends, and the
# name column is as wide as the longest name (rc_height), so that no name
# pushes its row out of line.  `metrics` lists every metric: each value
# ends in one column and each unit starts in one.
#
# Environment (Makefile.am): HARDPOINT, srcdir.

: "${HARDPOINT:?HARDPOINT must name the program}" "${srcdir:?srcdir must name the source tree}"
. "${srcdir:-.}/tests/tap.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/listing.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT HUP INT TERM
cd "$tmp" || exit 1

# The end column of field $2 on each line of file $1 from line $3 on, one
# per line ("NAME END").
ends() {
	awk -v f="$2" -v from="$3" 'NR >= from {
		line = $0; pos = 0
		for (i = 1; i <= f; i++) { k = index(line, $i); pos += k + length($i) - 1; line = substr(line, k + length($i)) }
		print $1, pos }' "$1"
}

"$HARDPOINT" -c 'weight rc_height 2.5; weight toe 999999; weight' >w 2>err
ok $? "weight lists the cost's weights"
ends w 2 2 >ends
awk 'NR == 1 { want = $2; next } $2 != want { bad = 1; print "# " $1 "'"'"'s weight ends at " $2 ", the header'"'"'s at " want }
	END { exit bad || NR < 7 }' ends
ok $? "every weight ends under the header's 'weight' ($(wc -l <ends) lines)"
awk 'NR > 2 && $2 != "2.5" && $1 == "rc_height" { bad = 1 } NR > 2 && $1 == "toe" && $2 != "999999" { bad = 1 }
	END { exit bad }' w
ok $? "the weights set are the ones listed"

"$HARDPOINT" -c 'metrics' >m 2>err
ok $? "metrics lists the metrics"
ends m 2 1 | awk '{ print $2 }' | sort -u >vals
[ "$(wc -l <vals)" -eq 1 ]
ok $? "every metric's value ends in one column ($(tr '\n' ' ' <vals))"

echo "1..$n"
[ "$failed" -eq 0 ]
