#!/bin/sh
# tests/plot.sh - plot, replot and term through gnuplot, as TAP.
#
# With a real gnuplot ($GNUPLOT, from configure; the checks that need it
# are skipped when it is empty): a PNG (signature bytes, size from its
# IHDR, > 2 KB) and an SVG (<?xml or <svg ... </svg>) for every
# characteristic of the CSV header against wheel travel; the dumb picture's
# title, axis labels, tic numbers and size (COLUMNS/LINES, and 79x24 with
# neither and no terminal); the data gnuplot is sent (recorded by a
# wrapper that tees its input) agree with `sweep` and, for the steering
# references, with the Ackermann and parallel formulas worked here in awk;
# overlays and fixed values give one dataset each; replot follows the
# design and the terminal; gnuplot's own error (a file it cannot write) is
# one line; names and titles with quotes, backquotes, system(), macros, a
# leading | or ~ and newlines run nothing and are written literally.
# Without gnuplot: a missing gnuplot, one that exits at once and one that
# hangs (HARDPOINT_GNUPLOT_TIMEOUT=1) each give one clear line and exit
# status 1, later commands still run with -k, a dead gnuplot is restarted
# by the next plot, the hung one is killed, and no file is left in TMPDIR.
#
# Environment (Makefile.am): HARDPOINT, GNUPLOT (path or empty), srcdir.

: "${HARDPOINT:?HARDPOINT must name the program}"
. "${srcdir:-.}/tests/tap.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/plot-test.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' HUP INT TERM
mkdir "$tmp/tmpdir" "$tmp/work"
TMPDIR=$tmp/tmpdir
export TMPDIR
unset HARDPOINT_GNUPLOT HARDPOINT_GNUPLOT_TIMEOUT COLUMNS LINES
cd "$tmp/work" || exit 1

t() { "$@" >/dev/null 2>&1; echo $?; } # the status of a test, for ok
first() { head -c "${2:-200}" "$1" | tr '\n' ' '; } # a file's start, on one line
# Two lists of "x y" pairs agree to 1e-4 in order.
same_pairs() {
	printf '%s\n--\n%s\n' "$1" "$2" | awk 'NF == 0 { next } $0 == "--" { half = 1; next }
		!half { x[++n] = $1; y[n] = $2; next }
		{ m++; d = $2 - y[m]; if (m > n || $1 != x[m] || d > 1e-4 || d < -1e-4) bad = 1 }
		END { exit bad || m != n || n == 0 }'
}

hp() { "$HARDPOINT" -q "$@" </dev/null; }
lines() { wc -l < "$1" | tr -d ' '; }

# ---- without gnuplot: missing, exiting, hanging ---------------------------

rc=0; HARDPOINT_GNUPLOT=$tmp/no-such-gnuplot hp -k -c 'plot camber' -c 'echo after' >out 2>err || rc=$?
ok "$([ $rc -eq 1 ]; echo $?)" "missing HARDPOINT_GNUPLOT: exit status 1 (got $rc)"
ok "$([ "$(lines err)" -eq 1 ] && grep -q "plot: gnuplot not found: HARDPOINT_GNUPLOT is '$tmp/no-such-gnuplot'" err; echo $?)" \
	"missing HARDPOINT_GNUPLOT: one line naming it ($(first err))"
ok "$(t grep -qx after out)" "missing HARDPOINT_GNUPLOT: the next command still runs with -k"

rc=0; PATH=$tmp/empty-path hp -c 'plot camber' >out 2>err || rc=$?
ok "$([ $rc -eq 1 ] && [ "$(lines err)" -eq 1 ] && grep -q 'install the Debian package gnuplot-nox' err; echo $?)" \
	"no gnuplot in PATH: one line telling the package ($(first err))"

printf '#!/bin/sh\nexit 0\n' > "$tmp/gp-exit"
chmod +x "$tmp/gp-exit"
rc=0; HARDPOINT_GNUPLOT=$tmp/gp-exit hp -k -c 'echo before' -c 'plot camber' -c 'echo after' \
	-c 'term png x.png' -c 'plot toe' -c 'echo last' >out 2>err || rc=$?
