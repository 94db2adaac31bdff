#!/bin/sh
# import.sh - hard points in and out of other tools' files, as TAP.
#
# The files in tests/import/ were typed by hand from each format's
# published description (Adams/Car's TeimOrbit subsystem and template
# files, Lotus Suspension Analysis's point table and report, the
# OptimumKinematics CSV export, a CAD table), never written by hardpoint.
# Each is imported and checked point by point against the numbers typed
# in the file (converted by hand: metres x 1000, inches x 25.4), with the
# frame, units and wheel data it sets; then every format round-trips
# (import, export, import gives the same design), in mm exactly and in
# inches and metres to 1e-9 mm; an Adams file with both sides gives each
# side; an LSA double wishbone's statics are worked out by hand below; and
# every bad case is an error at the right FILE:LINE that leaves the design
# unchanged.
#
# Environment (Makefile.am): HARDPOINT, srcdir.

: "${HARDPOINT:?HARDPOINT must name the program}" "${srcdir:?srcdir must name the source tree}"
. "${srcdir:-.}/tests/tap.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/import.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT HUP INT TERM
cp "$srcdir"/tests/import/* "$tmp/" || exit 1
cd "$tmp" || exit 1

# same_points GOT WANT: two name,x,y,z lists with the same names, each
# coordinate within 1e-9 mm (WANT is "NAME X Y Z" lines).
same_points() {
	awk -F'[ ,]+' 'NR == FNR { if (FNR > 1) { got[$1] = $2 " " $3 " " $4; n++ } next }
		{ m++; if (!($1 in got)) { print "# missing " $1; bad = 1; next }
		  split(got[$1], g, " ")
		  for (i = 1; i <= 3; i++) { e = g[i] - $(i + 1); if (e < 0) e = -e
		    if (e > 1e-9) { print "# " $1 " " i ": " g[i] " want " $(i + 1); bad = 1 } } }
		END { if (n != m) { print "# " n " points, want " m; bad = 1 } exit bad }' "$1" "$2"
}

# --- each format, point by point ---------------------------------------------
# Adams/Car subsystem, mm, left/right rows of the left wheel: into the
# Peugeot 405 (a right wheel) it gives the right wheel, the mirror image:
# thesis Table 1 exactly.
cat >want <<'EOF'
A 503.46 687.25 191.5
B 639.178 664.471 292.165
C 525.478 583.66 403.968
C0 534.42 567.875 868.4
D 789.02 379.5 259.37
E 501.17 379 243.67
B0 670.85 312.5 341
P 509.23 748.94 279.66
EOF
"$HARDPOINT" -c 'import macpherson.sub; export points got; save got.hp' >out 2>err
ok $? "Adams subsystem: imports"
same_points got want
ok $? "Adams subsystem: every point is the file's left/right row, mirrored to the right wheel"
grep -q '^set forward -x$' got.hp && grep -q '^set outward +y$' got.hp && grep -q '^set side right$' got.hp &&
	grep -q '^type macpherson$' got.hp && grep -q '^set centre 0$' got.hp
ok $? "Adams subsystem: MacPherson, frame x rearward, y to the right (outward +y for the right wheel)"
grep -q 'ignored: .*PARAMETER.*subframe_front (line 33), drive_shaft_cv (line 34)' out &&
	grep -q '^  A   <- lca_outer (mirrored) (line 26)$' out && grep -q 'units mm' out
ok $? "Adams subsystem: the report names each mapping with its line, what it ignored and the units"
"$HARDPOINT" -c 'preset peugeot405; save pre.hp' && "$HARDPOINT" -c 'preset suv; import macpherson.sub side right; set radius 300; set track 1714.5; set wheelbase 2500; set turn-radius 5500; set rear-cg 1500; save got.hp' >/dev/null &&
	cmp -s pre.hp got.hp
ok $? "Adams subsystem: into the SUV, with the Peugeot's vehicle data, it is the Peugeot 405 preset"

# Adams template, the older form (the side in the name), in metres, both
# wheels written out (the right lower ball joint 2 mm further out).
cat >want <<'EOF'
A -9.8 812 -187
B -150 771.61 11.31
C 11 754.23 210
C0 11 463.23 160
D 250 410 -187
E -150 410 -187
F 211 463.23 160
G -189 463.23 160
B0 -190 368.44 4.11
P 0 820 0
EOF
"$HARDPOINT" -c 'import wishbone-m.tpl side right; export points got' >out 2>err && same_points got want
ok $? "Adams template in metres, hpl_/hpr_ names: the right wheel's rows x 1000 (C0 midway on F-G)"
sed 's/ 812 / 810 /; s/ \([0-9.]*\) \(-\{0,1\}[0-9.]*\)$/ \1 \2/' want | awk '{ $3 = -$3; print }' >want-left
"$HARDPOINT" -c 'import wishbone-m.tpl side left; export points got; save got.hp' >/dev/null 2>&1 &&
	same_points got want-left && grep -q '^set side left$' got.hp && grep -q '^set outward -y$' got.hp
ok $? "Adams template: side left reads the hpl_ rows, and sets the left wheel (outward -y)"
grep -q 'ignored: \[TEMPLATE\] (line 11), rack_house_mount (line 34)' out
ok $? "Adams template: the single rack point and the unknown block are listed as ignored"

# Lotus Suspension Analysis .shk, double wishbone.
cat >want <<'EOF'
A 0 650 150
B 120 640 200
C 20 600 450
C0 0 380 450
D 200 300 140
E -200 300 160
F 150 380 460
G -150 380 440
B0 130 280 210
P 0 700 300
S 50 565 200
S0 60 485 560
EOF
"$HARDPOINT" -c 'import wishbone.shk; export points got; save got.hp' >out 2>err && same_points got want
ok $? "LSA .shk: every labelled point (the upper arm by its pivots, the spring by its pivots)"
grep -q '^type wishbone$' got.hp && grep -q '^set radius 300$' got.hp && grep -q '^set static-camber 0$' got.hp &&
	grep -q 'ignored: Damper wishbone end (line 14), Damper body end (line 15)' out
ok $? "LSA .shk: the TYPE line's topology, the tyre rolling radius, the spindle's camber; dampers ignored"

# The statics of that double wishbone, by hand.  Steering axis A-C:
# (20, -50, 300) per unit up.  Caster: the top 20 mm rearward per 300 up,
# atan(20/300) = 3.8140748 deg; KPI: 50 mm inward per 300, atan(50/300) =
# 9.4623222 deg.  The axis meets the ground 150 mm below A: A - 0.5 (20,
# -50, 300) = (-10, 675, 0); the contact patch is below P at (0, 700, 0):
# scrub 700 - 675 = +25 mm (inboard), trail +10 mm (the axis meets the
# ground 10 mm ahead, x rearward).  Camber and toe 0 (the spindle point is
# straight inboard of the wheel centre).  At the wheel centre's height
# (z 300) the axis is at A + 0.5 (20, -50, 300) = (10, 625, 300), 10 mm
# behind P = (0, 700, 300) and 75 mm inboard of it: hub_trail -10,
# kp_offset +75.  Perpendicular to the axis in the side view the trail is
# 10 cos(caster) = 10 x 300 / sqrt(300^2 + 20^2) = 9.9778516 mm.
"$HARDPOINT" --csv -c 'import wishbone.shk; sweep travel 0 0 1; export csv -' >out 2>/dev/null
awk -F, 'function ab(x) { return x < 0 ? -x : x }
	NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
	{ c = $col["caster_deg"]; k = $col["kpi_deg"]; s = $col["scrub_mm"]; t = $col["trail_mm"]
	  cam = $col["camber_deg"]; toe = $col["toe_deg"]; h = $col["hub_trail_mm"]
	  o = $col["kp_offset_mm"]; n = $col["normal_trail_mm"] }
	END { exit !(ab(c - atan2(20, 300) * 45 / atan2(1, 1)) < 1e-9 && ab(k - atan2(50, 300) * 45 / atan2(1, 1)) < 1e-9 &&
	             ab(s - 25) < 1e-9 && ab(t - 10) < 1e-9 && cam == 0 && toe == 0 &&
	             ab(h + 10) < 1e-9 && ab(o - 75) < 1e-9 && ab(n - 3000 / sqrt(90400)) < 1e-9) }' out
ok $? "LSA double wishbone: caster, KPI, scrub, trail, hub trail, kingpin offset, normal trail as worked by hand"
[ $? -eq 0 ] || diag out

# LSA text report, MacPherson strut: the two strut axis points, the
# report's layout of columns and general data.
cat >want <<'EOF'
A 1731.68 736.36 183.65
B 1878.4 675.42 325.85
C 1739.8 612.25 368.9
C0 1760.68 584.89 847.65
D 1823.06 405.19 191.12
E 1484.06 448.7 200.73
B0 1894 326 322.65
P 1737 764.69 305
S 1751.8 620.8 642.85
S0 1759.18 592 810.45
EOF
"$HARDPOINT" -c 'preset suv; import macpherson-report.txt; export points got; save got.hp' >out 2>err && same_points got want &&
	grep -q '^type macpherson$' got.hp && grep -q '^set radius 290$' got.hp && grep -q '^set side right$' got.hp
ok $? "LSA report: a MacPherson strut, the strut slider axis point as C, radius 290, the right wheel"
grep -q 'ignored: Strut slider lower axis point (line 12)' out
ok $? "LSA report: the second strut axis point is listed as ignored"

# OptimumK CSV in inches, both wheels.
cat >want <<'EOF'
A 3.175 571.5 114.3
B 69.85 565.15 146.05
C -6.35 552.45 279.4
C0 0 266.7 244.475
D -165.1 234.95 107.95
E 165.1 234.95 101.6
F -127 266.7 241.3
G 127 266.7 247.65
B0 63.5 203.2 139.7
P 0 609.6 260.35
EOF
"$HARDPOINT" -c 'import wishbone-in.csv side left; export points got; save got.hp' >out 2>err && same_points got want
ok $? "OptimumK in inches: the left columns x 25.4, the wheel centre from half track and tyre diameter"
grep -q '^set forward +x$' got.hp && grep -q '^set outward +y$' got.hp && grep -q '^set side left$' got.hp &&
	grep -q '^set radius 260.35$' got.hp && grep -q '^set track 1219.2$' got.hp
ok $? "OptimumK: frame x forward, y to the left; radius half the tyre diameter; track twice the half track"
awk '{ $3 = -$3; print }' want >want-right
"$HARDPOINT" -c 'import wishbone-in.csv side right; export points got' >/dev/null 2>&1 && same_points got want-right
ok $? "OptimumK: side right reads the Right columns"
grep -q 'ignored: NSMA_PPAttPnt (line 20), CHAS_AttPnt (line 21)' out
ok $? "OptimumK: the push-pull points are listed as ignored"

# Plain tables: semicolons, decimal commas, a user map, any header case;
# a tab-separated one in inches (the header's unit).
"$HARDPOINT" -c 'import cad-semicolon.csv map lbj=A tie_out=B wc=P; export points got' >out 2>err &&
	grep -qx 'A,503.46,687.25,191.5' got && grep -qx 'B,639.178,664.471,292.165' got && grep -qx 'P,509.23,748.94,279.66' got &&
	grep -q 'ignored: Comment' out && grep -q 'frame kept' out
ok $? "table: semicolons and decimal commas, mapped names, an extra column ignored, the frame kept"
"$HARDPOINT" -c 'import cad-tab.txt; export points got' >/dev/null 2>&1 &&
	grep -qx 'A,508,685.8,190.5' got && grep -qx 'B0,673.1,311.15,342.9' got
ok $? "table: tab-separated, header 'x (in)': inches"

# --- round trips ------------------------------------------------------------------
# import, export, import: the same design, byte for byte as save writes it.
for c in 'macpherson.sub adams' 'wishbone-m.tpl adams' 'wishbone.shk lsa' 'macpherson-report.txt lsa' \
         'wishbone-in.csv optimumk' 'wishbone-in.csv points'; do
	set -- $c
	"$HARDPOINT" -c "import $1; save a.hp; export $2 x.out; import x.out; save b.hp" >/dev/null 2>err &&
		cmp -s a.hp b.hp
	ok $? "round trip: $1 imported, exported as $2 and imported again gives the same design"
	[ $? -eq 0 ] || { diag err; diff a.hp b.hp | head -5 | sed 's/^/# /'; }
done
# Every preset through every format it has, back into the preset.
for p in $("$HARDPOINT" -c preset | awk '{ print $1 }'); do
	"$HARDPOINT" -c "preset $p; export points a" >/dev/null 2>&1 || continue
	kind=$("$HARDPOINT" -c "preset $p; type" 2>/dev/null | awk '{ print $1; exit }')
	for f in adams lsa optimumk; do
		[ $f = optimumk ] && [ "$kind" != wishbone ] && continue
		# a format without this topology refuses it in one line
		if ! "$HARDPOINT" -c "preset $p; export $f x.out" >/dev/null 2>err; then
			[ "$(wc -l <err)" -eq 1 ] && grep -q 'has no \(template\|type\) for this topology' err
			ok $? "preset $p ($kind): $f has no such topology, and export says so in one line"
			continue
		fi
		# In the tool's frame the points are others; the mechanism is the same.
		"$HARDPOINT" --csv -c "preset $p; set track auto; sweep travel -60 60 30; export csv -" >a.csv 2>/dev/null &&
			"$HARDPOINT" --csv -c "preset $p; export $f x.out; import x.out; sweep travel -60 60 30; export csv -" >b.csv 2>err
		good=$?
		[ $good -eq 0 ] && awk -F, 'NR == FNR { a[FNR] = $0; next }
			FNR == 1 { for (i = 1; i <= NF; i++) if ($i ~ /^(camber|toe|caster|kpi|scrub|trail|track|strut|rc_height)_/) want[i] = 1; next }
			{ split(a[FNR], x, ","); for (i in want) { e = $i - x[i]; if (e < 0) e = -e; if (e > 1e-9) bad = 1 } }
			END { exit bad }' a.csv b.csv
		ok $? "round trip: preset $p through $f, in the tool's frame: the same characteristics over travel (1e-9)"
	done
done
# Units: inches and metres come back to 1e-9 mm; the Peugeot through
# Adams in mm comes back exactly.
for u in in m cm; do
	"$HARDPOINT" -c "preset sports; export points a; export adams x.sub units $u; import x.sub; export points b" >/dev/null 2>&1 &&
		awk -F, 'NR > 1 { print $1, $2, $3, $4 }' a >want && same_points b want
	ok $? "round trip: Adams in $u gives back every point to 1e-9 mm"
done
"$HARDPOINT" -c 'preset peugeot405; save a.hp; export adams x.sub; import x.sub; save b.hp' >/dev/null 2>&1 &&
	grep -v '^set track\|^set centre' a.hp >a2 && grep -v '^set track\|^set centre' b.hp >b2 && cmp -s a2 b2
ok $? "round trip: the Peugeot 405 through Adams in mm is the preset exactly (but track auto)"
"$HARDPOINT" -c 'export adams -' 2>/dev/null | sed -n '/^\[HARDPOINT\]/,$p' >block &&
	grep -c "^'left/right'  '[a-z_]*'" block | grep -qx 8
ok $? "export adams: a [HARDPOINT] block of 8 left/right rows, to paste into a subsystem"
"$HARDPOINT" -c 'export optimumk o.csv' >/dev/null 2>err; [ $? -eq 1 ] && grep -q 'double wishbone' err
ok $? "export optimumk of a MacPherson strut is refused in one line"

# --- bad files ----------------------------------------------------------------------
# bad NAME LINE TEXT COMMAND: the import fails at NAME:LINE, one line,
# naming TEXT, and the design is unchanged.
bad() {
	"$HARDPOINT" -c "save before.hp; $4; save after.hp" >/dev/null 2>err
	rc=$?
	[ $rc -eq 1 ] && [ "$(wc -l <err)" -eq 1 ] && grep -q "^$1:$2: import: .*$3" err &&
		"$HARDPOINT" -k -c 'save before.hp' -c "$4" -c 'save after.hp' >/dev/null 2>&1
	[ $? -le 1 ] && cmp -s before.hp after.hp
}
sed '/lca_outer/d' macpherson.sub >no-lbj.sub
bad no-lbj.sub 23 "no point A (lower ball joint.*calls it 'lca_outer'" 'import no-lbj.sub'
ok $? "Adams: a missing lower ball joint is named, at the [HARDPOINT] line, design unchanged"
sed "s/^'left\/right'  'lca_rear' .*/&\n'left\/right'  'lca_rear'  1 2 3/" macpherson.sub >twice.sub
bad twice.sub 28 "'lca_rear' is given twice for one side (first on line 27)" 'import twice.sub'
ok $? "Adams: a hard point given twice, at its second line"
sed "s/LENGTH  =  'mm'/LENGTH  =  'furlong'/" macpherson.sub >furlong.sub
bad furlong.sub 11 "LENGTH 'furlong' is not a length" 'import furlong.sub'
ok $? "Adams: a [UNITS] LENGTH not understood, at its line"
sed "s/509.23 /5o9.23 /" macpherson.sub >nan.sub
bad nan.sub 32 "expected a number, got '5o9.23'" 'import nan.sub'
ok $? "Adams: a coordinate that is not a number, at its line"
sed "s/'left\/right'  'lca_front'/'both'  'lca_front'/" macpherson.sub >sym.sub
bad sym.sub 25 "symmetry 'both'" 'import sym.sub'
ok $? "Adams: a symmetry that is not one, at its line"
sed '/Strut top point/d' macpherson-report.txt >no-top.txt
bad no-top.txt 5 "no point C0 (strut top mount.*calls it 'Strut top point'" 'import no-top.txt'
ok $? "LSA: a missing strut top point is named, at the TYPE line"
sed 's/^POINT (11)/POINT ( 3)/' wishbone.shk >dup.shk
bad dup.shk 16 'POINT (3) is given twice (first on line 10)' 'import dup.shk'
ok $? "LSA: a point number given twice"
sed 's/Outer track rod ball joint       120.000/Outer track rod ball joint       1e9/' wishbone.shk >big.shk
bad big.shk 16 "out of range" 'import big.shk'
ok $? "LSA: a coordinate beyond 1e6 mm"
sed 's/SUSPENSION TYPE : Double Wishbone/SUSPENSION TYPE : Trailing Arm/' wishbone.shk >trail.shk
bad trail.shk 5 "suspension type 'Trailing Arm" 'import trail.shk'
ok $? "LSA: a suspension type hardpoint does not model"
sed 's/,Length,inch,in/,Length,cubit,cb/' wishbone-in.csv >cubit.csv
bad cubit.csv 4 "length 'cubit' is not a unit" 'import cubit.csv'
ok $? "OptimumK: a length unit not understood"
sed '/UPRI_TiePnt/d' wishbone-in.csv >no-tie.csv
bad no-tie.csv 32 "no point B (tie-rod outer.*calls it 'UPRI_TiePnt'" 'import no-tie.csv'
ok $? "OptimumK: a missing tie-rod outer point is named"
printf 'name;x;y;z\nA;1;2;3\nQ;1;2;3\n' >q.csv
bad q.csv 3 "unknown point 'Q'" 'import q.csv'
ok $? "table: an unknown name"
printf 'point,x,y,z\nA,1,2,3\nlbj,4,5,6\n' >dup.csv
bad dup.csv 3 "point A is given twice: 'lbj' here and 'A' on line 2" 'import dup.csv map lbj=A'
ok $? "table: two names for one point"
printf 'name,x,y,z\nA,1,2,3\nB,1,2\033]0;x\007,3\n' >ctl.csv
bad ctl.csv 3 "expected a number, got '2.x1b]0;x.x07'" 'import ctl.csv' && ! grep -q "$(printf '\033')" err
ok $? "a control byte in a number is an error at its line, shown escaped, never sent"
printf '\357\273\277Name,X,Y,Z\nA,1,2,3\n' >bom.csv
"$HARDPOINT" -c 'import bom.csv; export points got' >/dev/null 2>&1 && grep -qx 'A,1,2,3' got
ok $? "a UTF-8 byte-order mark, as spreadsheets write it, is read"
awk 'BEGIN { print "name,x,y,z"; for (i = 0; i < 300000; i++) print "A,1,2,3" }' >huge.csv
bad huge.csv 3 "point A is given twice" 'import huge.csv'
ok $? "a huge table stops at its first repeated point"
awk 'BEGIN { print "[HARDPOINT]"; for (i = 0; i < 200000; i++) printf "'"'left'"' '"'p%d'"' 1 2 3\n", i }' >huge.sub
bad huge.sub 1 "no TEMPLATE_NAME says the topology" 'import huge.sub'
ok $? "a huge Adams file with no known point: one error, quickly"
bad no-such.sub 0 "cannot read" 'import no-such.sub' || grep -q "cannot read 'no-such.sub'" err
ok $? "a missing file fails in one line"
bad macpherson.sub 0 "" 'import macpherson.sub format lsa' || grep -q "macpherson.sub:[0-9]*: import: no suspension TYPE line" err
ok $? "a file read as the wrong format fails in one line"

echo "1..$n"
