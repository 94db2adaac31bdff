#!/bin/sh
# tests/geometry.sh - plot geometry through the program and gnuplot, TAP.
#
# Without gnuplot: every wrong request is one error line and no output.
# With it ($GNUPLOT): every view of both topologies is a PNG; the data
# gnuplot is sent (recorded by a wrapper that tees its input) are the
# points `solve` prints at that pose, in each view's two coordinates (to
# solve's four decimals; tests/unit/test-view checks every datum to 1e-9
# mm); gnuplot itself measures the scales of a 2-D view equal (its plot
# area in terminal units per mm, across and up, from GPVAL_TERM_* and
# GPVAL_*_MIN/MAX); an animated GIF has a frame per pose and the
# frame-delay setting's delay (its blocks walked here); a still over a
# sweep is one frame; PDF and sixel come out as such; overlays, labels off
# and replot.
#
# Environment (Makefile.am): HARDPOINT, GNUPLOT (path or empty), srcdir.

: "${HARDPOINT:?HARDPOINT must name the program}"
. "${srcdir:-.}/tests/tap.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/geometry-test.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' HUP INT TERM
unset HARDPOINT_GNUPLOT HARDPOINT_GNUPLOT_TIMEOUT COLUMNS LINES
cd "$tmp" || exit 1

hp() { "$HARDPOINT" -q "$@" </dev/null; }
lines() { wc -l < "$1" | tr -d ' '; }
first() { head -c "${2:-200}" "$1" | tr '\n' ' '; }

# ---- wrong requests: one line each --------------------------------------

for bad in 'plot geometry sideways|unknown word' 'plot geometry at|expected .at TRAVEL' \
	'plot geometry at x|expected .at TRAVEL' 'plot geometry at 2000|within -1000 to 1000' \
	'plot geometry over|expected .over' 'plot geometry over pitch 0 1 1|over' \
	'plot geometry over travel 0 10|FROM TO STEP' 'plot geometry over travel 0 0 1|2 to 101 poses' \
	'plot geometry over travel -80 80 0.5|2 to 101 poses' 'plot geometry over roll -50 50 10|within -45 to 45' \
	'plot geometry over travel 0 10 5 over rack 0 10 5|only one' \
	'plot geometry top constructions|front view' 'plot geometry 3d constructions|front view' \
	'plot geometry labels|labels on' 'plot geometry labels maybe|labels' \
	'plot geometry with preset nosuch|unknown preset' 'plot geometry with|expected' \
	'plot geometry title|title' 'plot geometry at 400|cannot be solved at travel 400 mm' \
	'plot geometry,camber|a plot of its own' 'term pdf|usage: term png|svg|pdf FILE' \
	'term gif|usage: term gif FILE' 'term gif a.gif 10 10 animate|W' 'term sixel x.png|usage: term dumb|sixel'; do
	cmd=${bad%%|*} why=${bad#*|}
	rc=0; hp -c "$cmd" >out 2>err || rc=$?
	ok "$([ $rc -eq 1 ] && [ "$(lines err)" -eq 1 ] && [ ! -s out ] && grep -q -- "$why" err; echo $?)" \
		"'$cmd' is one error line: $(first err 140)"
done
rc=0; hp -c 'term gif a.gif 640 480 animate; term; term pdf b.pdf; term; term sixel 300 200; term' >out 2>err || rc=$?
ok "$([ $rc -eq 0 ] && [ "$(cat out)" = "$(printf 'term gif a.gif 640 480 animate\nterm pdf b.pdf 900 600\nterm sixel 300 200')" ]; echo $?)" \
	"term gif FILE W H animate, term pdf FILE, term sixel W H: term shows them ($(first out))"

if [ -z "${GNUPLOT:-}" ] || [ ! -x "$GNUPLOT" ]; then
	skip "gnuplot not found (configure sets GNUPLOT)"
	echo "1..$n"
	exit 0
fi

# ---- every view of both topologies, as PNG --------------------------------

for preset in peugeot405 suv; do
	for view in front side top 3d; do
		rc=0; hp -c "preset $preset; term png $preset-$view.png; plot geometry $view both constructions" \
			>out 2>err || rc=$?
		[ $view = top ] || [ $view = 3d ] && { rc=0; hp -c "preset $preset; term png $preset-$view.png; plot geometry $view both" >out 2>err || rc=$?; }
		sig=$(od -An -tx1 -N8 "$preset-$view.png" 2>/dev/null | tr -d ' \n')
		wh=$(od -An -tu1 -j16 -N8 "$preset-$view.png" 2>/dev/null | awk '{ print $3 * 256 + $4, $7 * 256 + $8 }')
		ok "$([ $rc -eq 0 ] && [ ! -s err ] && [ "$sig" = 89504e470d0a1a0a ] && [ "$wh" = "900 600" ] &&
			[ "$(wc -c < "$preset-$view.png")" -gt 10000 ]; echo $?)" "$preset $view view: a 900x600 PNG ($(first err))"
	done
