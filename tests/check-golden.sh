#!/bin/sh
# check-golden.sh - golden command-file tests (jq's layout), as TAP.
#
# Every tests/golden/NAME.hp runs as `hardpoint -f NAME.hp` in a scratch
# directory; it must exit 0 with nothing on stderr (or, where NAME.err
# exists, exactly the plausibility warnings it lists), and its standard output
# must match NAME.out token by token, numbers within 1e-6 (tests/numdiff.awk).
# The expected files were checked number by number against an independent
# model (tests/golden/verify.py, run by tests/verify.sh).  Besides, this script
# checks what needs no expected file: the comparator itself, no NaN or inf
# anywhere, the design-pose statics of every preset worked in closed form
# (awk, from the preset files), `show params` against what each preset
# sets, the preset list against presets/, the CSV header and shape, the
# sweep row counts, and that every setting reads back what was set.
#
# Environment (Makefile.am): HARDPOINT, srcdir.

: "${HARDPOINT:?HARDPOINT must name the program}" "${srcdir:?srcdir must name the source tree}"
. "${srcdir:-.}/tests/tap.sh"
gold=$srcdir/tests/golden
numdiff="${AWK:-awk} -f $srcdir/tests/numdiff.awk"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/golden.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT HUP INT TERM



# --- the comparator must be able to fail -----------------------------------
printf 'caster 2.6188 deg\nrow,1,2.5,ok\n' >"$tmp/e"
printf 'caster   2.61880 deg \nrow,1.0000000001,2.5,ok\n' >"$tmp/a"
$numdiff "$tmp/e" "$tmp/a" >/dev/null
ok $? "numdiff: formatting noise and 1e-10 differences pass"
printf 'caster 2.6189 deg\nrow,1,2.5,ok\n' >"$tmp/a"
! $numdiff "$tmp/e" "$tmp/a" >/dev/null
ok $? "numdiff: a change of 1e-4 fails"
printf 'caster 2.6188 rad\nrow,1,2.5,ok\n' >"$tmp/a"
! $numdiff "$tmp/e" "$tmp/a" >/dev/null
ok $? "numdiff: a changed word fails"
printf 'caster 2.6188 deg\n' >"$tmp/a"
! $numdiff "$tmp/e" "$tmp/a" >/dev/null
ok $? "numdiff: a missing line fails"
printf 'caster 2.6188 deg\nrow,1,2.5,ok\nmore\n' >"$tmp/a"
! $numdiff "$tmp/e" "$tmp/a" >/dev/null
ok $? "numdiff: an extra line fails"
printf 'caster 2.6188 deg\nrow,1,2.5,,ok\n' >"$tmp/a"
! $numdiff "$tmp/e" "$tmp/a" >/dev/null
ok $? "numdiff: an extra CSV field fails"

