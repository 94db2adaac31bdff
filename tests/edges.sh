#!/bin/sh
# edges.sh - numbers that say what they are, and numbers near their edges.
#
# The roll footer of `sweep roll ... rack R` against central differences
# of the table's own rows; the overall steering ratio (SAE J670, the
# derivative) against central differences of a steering table's rows, and
# the secant under its own name; `export csv -` then `export csv -
# append` writes the header once; the Ackermann percentage is a dash near
# straight ahead and a hand calculation elsewhere; the steering error is a
# dash straight ahead with toe; `dynamics step` chooses its window from
# the slowest mode and settles in it.
#
# Environment (Makefile.am): HARDPOINT, srcdir.

: "${HARDPOINT:?HARDPOINT must name the program}" "${srcdir:?srcdir must name the source tree}"
. "${srcdir:-.}/tests/tap.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/edges.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT HUP INT TERM
cd "$tmp" || exit 1

# --- the roll footer at the sweep's rack: d camber / d roll and d toe / d roll
"$HARDPOINT" -c 'preset peugeot405; sweep roll -0.01 0.01 0.01 rack 20' >out 2>err
"$HARDPOINT" --csv -c 'preset peugeot405; sweep roll -0.01 0.01 0.01 rack 20; export csv -' >roll.csv 2>/dev/null
ok $? "sweep roll at rack 20 runs and exports"
foot=$(sed -n 's/^at 0 deg, rack 20 mm: roll camber \([-0-9.]*\) (left) \([-0-9.]*\) (right), roll steer \([-0-9.]*\) (left) \([-0-9.]*\) (right) deg\/deg: .*$/\1 \2 \3 \4/p' out)
awk -F, -v f="$foot" 'NR == 2 { for (i = 5; i <= 8; i++) lo[i] = $i } NR == 4 { for (i = 5; i <= 8; i++) hi[i] = $i }
	END { split(f, v, " "); if (v[4] == "") exit 1
	      for (i = 5; i <= 8; i++) { d = (hi[i] - lo[i]) / 0.02; if ((d - v[i - 4]) ^ 2 > 1e-8) exit 1 } }' roll.csv
ok $? "the footer at rack 20 ($foot) is the central differences of the table's rows"
printf '%s\n' "$foot" | awk '{ exit !(($1 + 0.7821) ^ 2 > 1e-4 && ($3 - $4) ^ 2 > 1e-3) }'
ok $? "and not the coefficients at rack 0 (-0.7821, and a roll steer of both wheels alike)"

# --- the overall steering ratio: the derivative, and the secant by its name
"$HARDPOINT" -c 'preset peugeot405; steer lock' >out 2>err
"$HARDPOINT" --csv -c 'preset peugeot405; steer 59.024 61.024 1; export csv -' >st.csv 2>/dev/null
ok $? "steer lock and a steering table at the lock run"
rs=$(sed -n 's/.*left  *turn: rack +\([0-9.]*\) mm.*/\1/p' out)
ratio=$(sed -n 's/.*overall ratio \([0-9.]*\) (secant \([0-9.]*\))$/\1 \2/p' out | head -1)
awk -F, -v r="$ratio" 'NR == 2 { sw0 = $18; m0 = ($3 + $4) / 2 } NR == 3 { sw = $18; m = ($3 + $4) / 2; rat = $19; sec = $20 }
	NR == 4 { sw1 = $18; m1 = ($3 + $4) / 2 }
	END { split(r, v, " "); if (v[2] == "") exit 1; d = (sw1 - sw0) / (m1 - m0)
	      exit !((d - v[1]) ^ 2 < 1e-4 && (d - rat) ^ 2 < 1e-4 && (sw / m - v[2]) ^ 2 < 1e-4 && (sec - sw / m) ^ 2 < 1e-12) }' st.csv
ok $? "at full lock (rack $rs) the ratio is d wheel / d mean road-wheel angle, the secant wheel / mean ($ratio)"
awk -v r="$ratio" 'BEGIN { split(r, v, " "); exit !(v[1] + 1 < v[2]) }'
ok $? "the 405's derivative and secant differ (13.7 and 15.2), and each has its name"