ok "$([ $rc -eq 1 ]; echo $?)" "gnuplot exiting at once: exit status 1 (got $rc)"
ok "$([ "$(lines err)" -eq 2 ] && grep -q '^-c:2: plot: gnuplot exited with status 0 before finishing the plot' err &&
	grep -q '^-c:5: plot: gnuplot exited with status 0 before finishing the plot' err; echo $?)" \
	"gnuplot exiting at once: one line per plot, located at its -c (2nd and 5th) ($(first err 300))"
ok "$([ "$(cat out)" = "$(printf 'before\nafter\nlast')" ]; echo $?)" \
	"gnuplot exiting at once: every other command runs with -k"
rc=0; HARDPOINT_GNUPLOT=$tmp/gp-exit hp -c 'plot camber' -c 'echo after' >out 2>err || rc=$?
ok "$([ $rc -eq 1 ] && [ ! -s out ]; echo $?)" "without -k, batch mode stops at the failed plot"

cat > "$tmp/gp-hang" <<EOF
#!/bin/sh
echo \$\$ > "$tmp/hang.pid"
exec sleep 100
EOF
chmod +x "$tmp/gp-hang"
start=$(date +%s)
rc=0; HARDPOINT_GNUPLOT_TIMEOUT=1 HARDPOINT_GNUPLOT=$tmp/gp-hang hp -k -c 'plot camber' -c 'echo after' >out 2>err || rc=$?
took=$(( $(date +%s) - start ))
ok "$([ $rc -eq 1 ] && [ "$took" -le 4 ]; echo $?)" "a hanging gnuplot: status 1 within the timeout (1 s; took ${took} s)"
ok "$([ "$(lines err)" -eq 1 ] && grep -q 'plot: gnuplot did not finish within 1 s' err; echo $?)" \
	"a hanging gnuplot: one line about the timeout ($(first err))"
ok "$(t grep -qx after out)" "a hanging gnuplot: the next command still runs with -k"
pid=$(cat "$tmp/hang.pid" 2>/dev/null)
ok "$([ -n "$pid" ] && ! kill -0 "$pid" 2>/dev/null; echo $?)" "a hanging gnuplot is killed (pid ${pid:-none})"

rc=0; hp -c 'term png a' -c 'term' >out 2>err || rc=$?
ok "$([ $rc -eq 0 ] && [ "$(cat out)" = "term png a 900 600" ]; echo $?)" "term shows the terminal: $(cat out)"
rc=0; hp -c 'term svg "b c.svg" 640 480; term' >out 2>err || rc=$?
ok "$([ "$(cat out)" = "term svg b c.svg 640 480" ]; echo $?)" "term shows the size: $(cat out)"
rc=0; hp -c 'term dumb 100 30; term' >out 2>err || rc=$?
ok "$([ "$(cat out)" = "term dumb 100 30" ]; echo $?)" "term dumb W H: $(cat out)"
for bad in 'term png' 'term png a.png 10 10' 'term dumb 5 5' 'term jpeg a.jpg' 'replot' \
	'plot nothing' 'plot travel' 'plot camber vs inner' 'plot steering vs travel' \
	'plot camber at travel 10' 'plot camber -80 80 0' 'plot strut with preset suv' \
	'plot camber with preset nosuch' 'plot camber at rack 1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17' \
	'plot camber,toe,kpi' 'plot camber,camber' 'plot steering,toe' 'plot toe and' 'plot camber and nothing' \
	'plot steering relative' 'plot error and toe'; do
	rc=0; hp -c "$bad" >out 2>err || rc=$?
	ok "$([ $rc -eq 1 ] && [ "$(lines err)" -eq 1 ] && [ ! -s out ]; echo $?)" "'$bad' is one error line: $(first err 160)"
done

# ---- with gnuplot ----------------------------------------------------------

if [ -z "${GNUPLOT:-}" ] || [ ! -x "$GNUPLOT" ]; then
	skip "gnuplot not found (configure sets GNUPLOT)"
	echo "1..$n"
	exit 0
fi

# A gnuplot that fails once (during its first plot), then works.
cat > "$tmp/gp-once" <<EOF
#!/bin/sh
[ -e "$tmp/died" ] || { : > "$tmp/died"; exit 3; }
exec "$GNUPLOT"
EOF
chmod +x "$tmp/gp-once"
rc=0; HARDPOINT_GNUPLOT=$tmp/gp-once hp -k -c 'term dumb 79 24' -c 'plot camber' -c 'plot camber' >out 2>err || rc=$?
ok "$([ $rc -eq 1 ] && grep -q 'gnuplot exited with status 3' err && grep -q 'camber vs wheel travel' out; echo $?)" \
	"a gnuplot that died is restarted by the next plot"