# --- the golden cases ------------------------------------------------------
mkdir "$tmp/run"
cp "$gold"/*.hp "$gold"/*.inc "$tmp/run/"
for hp in "$gold"/*.hp; do
	name=$(basename "$hp" .hp)
	(cd "$tmp/run" && "$HARDPOINT" -f "$name.hp" >"$name.stdout" 2>"$name.stderr")
	rc=$?
	if [ -f "$gold/$name.err" ]; then
		[ "$rc" -eq 0 ] && cmp -s "$gold/$name.err" "$tmp/run/$name.stderr"
		st=$?
		ok $st "$name: exit status 0 ($rc) and on stderr exactly the warnings of $name.err"
	else
		[ "$rc" -eq 0 ] && [ ! -s "$tmp/run/$name.stderr" ]
		st=$?
		ok $st "$name: exit status 0 ($rc) and nothing on stderr"
	fi
	[ $st -eq 0 ] || diag "$tmp/run/$name.stderr"
	$numdiff "$gold/$name.out" "$tmp/run/$name.stdout" >"$tmp/diff"
	st=$?
	ok $st "$name: output matches $name.out"
	[ $st -eq 0 ] || diag "$tmp/diff"
done

cat "$tmp/run"/*.stdout "$tmp/run"/*.stderr >"$tmp/all"
! grep -i nan "$tmp/all" >"$tmp/bad"
ok $? "no NaN in any output of the golden runs"
diag "$tmp/bad"
! grep -iwE 'inf|infinity' "$tmp/all" >"$tmp/bad"
ok $? "no inf in any output of the golden runs"
diag "$tmp/bad"

# At the design pose (travel 0, rack 0) every table row is the design itself.
${AWK:-awk} '$1 == "0.00" && $2 == "0.00" && $NF == "ok" {
	rows++
	for (i = 3; i <= 6; i++) if ($i + 0 != 0) { print; bad++ }
} END { if (!rows) { print "no design rows"; exit 1 } exit bad > 0 }' "$tmp/all" >"$tmp/bad"
ok $? "every design-pose table row has camber, toe, steer and track change 0"
diag "$tmp/bad"

# --- statics in closed form, from the preset files -----------------------
# Design pose, no static camber/toe: spin axis = outward, patch T = P - R z,
# steering axis k from A to C0 (MacPherson) or C (wishbone, and a five-link
# whose links pair at A and C); caster and KPI are its side- and front-view
# angles, scrub and trail the ground offsets of T from where the axis meets
# z = T.z, across and along the wheel.  A swing arm has no steering axis.
hand='
$1 == "type" { kind = $2 }
$1 == "set" && $2 == "forward" { fwd = ($3 == "+x") ? 1 : -1 }
$1 == "set" && $2 == "outward" { out = ($3 == "+y") ? 1 : -1 }
$1 == "set" && $2 == "radius" { R = $3 }
$1 == "point" { X[$2] = $3; Y[$2] = $4; Z[$2] = $5 }
function d(a, b) { return sqrt((X[a]-X[b])^2 + (Y[a]-Y[b])^2 + (Z[a]-Z[b])^2) }
END {
	if (kind == "semitrailing" || kind == "trailing") {
		printf "patchz %.9f\n", Z["P"] - R
		for (v = 0; v < 4; v++) printf "zero%d 0\n", v
		exit
	}
	q = kind == "macpherson" ? "C0" : "C"
	kx = X[q] - X["A"]; ky = Y[q] - Y["A"]; kz = Z[q] - Z["A"]
	pi = atan2(0, -1)
	printf "caster %.9f\n", atan2(-fwd * kx, kz) * 180 / pi
	printf "kpi %.9f\n", atan2(-out * ky, kz) * 180 / pi
	tz = Z["P"] - R
	t = (tz - Z["A"]) / kz
	dx = X["P"] - (X["A"] + t * kx); dy = Y["P"] - (Y["A"] + t * ky)
	printf "scrub %.9f\n", out * dy
	printf "trail %.9f\n", -fwd * dx
	if (kind == "macpherson") printf "strut %.9f\n", d("C0", "C")
	a2 = ("A2" in X) ? "A2" : "A"
	printf "tie %.9f\nAD %.9f\nAE %.9f\npatchz %.9f\n", d("B", "B0"), d("A", "D"), d(a2, "E"), tz
	for (v = 0; v < 4; v++) printf "zero%d 0\n", v
}'
got='
/^  (camber|toe|steer|track|caster|kpi|scrub|trail|strut) / {
	if ($1 ~ /camber|toe|steer|^track/) { print "zero" nz++, $2 } else print $1, $2 }
/tie-rod length/ { print "tie", $3 }
/lower arm A-D, A-E/ { v = $5; sub(",", "", v); print "AD", v; print "AE", $6 }
/^  links / { for (i = 2; i < NF; i += 2) { v = $(i + 1); sub(",", "", v)
	if ($i == "D-A") print "AD", v; if ($i == "E-A2") print "AE", v; if ($i == "B0-B") print "tie", v } }
/^  contact patch/ { v = $5; sub("\\)", "", v); print "patchz", v }'
# name value (printed with its decimals) vs name value (exact): within half
# a unit of the last printed digit.
near='
FILENAME == ARGV[1] { want[$1] = $2; next }
{
	dec = index($2, ".") ? length($2) - index($2, ".") : 0
	tol = 0.5 * 10 ^ -dec + 1e-9
	e = $2 - want[$1]; if (e < 0) e = -e
	if (!($1 in want) || e > tol) { print "printed", $1, $2, "hand", want[$1]; bad++ }
	seen[$1] = 1
}
END { for (k in want) if (!(k in seen)) { print "not printed:", k; bad++ } exit bad > 0 }'
# A preset may start from another ('preset peugeot405'): read that first.
expand() {
	while IFS= read -r line; do
		case $line in
		"preset "*) expand <"$srcdir/presets/${line#preset }.hp" ;;
		*) printf '%s\n' "$line" ;;
		esac
	done
}
for f in "$srcdir"/presets/*.hp; do
	p=$(basename "$f" .hp)
	expand <"$f" >"$tmp/preset.hp"
	${AWK:-awk} "$hand" "$tmp/preset.hp" >"$tmp/hand"
	"$HARDPOINT" -c "preset $p; show statics" | ${AWK:-awk} "$got" >"$tmp/got"
	${AWK:-awk} "$near" "$tmp/hand" "$tmp/got" >"$tmp/bad"
	ok $? "$p: statics agree with the closed-form hand computation"
	diag "$tmp/bad"
done

# --- show params shows what each preset sets --------------------------------
for f in "$srcdir"/presets/*.hp; do
	p=$(basename "$f" .hp)
	"$HARDPOINT" -c "preset $p; show params" >"$tmp/params"
	expand <"$f" >"$tmp/preset.hp"
	# the line of NAME must go on with the value the preset set, then a blank
	${AWK:-awk} 'FILENAME == ARGV[1] { if ($1 == "set") { v = $3; for (i = 4; i <= NF; i++) v = v " " $i; want[$2] = v } next }
	{ v = $0; sub(/^ +[^ ]+ +/, "", v); got[$1] = v }
	END { for (k in want) if (index(got[k] " ", want[k] " ") != 1) { print k, "shown:", got[k], "| preset sets:", want[k]; bad++ } exit bad > 0 }' \
		"$tmp/preset.hp" "$tmp/params" >"$tmp/bad"
	ok $? "$p: show params shows every value presets/$p.hp sets"
	diag "$tmp/bad"
done

# --- the preset list is presets/ ---------------------------------------------
"$HARDPOINT" -c preset >"$tmp/list"
st=0
for f in "$srcdir"/presets/*.hp; do
	p=$(basename "$f" .hp)
	summary=$(sed -n '1s/^# *//p' "$f")
	grep -qxF "  $(printf '%-18s' "$p") $summary" "$tmp/list" || { echo "# missing: $p $summary"; st=1; }