done

# ---- the data gnuplot is sent are solve's points -------------------------

cat > "$tmp/gp-record" <<EOF
#!/bin/sh
tee -a "$tmp/script.log" | "$GNUPLOT"
EOF
chmod +x "$tmp/gp-record"
rec() { rm -f "$tmp/script.log"; HARDPOINT_GNUPLOT=$tmp/gp-record hp -c "$1" >rec.out 2>rec.err; }
# The datablock's rows tagged s0w0p0:NAME as "NAME c1 c2 [c3]": a point,
# or a segment's ends.
drawn() {
	awk -v dims="$1" '/^\$HP << EOD$/ { on = 1; next } /^EOD$/ { on = 0 } on && !/^#/ && NF {
		k = 0; while (k < NF && $(k + 1) ~ /^-?[0-9.e+-]+$/) k++
		seg = (k == 2 * dims + 1)
		for (e = 0; e <= seg; e++) {
			tag = $(k + 1 + e); if (!seg) tag = $(k + 1)
			if (tag !~ /^s0w0p0:[A-Z][0-9]?$/) continue
			sub(/^s0w0p0:/, "", tag); line = tag
			for (i = 1; i <= dims; i++) line = line " " $(e * dims + i)
			print line
		} }' "$tmp/script.log" | sort -u
}
# solve's moved points: "NAME x y z".
solved() { hp -c "$1" | awk '/^moved points/ { on = 1; next } on && NF == 4 && $1 != "patch" { print $1, $2, $3, $4 }'; }
for preset in peugeot405 suv; do
	pose="at 20 10"
	want=$(solved "preset $preset; solve 20 10")
	for view in front side top 3d; do
		case $view in front) cols='$3, $4';; side) cols='$2, $4';; top) cols='$2, $3';; 3d) cols='$2, $3, $4';; esac
		dims=2; [ $view = 3d ] && dims=3
		rec "preset $preset; term png v.png; plot geometry $view $pose"
		got=$(drawn $dims)
		bad=$(printf '%s\n--\n%s\n' "$(echo "$want" | awk "{ print \$1, $cols }")" "$got" | awk '
			$0 == "--" { half = 1; next }
			!half { n++; for (i = 2; i <= NF; i++) w[$1, i] = $i; names[$1] = NF; next }
			($1 in names) { m++; for (i = 2; i <= NF; i++) { d = $i - w[$1, i]; if (d > 6e-5 || d < -6e-5) bad++ } }
			END { if (m != n) bad += 100; print bad + 0 }')
		ok "$([ "$bad" -eq 0 ]; echo $?)" "$preset $view $pose: the moved points drawn are solve's ($(echo "$got" | wc -l) points, $(echo $want | cut -c1-50)...)"
	done
done

# ---- equal scales, measured by gnuplot -----------------------------------

for preset in peugeot405 suv; do
	for view in front side top; do
		rec "preset $preset; term png s.png 1000 500; plot geometry $view both"
		{ cat "$tmp/script.log"; echo "set print '-'"
		  echo 'print (GPVAL_TERM_XMAX - GPVAL_TERM_XMIN) / abs(GPVAL_X_MAX - GPVAL_X_MIN), (GPVAL_TERM_YMAX - GPVAL_TERM_YMIN) / abs(GPVAL_Y_MAX - GPVAL_Y_MIN)'
		} | grep -v '^print .HP-DONE' > scale.gp
		scales=$("$GNUPLOT" scale.gp 2>/dev/null | tail -1)
		ok "$(echo "$scales" | awk 'NF == 2 && $1 > 0 { r = $1 / $2; exit !(r > 0.995 && r < 1.005) } { exit 1 }'; echo $?)" \
			"$preset $view view in a 1000x500 picture: equal scales across and up (gnuplot: $scales units per mm)"
	done
done

# ---- animation -------------------------------------------------------------

# gif FILE: "frames delay" of a GIF, from its blocks.
gif() {
	od -An -v -tu1 "$1" | tr -s ' ' '\n' | awk 'NF { b[n++] = $1 } END {
		p = 13; if (b[10] >= 128) p += 3 * 2 ^ (b[10] % 8 + 1)
		while (p < n) {
			if (b[p] == 59) break
			if (b[p] == 33) { if (b[p + 1] == 249 && !delay) delay = b[p + 4] + 256 * b[p + 5]
				p += 2; while (b[p]) p += b[p] + 1; p++; continue }
			if (b[p] == 44) { frames++; f = b[p + 9]; p += 10; if (f >= 128) p += 3 * 2 ^ (f % 8 + 1)
				p++; while (b[p]) p += b[p] + 1; p++; continue }
			print "bad"; exit 1 }
		print frames + 0, delay + 0 }'
}
rc=0; hp -c 'set frame-delay 150; term gif travel.gif animate; plot geometry front over travel -80 80 20' >out 2>err || rc=$?
fd=$(gif travel.gif)
ok "$([ $rc -eq 0 ] && [ ! -s err ] && [ "$fd" = "9 15" ]; echo $?)" "over travel -80 80 20 on term gif animate: 9 frames, 15/100 s each (frame-delay 150; got $fd)"
rc=0; hp -c 'preset suv; term gif roll.gif 600 400 animate; plot geometry front over roll -3 3 1 constructions' >out 2>err || rc=$?
fd=$(gif roll.gif)
ok "$([ $rc -eq 0 ] && [ "$fd" = "7 20" ]; echo $?)" "suv over roll -3 3 1: 7 frames at the default 200 ms ($fd)"
rc=0; hp -c 'term gif rack.gif animate; plot geometry top both over rack -40 40 10' >out 2>err || rc=$?
fd=$(gif rack.gif)
ok "$([ $rc -eq 0 ] && [ "${fd%% *}" = 9 ]; echo $?)" "both over rack -40 40 10: 9 frames ($fd)"
rc=0; hp -c 'term gif still.gif; plot geometry front over travel -80 80 20' >out 2>err || rc=$?
fd=$(gif still.gif)
ok "$([ $rc -eq 0 ] && [ "${fd%% *}" = 1 ]; echo $?)" "the same on a still GIF: one picture ($fd)"
rec 'term png ghosts.png; plot geometry front over travel -80 80 20'
ok "$([ "$(grep -c '^# layer .*other poses' "$tmp/script.log")" -eq 1 ] &&
	[ "$(grep -o 's0w0p[0-9]*:A ' "$tmp/script.log" | sort -u | wc -l)" -eq 9 ]; echo $?)" \
	"a still over travel draws the other 8 poses light: A at 9 poses"