# Every characteristic against travel, as PNG and SVG: on the default
# (MacPherson) design those it defines, on the suv the wishbone-only ones.
defined() { # names of the CSV columns the design pose of preset $1 fills
	hp -c "preset $1; sweep travel 0 0 1; export csv -" | ${AWK:-awk} -F, '
		/^travel_mm,/ { for (i = 3; i < NF; i++) col[i] = $i; row = NR + 1; next }
		NR == row { for (i = 3; i < NF; i++) if ($i != "") print col[i] }' |
	sed -e 's/_mm$//' -e 's/_deg$//' -e 's/_pct$//' -e 's/^arm_rc_height$/arm_rc/'
}
names=$(defined peugeot405)
wishbone=$(defined suv | grep '^arm_')
ok "$([ "$(echo "$names" | wc -l)" -ge 15 ] && [ -n "$wishbone" ]; echo $?)" "the characteristics: $(echo $names) and $(echo $wishbone)"
: > cmds
for c in $names; do
	printf 'term png %s.png\nplot %s\nterm svg %s.svg\nreplot\n' "$c" "$c" "$c" >> cmds
done
echo 'preset suv' >> cmds
for c in $wishbone; do
	printf 'term png %s.png\nplot %s\nterm svg %s.svg\nreplot\n' "$c" "$c" "$c" >> cmds
done
names="$names $wishbone"
rc=0; hp -f cmds >out 2>err || rc=$?
ok "$([ $rc -eq 0 ] && [ ! -s err ] && [ -s out ] && ! grep -qv '^plot: wrote [a-z_]*\.\(png\|svg\)$' out; echo $?)" "every characteristic plots, saying only which file it wrote ($(first err))"
for c in $names; do
	sig=$(od -An -tx1 -N8 "$c.png" 2>/dev/null | tr -d ' \n')
	size=$(wc -c < "$c.png" 2>/dev/null || echo 0)
	wh=$(od -An -tu1 -j16 -N8 "$c.png" 2>/dev/null | awk '{ print $3 * 256 + $4, $7 * 256 + $8 }')
	ok "$([ "$sig" = 89504e470d0a1a0a ] && [ "$size" -gt 2048 ] && [ "$wh" = "900 600" ]; echo $?)" \
		"$c.png is a 900x600 PNG of $size bytes"
	ok "$( (head -c 5 "$c.svg" | grep -q -e '^<?xml' -e '^<svg') && grep -q '</svg>' "$c.svg"; echo $?)" \
		"$c.svg is an SVG"
done
rc=0; hp -c 'term png small.png 640 480; plot camber' >out 2>err || rc=$?
wh=$(od -An -tu1 -j16 -N8 small.png 2>/dev/null | awk '{ print $3 * 256 + $4, $7 * 256 + $8 }')
ok "$([ "$wh" = "640 480" ]; echo $?)" "term png FILE 640 480 gives a 640x480 image ($wh)"

# The dumb picture.
rc=0; hp -c 'term dumb 79 24; plot camber' >dumb 2>err || rc=$?
ok "$([ $rc -eq 0 ] && [ ! -s err ]; echo $?)" "plot on the dumb terminal"
ok "$(t grep -q 'camber vs wheel travel at rack 0 mm: peugeot405' dumb)" "dumb: the title names the plot and the design"
ok "$(t grep -q 'wheel travel \[mm\], + bump' dumb)" "dumb: the x label with its unit"
ok "$(t grep -q 'camber angle \[deg\]' dumb)" "dumb: the y label in words with its unit"
ok "$(t grep -qE '^ *-80 +-60 +-40 +-20 +0 +20 +40 +60 +80 *$' dumb)" "dumb: the x tics of the travel range"
ok "$(t grep -qE '^ *-?[0-9.]+ [+|]-' dumb)" "dumb: y tic numbers on the axis"
ok "$(t grep -q 'peugeot405 \*\*\*' dumb)" "dumb: the legend"
w=$(awk '{ if (length > m) m = length } END { print m }' dumb)
ok "$([ "$(lines dumb)" -le 24 ] && [ "$w" -eq 79 ]; echo $?)" "dumb 79 24: $(lines dumb) lines of up to $w columns"
rc=0; COLUMNS=101 LINES=41 hp -c 'plot toe' >dumb2 2>err || rc=$?
w=$(awk '{ if (length > m) m = length } END { print m }' dumb2)
ok "$([ "$(lines dumb2)" -le 40 ] && [ "$(lines dumb2)" -ge 35 ] && [ "$w" -eq 100 ]; echo $?)" \
	"dumb sized by COLUMNS=101 LINES=41: $(lines dumb2) lines, $w columns"