# --- export csv - then export csv - append: the header once
"$HARDPOINT" --csv -c 'sweep travel -10 10 10; export csv -; sweep travel 20 40 10; export csv - append' >h.csv 2>/dev/null
[ "$(grep -c '^travel_mm,' h.csv)" -eq 1 ] && [ "$(wc -l < h.csv)" -eq 7 ]
ok $? "export csv - then export csv - append writes one header and six rows"

# --- Ackermann near straight ahead: a dash, not -59425 %
"$HARDPOINT" -c 'preset peugeot405; steer -3 3 1 travel -40; steer 5 45 10' >out 2>err
ok $? "steering tables near straight ahead run"
awk '$1 ~ /^-?[0-9.]+$/ && NF > 12 && $5 > 0 && $5 < 2.9 && ($9 != "-" || $10 != "-") { bad = 1 } END { exit bad }' out
ok $? "below an inner angle of 2.9 deg (Ackermann's own difference 0.1 deg) the percentages are dashes"
awk '$1 ~ /^-?[0-9.]+$/ && NF > 12 && ($9 ~ /^-?[0-9]/ && ($9 > 1000 || $9 < -1000)) { bad = 1 } END { exit bad }' out
ok $? "no Ackermann percentage of thousands"
# hand: 100 (di - do) / (di - do_ack), cot do_ack = cot di + w / l (track 1714.5, wheelbase 2500)
"$HARDPOINT" --csv -c 'preset peugeot405; steer 5 45 10; export csv -' >ack.csv 2>/dev/null
awk -F, 'BEGIN { pi = atan2(0, -1); n = 0 }
	NR > 1 && $5 == "left" && $6 >= 5 { di = $6 * pi / 180
		ack = atan2(1, cos(di) / sin(di) + 1714.5 / 2500) * 180 / pi
		h = 100 * ($6 - $7) / ($6 - ack); n++; if ((h - $10) ^ 2 > 1e-4) bad = 1 }
	END { exit bad || n < 3 }' ack.csv
ok $? "elsewhere the percentage is the hand calculation from d_in and d_out"
awk '$1 == "0.00" && $4 == "-" { e = $8 } END { exit e != "-" }' out
ok $? "straight ahead with toe (travel -40) the steering error is a dash"

# --- dynamics step: a window from the slowest mode, and settled in it
"$HARDPOINT" -c 'dynamics model; dynamics step 10' >out 2>err
"$HARDPOINT" --csv -c 'dynamics step 10; export csv -' >dyn.csv 2>/dev/null
ok $? "dynamics step runs"
tau=$(sed -n 's/^window \([0-9.e-]*\) s (dyn-time auto): .* time constant \([0-9.e-]*\) s.*/\1 \2/p' out)
re=$(sed -n 's/^  mode: eigenvalue \(-[0-9.]*\) .*/\1/p' out | sort -g | tail -1)
awk -v t="$tau" -v re="$re" 'BEGIN { split(t, v, " "); exit !(v[2] != "" && (v[2] + 1 / re) ^ 2 < 1e-10 &&
	(v[1] - v[2] * log(1000)) ^ 2 < 1e-8 && v[1] < 0.1) }'
ok $? "the window ($tau: s, tau) is ln(1000) times the slowest mode's time constant, -1 / ($re)"
static=$(sed -n 's/^  static: rack \([0-9.]*\) mm .*/\1/p' out)
awk -F, -v s="$static" 'NR > 1 { r = $5; n++ } END { exit !(s != "" && n < 100 && ((r - 10 * s) / (10 * s)) ^ 2 < 1e-5) }' dyn.csv
ok $? "its last sample has settled to the static rack travel (10 x $static mm) within 0.3 %"
head -1 dyn.csv | grep -q 'rack'
ok $? "its CSV has the rack column this test reads"

# --- names that forgive: aliases and British spellings
"$HARDPOINT" -c 'metrics bump-steer' >a 2>/dev/null && "$HARDPOINT" -c 'metrics toe-range' >b 2>/dev/null &&
	cmp -s a b && grep -q '^  toe-range ' a