# ---- PDF and sixel ---------------------------------------------------------

rc=0; hp -c 'term pdf v.pdf; plot geometry side' >out 2>err || rc=$?
ok "$([ $rc -eq 0 ] && [ "$(head -c 5 v.pdf)" = '%PDF-' ] && [ "$(wc -c < v.pdf)" -gt 2000 ]; echo $?)" "term pdf writes a PDF ($(first err))"
rc=0; hp -c 'term sixel 300 200; plot geometry front' >six 2>err || rc=$?
esc=$(printf '\033')
ok "$([ $rc -eq 0 ] && head -c 3 six | grep -q "^${esc}Pq" && grep -q "${esc}\\\\" six; echo $?)" \
	"term sixel writes the picture inline, as a sixel escape sequence ($(wc -c < six) bytes)"
# A gnuplot without cairo's PDF or the sixel terminal: it answers the
# question for its terminals, and the sentinel.
cat > "$tmp/gp-old" <<'EOF'
#!/bin/sh
while IFS= read -r line; do
	case $line in
	"print ' ' . GPVAL_TERMINALS . ' '") echo " dumb png svg ";;
	"print 'HP-DONE-"*) s=${line#print \'}; echo "${s%\'}" >&2;;
	esac
done
EOF
chmod +x "$tmp/gp-old"
for t in 'pdf x.pdf|no PDF terminal (pdfcairo' 'sixel|no sixel terminal (sixelgd)'; do
	rc=0; HARDPOINT_GNUPLOT=$tmp/gp-old hp -c "term ${t%%|*}; plot geometry" >out 2>err || rc=$?
	ok "$([ $rc -eq 1 ] && [ "$(lines err)" -eq 1 ] && grep -q "${t#*|}" err && [ ! -e x.pdf ]; echo $?)" \
		"term ${t%%|*} on a gnuplot without it: one clear line ($(first err))"
done

# ---- overlays, labels, replot ---------------------------------------------

rec 'term png o.png; plot geometry front with preset family-optimized with topology'
ok "$(grep -q '^# layer [0-9]*: subject 1, overlay' "$tmp/script.log" && grep -q '^# layer [0-9]*: subject 2, overlay' "$tmp/script.log" &&
	grep -q "family-optimized (dashed)" "$tmp/script.log" && grep -q "as wishbone (dashed)" "$tmp/script.log"; echo $?)" \
	"with preset and with topology: two overlays, dashed, in the legend"
rec 'plot geometry front labels off'
ok "$(! grep -q '^# layer .*labels' "$tmp/script.log"; echo $?)" "labels off: no labels"
rec 'plot geometry side; move A 0 0 25; replot'
ok "$([ "$(grep -c '^\$HP << EOD' "$tmp/script.log")" -eq 2 ] &&
	[ "$(grep -o '^[0-9.e+-]* 216.5 [0-9]* s0w0p0:A ' "$tmp/script.log" | wc -l)" -ge 1 ]; echo $?)" \
	"replot draws the moved point (A.z 191.5 + 25)"

echo "1..$n"
[ "$failed" -eq 0 ]