rc=0; hp -c 'plot toe' >dumb3 2>err || rc=$?
w=$(awk '{ if (length > m) m = length } END { print m }' dumb3)
ok "$([ "$(lines dumb3)" -le 24 ] && [ "$w" -eq 79 ]; echo $?)" "dumb without a window: 79x24 ($(lines dumb3) lines, $w columns)"

# The data gnuplot gets, recorded on its way in.
cat > "$tmp/gp-record" <<EOF
#!/bin/sh
tee -a "$tmp/script.log" | "$GNUPLOT"
EOF
chmod +x "$tmp/gp-record"
rec() { rm -f "$tmp/script.log"; HARDPOINT_GNUPLOT=$tmp/gp-record hp -c "$1" >/dev/null 2>rec.err; }
# datasets K of the last datablock: "index x y" lines (index from 0).
datasets() {
	awk '/^\$HP << EOD$/ { on = 1; i = 0; b = 0; next } /^EOD$/ { on = 0 }
	     on && /^$/ { b++; next }
	     on { if (b >= 2) i++; b = 0; print i, $1, $2 }' "$tmp/script.log"
}
rec 'plot camber at rack -40,0,40'
datasets > ds
ok "$([ "$(awk '{ print $1 }' ds | uniq -c | awk '{ print $1 }' | tr '\n' ' ')" = "81 81 81 " ]; echo $?)" \
	"at rack -40,0,40: three datasets of 81 points (-80..80 by 2)"
want=$(hp -c 'sweep travel -80 80 40 rack 40' | awk '$1 ~ /^-?[0-9.]+$/ && NF > 3 { print $1, $3 }')
got=$(awk '$1 == 2 && ($2 + 0) % 40 == 0 { printf "%.2f %.4f\n", $2, $3 }' ds)
ok "$(t same_pairs "$want" "$got")" "the rack 40 curve is the sweep's camber at rack 40 ($(echo $got))"
rec 'plot camber with preset sports'
datasets > ds
want=$(hp -c 'preset sports; sweep travel -80 80 80' | awk '$1 ~ /^-?[0-9.]+$/ && NF > 3 { print $1, $3 }')
got=$(awk '$1 == 1 && ($2 + 0) % 80 == 0 { printf "%.2f %.4f\n", $2, $3 }' ds)
ok "$(t same_pairs "$want" "$got")" "with preset sports: its curve is the sports design's ($(echo $got))"
ok "$(t grep -q "title 'sports'" "$tmp/script.log")" "with preset sports: the legend names it"
rec 'plot steering'
datasets > ds
ok "$([ "$(awk '{ print $1 }' ds | uniq | wc -l)" -eq 4 ]; echo $?)" "steering: the design, the target and two references"
ok "$(grep -q "title 'target: Ackermann'" "$tmp/script.log" && grep -q "title 'anti-Ackermann'" "$tmp/script.log" &&
	grep -q "title 'parallel'" "$tmp/script.log"; echo $?)" "steering: target, anti-Ackermann and parallel in the legend"
# Ackermann: cot(do) - cot(di) = w / l (track 1714.5, wheelbase 2500); parallel: do = di.
bad=$(awk '$1 == 1 && $2 > 1 { d = atan2(1, 0) / 90; e = cos($3*d)/sin($3*d) - cos($2*d)/sin($2*d) - 1714.5/2500;
	if (e > 1e-6 || e < -1e-6) k++ } $1 == 3 && $2 != $3 { k++ } END { print k + 0 }' ds)
ok "$([ "$bad" -eq 0 ]; echo $?)" "steering: the Ackermann and parallel references follow their formulas ($bad off)"
ok "$(awk '$1 == 0 { if ($3 > m) m = $3; if ($2 < p) q++; p = $2 } END { exit !(m > 20 && q == 0) }' ds; echo $?)" \
	"steering: the design's curve is sorted by inner angle and reaches beyond 20 deg"