ok $? "bump-steer is toe-range (the help calls it bump steer)"
"$HARDPOINT" -q -c 'free B.z 5; optimise minimise toe-range maxeval 60' 2>/dev/null | grep -v 'evaluations in' >a &&
	"$HARDPOINT" -q -c 'free B.z 5; optimize minimize toe-range maxeval 60' 2>/dev/null | grep -v 'evaluations in' >b &&
	cmp -s a b && grep -q '(the objective)' a
ok $? "optimise minimise is optimize minimize, word for word"
"$HARDPOINT" -c 'help optimse' 2>&1 | grep -q "did you mean 'optimize'"
ok $? "a help topic too: did you mean"
# --- the front axle's roll and ride (help roll-ride), from its pieces:
# the strut's coaxial spring (strut_ratio of the design pose's CSV row),
# the bar's roll stiffness (metrics arb-roll-k) and the roll centre
bar='point L 503 610 205; point L0 503 600 325; point K 283 560 325'
"$HARDPOINT" -c "preset peugeot405; $bar; set tyre-rate 220; set rear-roll-k 650; show statics; metrics arb-roll-k" >out 2>err
"$HARDPOINT" --csv -c "preset peugeot405; $bar; sweep travel 0 0 1; export csv -" >pose.csv 2>/dev/null
ok $? "show statics with a bar and the roll and ride settings runs"
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i } NR == 2 { print $col["strut_ratio"], $col["rc_height_mm"] }' pose.csv >pose.txt
awk -v pose="$(cat pose.txt)" 'BEGIN { pi = atan2(0, -1); split(pose, p, " ") }
	$1 == "arb-roll-k" && $3 == "N.m/deg" { bar = $2 }
	/^  wheel rate / { wr = $3 } /^  ride rate / { rr = $3 } /^  ride frequency / { f = $3 }
	/^  front roll stiffness / { kf = $4 } /^  roll gradient / { gr = $3 }
	/^  lateral load transfer / { lt = $4 }
	END {
		t = 1714.5; kw = 25 * p[1] ^ 2; kt = 220                   # spring-rate x strut_ratio^2; tyre-rate
		ride = kw * kt / (kw + kt); m = 1400 * 1500 / 2500 / 2 - 40  # corner: mass rear-cg / wheelbase / 2 - unsprung
		freq = sqrt(ride * 1000 / m) / (2 * pi)
		ks = kw * t ^ 2 / 2 / 1000 * pi / 180; ktr = kt * t ^ 2 / 2 / 1000 * pi / 180
		k = 1 / (1 / (ks + bar) + 1 / ktr)
		axis = p[2] + (100 - p[2]) * 1000 / 2500; h1 = (550 - axis) / 1000; ms = 1400 - 160
		grad = ms * 9.80665 * h1 / (k + 650)
		front = ms * 9.80665 / (t / 1000) * (h1 * k / (k + 650) + 0.6 * p[2] / 1000)
		share = 100 * front / (ms * 9.80665 * 0.55 / (t / 1000))
		printf "%g %g %g %g %g %g | %g %g %g %g %g %g\n", wr, rr, f, kf, gr, lt, kw, ride, freq, k, grad, share > "/dev/stderr"
		exit !(bar > 0 && (wr - kw) ^ 2 < 1e-6 && (rr - ride) ^ 2 < 1e-6 && (f - freq) ^ 2 < 1e-6 &&
		       (kf - k) ^ 2 < 0.01 && (gr - grad) ^ 2 < 1e-6 && (lt - share) ^ 2 < 0.01) }' out 2>ride.txt
ok $? "the ride rate, frequency, roll stiffness, gradient and front load transfer are the hand formulas ($(cat ride.txt))"
grep -q '^  roll steer  *-0.0448 deg/deg .*: roll understeer$' out
ok $? "the 405's roll steer is said in words: roll understeer"
"$HARDPOINT" -c 'preset peugeot405; sweep roll -1 1 1' | grep -q 'deg/deg: roll understeer$'
ok $? "and so in the roll footer"

echo "1..$n"
[ "$failed" -eq 0 ]
