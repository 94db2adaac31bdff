#!/bin/sh
# csv.sh - machine output: what a pipeline reads from hardpoint.
#
# --csv: standard output carries only the CSV of `export csv -` (one
# header, every row as many fields as the header, the rows the sweep asked
# for) and the reports go to standard error; without it the table is on
# standard output (so the check can fail).  The design pose of every preset
# reports the design's own values digit for digit.  Hard points go out
# and back in as CSV exactly, and bad rows fail at FILE:LINE.
#
# Environment (Makefile.am): HARDPOINT, srcdir.

: "${HARDPOINT:?HARDPOINT must name the program}" "${srcdir:?srcdir must name the source tree}"
. "${srcdir:-.}/tests/tap.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/csv.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT HUP INT TERM
cd "$tmp" || exit 1

# Is file $1 clean CSV: a header then rows of as many fields?  $2 rows.
clean_csv() {
	awk -F, -v want="$2" 'NR == 1 { nf = NF; if ($1 !~ /^[a-z_]+$/) bad = 1; next }
		NF != nf { bad = 1 } END { exit bad || NR - 1 != want }' "$1"
}

# --- --csv --------------------------------------------------------------------
"$HARDPOINT" --csv -c 'sweep travel -80 80 5; export csv -' >out 2>err
ok $? "--csv: sweep and export exit 0"
clean_csv out 33
ok $? "--csv: standard output is a header and 33 rows of as many fields"
awk -F, 'NR > 1 && $1 != -80 + 5 * (NR - 2) { bad = 1 } END { exit bad }' out
ok $? "--csv: the rows are the travels -80, -75, ... 80, in order"
grep -q '^ *travel  *rack  *camber' err
ok $? "--csv: the sweep's table went to standard error"
"$HARDPOINT" -c 'sweep travel -80 80 5; export csv -' >plain 2>/dev/null
! clean_csv plain 33 && grep -q '^ *travel  *rack  *camber' plain
ok $? "without --csv the table is on standard output (the check above can fail)"
"$HARDPOINT" --csv -c 'steer -60 60 10; export csv -' >out 2>/dev/null && clean_csv out 13
ok $? "--csv: a steering table exports as clean CSV too"
"$HARDPOINT" --csv -c 'preset suv; show statics; solve 10 5; export csv -' >out 2>err
[ $? -eq 1 ] && [ ! -s out ] && grep -q 'nothing to export' err
ok $? "--csv: reports and errors stay off standard output; a failed export exits 1"

# --- the design pose reports the design exactly ---------------------------------
# At travel 0 and rack 0 the mechanism is the design itself: camber and toe
# are static-camber and static-toe digit for digit, and steer, track, the
# wheel-centre and wheelbase changes and the arm angle are exactly 0, also
# when a sweep reaches the design pose warm-started from its neighbours.
# (Before: camber -5.3e-15, track 1.1e-13.)
zero="steer_deg track_mm wc_x_mm wc_y_mm wc_z_mm wheelbase_mm arm_deg"
# design_row FILE CAMBER TOE: the travel-0 rack-0 row of CSV FILE is exact.
design_row() {
	awk -F, -v cam="$2" -v toe="$3" -v zero="$zero" '
		NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; nz = split(zero, z, " "); next }
		$col["travel_mm"] == "0" && $col["rack_mm"] == "0" { rows++
			if ($col["camber_deg"] != cam || $col["toe_deg"] != toe) { bad = 1; print "# camber,toe " $col["camber_deg"] "," $col["toe_deg"] }
			for (i = 1; i <= nz; i++) if ($col[z[i]] != "0") { bad = 1; print "# " z[i] " " $col[z[i]] } }
		END { exit bad || rows != 1 }' "$1"
}
for p in $("$HARDPOINT" -c preset | awk '{ print $1 }'); do
	# an axle without a rack (a swing arm) has its travel sweeps alone
	racks="sweep rack -60 60 10|sweep grid -20 20 10 -30 30 10"
	"$HARDPOINT" -c "preset $p; sweep rack 0 0 1" 2>&1 | grep -q 'needs a rack' && racks=
	for st in "0 0" "-1.3 0.123456789" "3.14159 -1.41421"; do
		set -- $st
		pre="preset $p; set static-camber $1; set static-toe $2"
		good=0
		IFS='|'
		set -f
		sweeps="sweep travel -80 80 10|sweep travel -7.5 7.5 2.5${racks:+|$racks}"
		set +f
		for sw in $sweeps; do
			unset IFS
			"$HARDPOINT" --csv -c "$pre; $sw; export csv -" >pose 2>/dev/null && design_row pose "$1" "$2" || good=1
		done
		unset IFS
		ok $good "$p, static camber $1, toe $2: every sweep's design pose is the design exactly"
	done
done

# --- hard points in and out ------------------------------------------------------
# export points writes name,x,y,z with exact numbers: importing it into
# another design gives back every point of the first, byte for byte as
# `save` writes them; a bad row is an error at FILE:LINE and no point moves.
for p in peugeot405 suv; do
	"$HARDPOINT" -c "preset $p; export points pts-$p.csv; save a-$p.hp" &&
		"$HARDPOINT" -c "preset $p; move A 1 2 3; move C -4 5 6; import points pts-$p.csv; save b-$p.hp" &&
		cmp -s "a-$p.hp" "b-$p.hp"
	ok $? "$p: export points, then import points into a moved design, gives the design back exactly"
done
head -n 1 pts-suv.csv | grep -qx 'name,x,y,z' && [ "$(grep -c . pts-suv.csv)" -eq $(( $(grep -c '^point ' a-suv.hp) + 1 )) ] &&
	grep -q "^A,$(awk '$1 == "point" && $2 == "A" { print $3 "," $4 "," $5 }' a-suv.hp)\$" pts-suv.csv