rec 'plot toe points title "Bump steer, 405"'
ok "$(grep -q "with linespoints" "$tmp/script.log" && grep -q "^set title 'Bump steer, 405'" "$tmp/script.log"; echo $?)" \
	"points marks the points; title replaces the title"

# Plots for a report (issue 17 item 7).
# csv COLUMN [COMMANDS]: "travel value" of a sweep's CSV, full precision.
csvcol() {
	hp -c "$2" -c 'export csv -' 2>/dev/null | awk -F, -v c="$1" '/^travel_mm,/ { for (i = 1; i <= NF; i++) if ($i == c) k = i; next }
		k && /,/ { print $1, $k }'
}
mkdir -p sub/dir
hp -c 'preset sports; save sub/dir/my-design.hp' >/dev/null 2>&1
rec "load $PWD/sub/dir/my-design.hp; plot camber with $PWD/sub/dir/my-design.hp"
ok "$(grep '^set title' "$tmp/script.log" | grep -q "my-design.hp vs my-design.hp" &&
	! grep '^set title' "$tmp/script.log" | grep -q /; echo $?)" \
	"the title names a design file by its base name ($(grep '^set title' "$tmp/script.log" | head -c 120))"
ok "$(t grep -q "title 'my-design.hp'" "$tmp/script.log")" "the legend names a design file by its base name"
long="camber of the sports car design, compared over the whole wheel travel for a report that needs a long title"
rec "term png long.png; plot camber title \"$long\""
tl=$(grep '^set title' "$tmp/script.log")
pieces=$(printf "%s\n" "$tl" | sed "s/^set title //" | awk -F' [.] "\\\\n" [.] ' '{ for (i = 1; i <= NF; i++) print length($i) - 2 }')
joined=$(printf "%s\n" "$tl" | sed -e "s/^set title '//" -e "s/'\$//" -e "s/' [.] \"\\\\n\" [.] '/ /g")
ok "$([ "$(echo "$pieces" | wc -l)" -ge 3 ] && [ "$(echo "$pieces" | sort -n | tail -1)" -le 84 ] &&
	case "$joined" in "$long "*) true;; *) false;; esac; echo $?)" \
	"a long title wraps in a 900-pixel PNG: lines of $(echo $pieces) characters, the words kept"
rc=0; hp -c "term dumb 60 20; plot camber title \"$long\"" >dumb 2>err || rc=$?
w=$(awk '{ if (length > m) m = length } END { print m }' dumb)
ok "$([ $rc -eq 0 ] && [ "$w" -le 60 ] && grep -q '^ *camber of the sports' dumb && grep -q 'needs a long title *$' dumb; echo $?)" \
	"a long title wraps on the dumb terminal within its 60 columns ($w)"
rec 'preset sports; plot strut_ratio'
ok "$(t grep -q "^set label 1 'strut motion ratio \[-\]'" "$tmp/script.log")" "a dimensionless ratio is labelled [-]"

# relative: toe change at each rack position, against an independent sweep.
rec 'plot toe at rack -40,0,40 relative'
datasets > ds
ok "$([ "$(awk '$2 == 0 { if ($3 != 0) bad++ } END { print bad + 0 }' ds)" -eq 0 ] &&
	[ "$(awk '$2 == 0' ds | wc -l)" -eq 3 ]; echo $?)" "relative: every curve is 0 at travel 0"
