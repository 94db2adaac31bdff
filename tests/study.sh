#!/bin/sh
# tests/study.sh - the study commands from the command line, as TAP.
#
# Batch runs are deterministic: the same tolerance study twice gives the
# same bytes, on its table and its CSV; two seeds' CSVs, the second
# without its header line, concatenate into one valid table (one header,
# every row as many fields as the header, the samples of both seeds,
# each (seed, sample) once); studies/fan-out.sh runs designs x seeds in
# parallel and merges them into one valid table, the same bytes in any
# job order, whose rows are those of the single runs.
# A parametric study at one value equals `solve` there (statics against
# the pose table of a sweep at travel 0, computed by other code), and
# its toe-bump equals the toe of `sweep travel` at the bump end less the
# toe at design.  The sensitivity CSV is ranked by magnitude.  With
# gnuplot: each study plot (bars, histogram, curve, heat map) writes a PNG.
#
# Environment (Makefile.am): HARDPOINT, GNUPLOT (path or empty), srcdir.

: "${HARDPOINT:?HARDPOINT must name the program}"
. "${srcdir:-.}/tests/tap.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/study-test.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' HUP INT TERM
cd "$tmp" || exit 1

# --- determinism -------------------------------------------------------------
run_tol() { "$HARDPOINT" -c "tolerance 300 +-0.5 seed $1 toe-range kpi ackermann; export csv $2"; }
run_tol 11 a.csv > a.out && run_tol 11 b.csv > b.out
ok $? "tolerance runs in batch mode"
cmp -s a.out b.out && cmp -s a.csv b.csv
ok $? "the same seed gives the same bytes (table and CSV)"
run_tol 12 c.csv > c.out
cmp -s a.csv c.csv
ok "$([ $? -ne 0 ]; echo $?)" "another seed gives another CSV"

# --- fan-out: two seeds' CSVs concatenate into one table ---------------------
{ cat a.csv; tail -n +2 c.csv; } > all.csv
awk -F, 'NR == 1 { nf = NF; if ($1 != "sample" || $2 != "seed") bad = 1; next }
	NF != nf { bad = 1 }
	$1 == "sample" { bad = 1 }
	{ if (seen[$2 "," $1]++) bad = 1; rows++; seeds[$2] = 1 }
	END { for (s in seeds) k++; exit !(bad == 0 && rows == 600 && k == 2) }' all.csv
ok $? "two seeds' CSVs concatenate into one valid table: one header, 600 rows, (seed, sample) unique"

# --- studies/fan-out.sh: designs x seeds in parallel, one merged table ------
fan=$srcdir/studies/fan-out.sh
HARDPOINT=$HARDPOINT sh "$fan" run -j 2 -n 40 -s 2 -m "toe-range kpi" -o parts1 \
	"$srcdir/presets/peugeot405.hp" "$srcdir/presets/suv.hp" && sh "$fan" merge parts1 > m1.csv
ok $? "fan-out.sh runs 2 designs x 2 seeds and merges them"
awk -F, 'NR == 1 { nf = NF; bad = ($1 != "design" || $2 != "sample"); next }
	NF != nf || $2 == "sample" { bad = 1 }
	{ if (seen[$1 "," $3 "," $2]++) bad = 1; rows++ }
	END { exit !(bad == 0 && rows == 160) }' m1.csv
ok $? "the merged table is valid: one header, 160 rows, (design, seed, sample) unique"
HARDPOINT=$HARDPOINT sh "$fan" run -j 1 -n 40 -s 2 -m "toe-range kpi" -o parts2 \
	"$srcdir/presets/suv.hp" "$srcdir/presets/peugeot405.hp" && sh "$fan" merge parts2 > m2.csv
cmp -s m1.csv m2.csv
ok $? "run again serially, designs in another order: the same merged bytes"
"$HARDPOINT" --csv -c "load $srcdir/presets/suv.hp; tolerance 40 +-0.5 seed 2 toe-range kpi; export csv -" 2>/dev/null \
	| tail -n +2 > direct.csv
grep '^suv,[0-9]*,2,' m1.csv | cut -d, -f2- | cmp -s - direct.csv
ok $? "the merged rows of (suv, seed 2) are that tolerance run's own"