ok $? "the header is name,x,y,z and there is a row per point, as save writes them"
printf '# from CAD\r\nName, X, Y, Z\r\n\r\nA, 503.46, 687.25, 200\r\n' >cad.csv
"$HARDPOINT" -c 'import points cad.csv; point A' | grep -q '^A  *503.460  *687.250  *200.000$'
ok $? "import accepts comments, CR LF, spaces and any case in the header"
for case in 'name,x,y,z|A,1,2,3|Q,1,2,3|3|unknown point' 'name,x,y,z|A,1,2|2|expected 4 fields' \
	'name,x,y,z|A,1,2,nan|2|out of range' 'name,x,y,z|A,1,2,3|B,1,2,3|A,4,5,6|4|given twice' \
	'name,x,y,w|A,1,2,3|1|header' 'name,x,y,z|1|no points' 'name,x,y,z|C,1,2,3|A,1,e,3|3|expected a number'; do
	printf '%s\n' "$case" | awk -F'|' '{ for (i = 1; i < NF - 1; i++) print $i }' >bad.csv
	line=$(printf '%s\n' "$case" | awk -F'|' '{ print $(NF - 1) }')
	want=$(printf '%s\n' "$case" | awk -F'|' '{ print $NF }')
	"$HARDPOINT" -c 'save before.hp; import points bad.csv' >/dev/null 2>err
	rc=$?
	"$HARDPOINT" -k -c 'import points bad.csv' -c 'diff' >out 2>/dev/null
	[ $rc -eq 1 ] && [ "$(wc -l <err)" -eq 1 ] && grep -q "^bad.csv:$line: import: .*$want" err &&
		[ "$(cat out)" = "no differences" ]
	ok $? "a bad points file ($want) fails at bad.csv:$line and changes nothing"
	[ $? -eq 0 ] || diag err
done
"$HARDPOINT" -c 'import points no-such.csv' 2>err
[ $? -eq 1 ] && grep -q "cannot open 'no-such.csv'" err
ok $? "a missing points file fails in one line"

# --- sweep roll ---------------------------------------------------------------
# Each wheel of each roll row against a lone-wheel solve at that wheel's
# travel (a travel sweep of one pose, at rack 0, where the mirrored wheel
# has the modelled wheel's camber and toe): camber to the ground is camber
# to the body -roll on the left, +roll on the right; toe is to the body.
# The travels are eq. 3-27 with the printed W, and the CSV rounds to the
# printed table.
for p in peugeot405 suv; do
	"$HARDPOINT" --csv -c "preset $p; sweep roll -4 4 1; export csv -" >roll 2>rolltab
	ok $? "$p: sweep roll exports with --csv"
	clean_csv roll 9 && head -1 roll | grep -q '^roll_deg,rack_mm,travel_left_mm,travel_right_mm,camber_left_deg'
	ok $? "$p: sweep roll's CSV is a header and 9 rows of as many fields"
	awk -F, -v p="$p" 'NR > 1 { printf "sweep travel %s %s 1; export csv - append\nsweep travel %s %s 1; export csv - append\n", $3, $3, $4, $4 }
		BEGIN { print "preset " p }' roll >lone.hp
	"$HARDPOINT" --csv -f lone.hp >lone 2>/dev/null
	ok $? "$p: the lone-wheel solves run"
	awk -F, 'NR == FNR { if (FNR > 1) { r[FNR - 1] = $0 } next }
		FNR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
		{ k = FNR - 1; split(r[int((k + 1) / 2)], v, ","); right = k % 2 == 0
		  cam = $col["camber_deg"]; toe = $col["toe_deg"]
		  want_cam = right ? v[6] - v[1] : v[5] + v[1]; want_toe = right ? v[8] : v[7]
		  e = cam - want_cam; if (e < 0) e = -e; if (e > worst) worst = e
		  e = toe - want_toe; if (e < 0) e = -e; if (e > worst) worst = e; n++ }
		END { printf "%d %.3g\n", n, worst; exit !(n == 18 && worst <= 1e-9) }' roll lone >err
	ok $? "$p: both wheels' camber and toe are the lone wheel's at its travel ($(cat err))"
	w=$(sed -n 's/.*W = \([0-9.]*\) mm.*/\1/p' rolltab)
	awk -F, -v w="$w" 'NR > 1 { s = sin($1 * 3.14159265358979 / 180); e = $4 - w / 2 * s
		if (e < 0) e = -e; if (e > 0.05 / 2 + 1e-9 || $3 != -$4) bad = 1 } END { exit bad || w == "" }' roll
	ok $? "$p: travels are -+(W/2) sin(roll), W = $w mm"
	awk -F, 'NR == FNR { if (FNR > 1) c[FNR - 1] = $0; next }
		/^ *-?[0-9.]+ +-?[0-9.]+ +-?[0-9.]+ .* ok$/ && !done { k++; split(c[k], v, ","); split($0, t, " ")
		  n = split("1 3 4 5 6 7 8 9 10 11", ci, " "); split("2 3 3 4 4 4 4 3 3 3", dec, " ")
		  for (j = 1; j <= n; j++) { e = t[j] - v[ci[j]]; if (e < 0) e = -e
		    if (e > 0.5 * 10 ^ -dec[j] + 1e-12) bad = 1 }
		  if (k == 9) done = 1 }
		END { exit bad || k != 9 }' roll rolltab
	ok $? "$p: every CSV value rounds to the printed table's"
done
echo "1..$n"
[ "$failed" -eq 0 ]