for r in -40 40; do
	k=$( [ $r = -40 ] && echo 0 || echo 2 )
	want=$(csvcol toe_deg "sweep travel -80 80 20 rack $r" | awk '{ x[NR] = $1; y[NR] = $2; if ($1 == 0) z = $2 }
		END { for (i = 1; i <= NR; i++) printf "%g %.6f\n", x[i], y[i] - z }')
	got=$(awk -v k=$k '$1 == k && ($2 + 0) % 20 == 0 { printf "%g %.6f\n", $2, $3 }' ds)
	ok "$(t same_pairs "$want" "$got")" "relative at rack $r: the sweep's toe less its toe at travel 0 ($(echo $got | cut -c1-60))"
done
ok "$(grep -q "^set label 1 'toe angle change \[deg\]'" "$tmp/script.log" && grep -q "^set title 'toe change vs wheel travel" "$tmp/script.log"; echo $?)" \
	"relative: the title and label say toe change"

# The default steering plot reaches full lock, and marks it.
lock=$(hp -c 'preset suv; steer lock' | sed -n 's/.*: inner \([0-9.]*\), outer.*/\1/p' | head -1)
rec 'preset suv; plot steering'
datasets > ds
top=$(awk '$1 == 0 { if ($2 > m) m = $2 } END { printf "%.3f", m }' ds)
ok "$([ -n "$lock" ] && awk -v a="$top" -v b="$lock" 'BEGIN { d = a - b; exit !(d < 1e-3 && d > -1e-3) }'; echo $?)" \
	"SUV steering: the curve ends at full lock, inner $top deg (steer lock: $lock)"
ok "$(t grep -q "^set label 3 'full lock 30.2 deg'" "$tmp/script.log")" "SUV steering: full lock is marked"
rec 'preset suv; plot steering -20 20 1'
datasets > ds
top=$(awk '$1 == 0 { if ($2 > m) m = $2 } END { printf "%.1f", m }' ds)
ok "$(awk -v a="$top" 'BEGIN { exit !(a > 5 && a < 20) }'; echo $?)" "a given rack range is kept (inner up to $top deg)"

# Two quantities in one figure: camber on the left axis, toe on the right.
rec 'term svg two.svg; plot camber,toe'
datasets > ds
cp "$tmp/script.log" two.gp
ok "$([ "$(awk '{ print $1 }' ds | uniq | wc -l)" -eq 2 ] &&
	grep -q 'index 0 using 1:2 axes x1y1' two.gp && grep -q 'index 1 using 1:2 axes x1y2' two.gp &&
	grep -q "^set y2label 'toe angle \[deg\]'" two.gp && grep -q "^set ylabel 'camber angle \[deg\]'" two.gp &&
	grep -q '^set y2tics' two.gp; echo $?)" "camber,toe: camber on y1, toe on y2, both labelled"
for c in camber toe; do
	k=$( [ $c = camber ] && echo 0 || echo 1 )
	want=$(csvcol ${c}_deg "sweep travel -80 80 40" | awk '{ printf "%g %.6f\n", $1, $2 }')
	got=$(awk -v k=$k '$1 == k && ($2 + 0) % 40 == 0 { printf "%g %.6f\n", $2, $3 }' ds)
	ok "$(t same_pairs "$want" "$got")" "camber,toe: the $c curve is the sweep's $c"
done
# Two y axes: their zero lines at one height (0 at the same fraction of
# both ranges), and each range holding its curves.
awk '/^set y2?range/ { gsub(/[\[\]:]/, " ") } /^set yrange/ { a = $3; b = $4 } /^set y2range/ { c = $3; d = $4 }
	END { f = -a / (b - a); g = -c / (d - c); e = f - g; if (e < 0) e = -e
	      exit !(a <= 0 && b > 0 && c <= 0 && d > 0 && e < 1e-8) }' two.gp
ok $? "camber,toe: both axes' zero lines at the same height"
# Every plot of a characteristic says its sign convention: relative and
# roll plots too.
rec 'term svg rel.svg; plot toe at rack -20,0,20 relative; plot camber vs roll; plot toe vs roll relative'
[ "$(grep -c "^set title '.*\(+ toe-in\|+ top of the wheel outward\)" "$tmp/script.log")" -eq 3 ]
ok $? "relative and roll plots carry the sign convention of their quantity"
rec 'term svg two.svg; plot camber and toe'
ok "$(diff two.gp "$tmp/script.log" | grep -v HP-DONE | grep -q '^[<>]'; [ $? -ne 0 ]; echo $?)" "'camber and toe' is 'camber,toe' (the same script)"
rc=0; hp -c 'term png two.png; plot camber,toe with preset sports; term dumb 79 24; replot' >dumb 2>err || rc=$?
wh=$(od -An -tu1 -j16 -N8 two.png 2>/dev/null | awk '{ print $3 * 256 + $4, $7 * 256 + $8 }')
ok "$([ $rc -eq 0 ] && [ "$wh" = "900 600" ] && [ "$(wc -c < two.png)" -gt 2048 ] && grep -q 'toe angle \[deg\] *$' dumb &&
	grep -q 'toe (right axis), sports' dumb; echo $?)" "two quantities as PNG and as text, the right axis labelled ($(first err))"

# Overlays are not capped at four.
rec 'plot camber with preset sports with preset suv with preset family-step1 with preset family-step2 with preset sports-study with loaded'
datasets > ds
ok "$([ "$(awk '{ print $1 }' ds | uniq | wc -l)" -eq 7 ]; echo $?)" "six 'with' overlays: seven curves"