# --- a parametric study at one value equals solve there ----------------------
"$HARDPOINT" -c 'study B.z 290 290 1 caster kpi scrub trail toe-bump; export csv s.csv' > /dev/null
"$HARDPOINT" -c 'point B 639.178 664.471 290; sweep travel 0 0 1; export csv p.csv' > /dev/null
"$HARDPOINT" -c 'point B 639.178 664.471 290; sweep travel -80 80 10; export csv t.csv' > /dev/null
awk -F, 'FNR == 1 { for (i = 1; i <= NF; i++) col[FILENAME, $i] = i; next }
	FILENAME == "s.csv" { for (i = 1; i <= NF; i++) v[i] = $i; next }
	FILENAME == "p.csv" {
		split("caster kpi scrub trail", m, " ")
		for (j = 1; j <= 4; j++) {
			a = v[col["s.csv", m[j] "_" (j < 3 ? "deg" : "mm")]]
			b = $col["p.csv", m[j] "_" (j < 3 ? "deg" : "mm")]
			d = a - b; if (d < 0) d = -d
			if (d > 1e-9) bad = 1
			n++
		}
		toe0 = $col["p.csv", "toe_deg"]
	}
	FILENAME == "t.csv" { last = $col["t.csv", "toe_deg"] }
	END {
		d = v[col["s.csv", "toe_bump_deg"]] - (last - toe0); if (d < 0) d = -d
		exit !(n == 4 && !bad && d < 1e-6)
	}' s.csv p.csv t.csv
ok $? "study B.z 290 290 1 equals solve at B.z = 290 (statics; toe-bump from the sweep)"

# --- a design that cannot be assembled: '-', never nan -------------------------
"$HARDPOINT" -q -c 'point B0 639.178 664.471 292.165; tolerance 5 toe-range kpi' >out 2>err
[ $? -eq 0 ] && grep -q '^toe-range  *deg  *- *- *- *- *- *- *-$' out && ! grep -qiw -e nan -e inf out
ok $? "tolerance on a design that cannot assemble: '-' in every column, as every report"

# --- tolerance: words that contradict each other are refused ------------------
for c in 'A +-1 A +-2|A is given a tolerance twice' 'A +-1 A.x +-1|A.x is given a tolerance twice' \
	'uniform normal|normal and uniform' 'seed 1 seed 2|two seeds' '+-1 +-2|two tolerances'; do
	"$HARDPOINT" -q -c "tolerance 3 ${c%%|*}" >out 2>err
	[ $? -eq 1 ] && [ "$(wc -l <err)" -eq 1 ] && grep -q "${c#*|}" err && [ ! -s out ]
	ok $? "tolerance 3 ${c%%|*}: refused in one line (${c#*|})"
done

# --- sensitivity CSV: ranked by magnitude ------------------------------------
"$HARDPOINT" -c 'sensitivity toe-range camber-gain; export csv sens.csv' > /dev/null
awk -F, 'NR == 1 { ok = ($1 == "coord" && $3 == "toe_range_deg_per_mm"); next }
	{ a = $3 < 0 ? -$3 : $3; if (NR > 2 && a > prev + 1e-15) ok = 0; prev = a; rows++ }
	END { exit !(ok && rows == 24) }' sens.csv
ok $? "sensitivity CSV: 24 coordinates ranked by |d toe-range|"

# --- plots: a PNG of each kind (needs gnuplot) -------------------------------
if [ -n "$GNUPLOT" ]; then
	"$HARDPOINT" -c 'term png sens.png; plot sensitivity toe-range' \
		-c 'tolerance 400 toe-range; term png tol.png; plot tolerance toe-range' \
		-c 'study B.z 284 296 2 toe-range; term png st1.png; plot study' \
		-c 'study B.z 284 296 2 B0.z 334 348 2 toe-range; term png st2.png; plot study toe-range' \
		> plots.out 2>&1
	ok $? "plot sensitivity, tolerance, study and a study grid run"
	for f in sens tol st1 st2; do
		sig=$(od -An -tx1 -N8 "$f.png" 2>/dev/null | tr -d ' \n')
		size=$(wc -c < "$f.png" 2>/dev/null || echo 0)
		ok "$([ "$sig" = 89504e470d0a1a0a ] && [ "$size" -gt 2000 ]; echo $?)" "$f.png is a PNG of $size bytes"
	done
else
	skip "gnuplot is not installed"
fi

echo "1..$n"
[ "$failed" -eq 0 ]