done
[ "$(wc -l <"$tmp/list")" -eq "$(ls "$srcdir"/presets/*.hp | wc -l)" ] || st=1
ok $st "preset lists every presets/*.hp with its first comment line, and nothing else"

# --- CSV and sweep shapes ------------------------------------------------------
cols='travel_mm,rack_mm,camber_deg,toe_deg,steer_deg,track_mm,caster_deg,kpi_deg,scrub_mm,trail_mm,hub_trail_mm,kp_offset_mm,normal_trail_mm,wc_x_mm,wc_y_mm,wc_z_mm,strut_mm,strut_ratio,wheelbase_mm,arm_deg,fvic_y_mm,fvic_z_mm,fvsa_mm,svic_x_mm,svic_z_mm,svsa_mm,rc_height_mm,rc_lateral_mm,anti_dive_pct,anti_lift_pct,arm_fvic_y_mm,arm_fvic_z_mm,arm_rc_height_mm,arb_dz_mm,arb_dz_ratio,arb_twist_eq_deg,arb_twist_deg,arb_dtwist_deg_per_mm,arb_link_deg,spring_mm,spring_ratio,wheel_rate_n_per_mm,status'
(cd "$tmp" && "$HARDPOINT" -c 'sweep travel -80 80 20; export csv sweep.csv' >/dev/null)
[ "$(sed -n 1p "$tmp/sweep.csv")" = "$cols" ]
ok $? "CSV header is exactly $cols"
${AWK:-awk} -F, 'NR == 1 { n = NF; next } NF != n || $NF != "ok" { bad++ } END { exit bad > 0 || NR != 10 }' "$tmp/sweep.csv"
ok $? "CSV: sweep travel -80 80 20 gives 9 rows, each with every column"
${AWK:-awk} -F, 'NR > 1 { if ($1 != -80 + 20 * (NR - 2) || $2 != 0) bad++ } END { exit bad > 0 }' "$tmp/sweep.csv"
ok $? "CSV: the travel column runs -80, -60, ... 80 at rack 0"
"$HARDPOINT" -c 'sweep travel -80 80 20' | ${AWK:-awk} 'NR > 2 && $NF == "ok"' | wc -l >"$tmp/count"
[ "$(cat "$tmp/count")" -eq 9 ]
ok $? "sweep travel -80 80 20 prints 9 rows"
"$HARDPOINT" -c 'sweep rack -60 60 10' | ${AWK:-awk} 'NR > 2 && $NF == "ok"' | wc -l >"$tmp/count"
[ "$(cat "$tmp/count")" -eq 13 ]
ok $? "sweep rack -60 60 10 prints 13 rows"
(cd "$tmp" && "$HARDPOINT" -c 'sweep grid -20 20 10 -10 10 10; export csv grid.csv' >/dev/null)
[ "$(sed 1d "$tmp/grid.csv" | wc -l)" -eq 15 ] && [ "$(sed 1d "$tmp/grid.csv" | cut -d, -f1,2 | sort -u | wc -l)" -eq 15 ]
ok $? "grid -20 20 10 x -10 10 10 exports 5 x 3 = 15 distinct poses"

# --- every setting reads back what was set ------------------------------------
# The names come from show params, the values from `set NAME`; setting the
# value it has must give it back, in `show NAME` and in `set NAME`.
"$HARDPOINT" -c 'show params' | ${AWK:-awk} '{ print $1 }' >"$tmp/names"
st=0
while IFS= read -r name; do
	line=$("$HARDPOINT" -c "set $name" </dev/null 2>&1)
	value=${line#"$name "}
	out=$("$HARDPOINT" -c "set $name $value; show $name; set $name" </dev/null 2>&1)
	want=$(printf '%s\n%s' "$line" "$line")
	[ "$line" != "$value" ] && [ "$out" = "$want" ] || { echo "# set $name $value -> $out"; st=1; }
done <"$tmp/names"
[ "$(wc -l <"$tmp/names")" -ge 13 ] || st=1
ok $st "every setting of show params reads back with show and set after set"

echo "1..$n"