# replot follows the design and the terminal.
rc=0; hp -c 'term dumb 79 24; plot camber; move A 0 0 10; replot; term png re.png; replot' >out 2>err || rc=$?
ok "$([ $rc -eq 0 ] && [ "$(grep -c 'camber vs wheel travel' out)" -eq 2 ] &&
	[ "$(grep -c 'peugeot405 (modified)' out)" -ge 1 ] && [ -s re.png ]; echo $?)" \
	"replot draws the changed design, then into the new terminal"

# Body roll (plot Y vs roll): each wheel's curve is `sweep roll`'s column.
# rollcol COLUMN ARGS: "roll value" from sweep roll ARGS' CSV.
rollcol() {
	"$HARDPOINT" -q --csv -c "sweep roll $2" -c 'export csv -' 2>/dev/null </dev/null |
		awk -F, -v c="$1" '/^roll_deg,/ { for (i = 1; i <= NF; i++) if ($i == c) k = i; next }
			k && /,/ { printf "%g %.6f\n", $1, $k }'
}
rec 'plot camber vs roll -2 2 1'
datasets > ds
ok "$([ "$(awk '{ print $1 }' ds | uniq -c | awk '{ print $1 }' | tr '\n' ' ')" = "5 5 " ]; echo $?)" \
	"vs roll -2 2 1: two datasets (left and right wheel) of 5 points"
for w in left right; do
	k=$( [ $w = left ] && echo 0 || echo 1 )
	want=$(rollcol camber_${w}_deg '-2 2 1')
	got=$(awk -v k=$k '$1 == k { printf "%g %.6f\n", $2, $3 }' ds)
	ok "$(t same_pairs "$want" "$got")" "vs roll: the $w curve is sweep roll's camber to the ground ($(echo $got | cut -c1-60))"
done
ok "$(grep -q "^set title 'camber vs body roll at rack 0 mm: peugeot405" "$tmp/script.log" &&
	grep -q "title 'peugeot405, left wheel'" "$tmp/script.log" && grep -q "title 'peugeot405, right wheel'" "$tmp/script.log" &&
	grep -q 'body roll \[deg\], + right side down' "$tmp/script.log"; echo $?)" "vs roll: the title, the x label and a legend per wheel"
rec 'preset suv; plot rc_height vs roll -3 3 1.5'
datasets > ds
want=$("$HARDPOINT" -q --csv -c 'preset suv' -c 'sweep roll -3 3 1.5' -c 'export csv -' 2>/dev/null </dev/null |
	awk -F, '/^roll_deg,/ { for (i = 1; i <= NF; i++) if ($i == "rc_height_mm") k = i; next } k && /,/ { printf "%g %.6f\n", $1, $k }')
got=$(awk '{ printf "%g %.6f\n", $2, $3 }' ds)
ok "$([ "$(awk '{ print $1 }' ds | uniq | wc -l)" -eq 1 ] && same_pairs "$want" "$got"; echo $?)" \
	"vs roll: the roll centre is one curve, sweep roll's ($(echo $got | cut -c1-60))"
rec 'plot toe vs roll -2 2 1 at rack 10 relative'
datasets > ds
want=$(rollcol toe_right_deg '-2 2 1 rack 10' | awk '{ x[NR] = $1; y[NR] = $2; if ($1 == 0) z = $2 }
	END { for (i = 1; i <= NR; i++) printf "%g %.6f\n", x[i], y[i] - z }')
got=$(awk '$1 == 1 { printf "%g %.6f\n", $2, $3 }' ds)
ok "$(t same_pairs "$want" "$got")" "vs roll at rack 10 relative: the right wheel's roll steer from 0 deg ($(echo $got | cut -c1-60))"
rec 'set roll -1 1 0.5; plot camber vs roll'
datasets > ds
ok "$([ "$(awk '$1 == 0' ds | wc -l)" -eq 81 ] && [ "$(awk '$1 == 0 { print $2 }' ds | head -1)" = -1 ] &&
	[ "$(awk '$1 == 0 { print $2 }' ds | tail -1)" = 1 ]; echo $?)" "vs roll with no range: the roll setting, drawn with 81 points"
for bad in 'plot camber vs roll at travel 10|fixed rack values' 'plot camber vs roll -50 0 1|within -45 to 45' \
	'plot steering vs roll|inner' 'sweep roll 0 46 1|within -45 to 45' 'set roll 0 50 1|out of range'; do
	cmd=${bad%%|*} why=${bad#*|}
	rc=0; hp -c "$cmd" >out 2>err || rc=$?
	ok "$([ $rc -eq 1 ] && [ "$(lines err)" -eq 1 ] && grep -q "$why" err; echo $?)" "'$cmd': one line ($(first err))"
done

# A characteristic the design does not have: one line saying what it needs.
for bad in "plot spring_ratio|spring_ratio is not defined for peugeot405: it needs the spring's points S and S0" \
	"point L 520 600 250; plot arb_twist|arb_twist is not defined for peugeot405 (modified): it needs the anti-roll bar's L, L0 and K" \
	"preset suv; plot strut vs roll|strut is not defined for suv: it needs a MacPherson strut" \
	"plot arm_rc with preset suv|arm_rc_height is not defined for peugeot405: it needs a double wishbone"; do
	cmd=${bad%%|*} why=${bad#*|}
	rc=0; hp -c "$cmd" >out 2>err || rc=$?
	ok "$([ $rc -eq 1 ] && [ "$(lines err)" -eq 1 ] && grep -qF "$why" err; echo $?)" "'$cmd': one line ($(first err))"
done

# gnuplot's own error.
rc=0; hp -c 'term png /nonexistent/dir/x.png; plot camber' >out 2>err || rc=$?
ok "$([ $rc -eq 1 ] && [ "$(lines err)" -eq 1 ] &&
	grep -q "plot: gnuplot: cannot open file.*writing '/nonexistent/dir/x.png'" err; echo $?)" \
	"a file gnuplot cannot write: one line ($(first err))"

# Quoting: nothing typed reaches gnuplot as a command.
nl='
'
weird="q\`touch pwned-1\`'x system('touch pwned-2') @y \"z\" \\n.png"
rc=0; hp -c "term png \"q\`touch pwned-1\`'x system('touch pwned-2') @y \\\"z\\\" \\n.png\"; plot camber title \"t\`touch $tmp/work/pwned-3\`'u system(\\\"touch pwned-4\\\")${nl}!touch pwned-5${nl}print system('touch pwned-6')\"" >out 2>err || rc=$?
ok "$([ $rc -eq 0 ] && [ -s "$weird" ]; echo $?)" "a file name with quotes, backquotes and system( is written as named ($(first err))"
rc=0; hp -c "term png '|touch pwned-7'; plot camber; term png '~'; replot; term svg '\`touch pwned-8\`.svg'; replot" >out 2>err || rc=$?
ok "$([ $rc -eq 0 ] && [ -s '|touch pwned-7' ] && [ -s '~' ] && [ -s '`touch pwned-8`.svg' ]; echo $?)" \
	"names starting with | and ~ are files, not a pipe or home"
rc=0; hp -c "plot camber with file \"\`touch pwned-9\`.hp\"" >out 2>err || rc=$?
hp -c "set radius 300; save \"d'\`touch pwned-10\`.hp\"" >/dev/null 2>&1
rc=0; hp -c "plot camber with \"d'\`touch pwned-10\`.hp\"" >out 2>err || rc=$?
ok "$([ $rc -eq 0 ] && grep -q "d'\`touch pwned-10\`.hp" out; echo $?)" "a design file name in the legend is shown as it is"
rc=0; hp -c "term png \"a\`touch $tmp/pwned-abs-\$\$\`.png\"; plot camber" >out 2>err || rc=$?
ok "$([ $rc -eq 1 ] && [ "$(lines err)" -eq 1 ] && grep -q 'cannot open file' err && [ -z "$(ls "$tmp" | grep pwned)" ]; echo $?)" \
	"a name with \`touch $tmp/pwned-abs-\$\$\` is a (missing) directory, not a command ($(first err))"
ok "$([ -z "$(ls | grep -x 'pwned-[0-9]*')" ] && [ ! -e "$tmp/work/pwned-3" ]; echo $?)" \
	"no command hidden in a name or title ran ($(ls | grep -x 'pwned-[0-9]*' | tr '\n' ' '))"

ok "$([ -z "$(ls -A "$TMPDIR")" ]; echo $?)" "nothing is left in TMPDIR ($(ls -A "$TMPDIR" | head -5 | tr '\n' ' '))"
echo "1..$n"
