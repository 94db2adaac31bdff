# numdiff.awk - compare two text outputs, numbers within a tolerance.
#
# Usage: awk -f numdiff.awk EXPECTED ACTUAL   (exit 0 if they agree)
#
# Each line is cut into numbers and the text between them.  The text must
# be equal (runs of blanks count as one blank, and blanks at the ends of a
# line are ignored, so column widths may change); numbers must agree within
# an absolute tolerance ABS (1e-6) or a relative one REL (1e-9), so
# formatting noise ("0.5" vs "0.50", "1e3" vs "1000") passes and any real
# change fails.  Both files must have the same number of lines.  The first
# few differences are printed with their line numbers.  Override the
# tolerances with -v abs=... -v rel=....

function tokens(line, out,    n, m) {
	n = 0
	gsub(/[ \t\r]+/, " ", line)
	sub(/^ /, "", line)
	sub(/ $/, "", line)
	while (match(line, /[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?/)) {
		out[++n] = "T" substr(line, 1, RSTART - 1)
		out[++n] = "N" substr(line, RSTART, RLENGTH)
		line = substr(line, RSTART + RLENGTH)
	}
	out[++n] = "T" line
	return n
}

function num_equal(a, b,    d, m) {
	a += 0
	b += 0
	d = a - b
	if (d < 0) d = -d
	if (d <= abs)
		return 1
	m = a < 0 ? -a : a
	if ((b < 0 ? -b : b) > m) m = b < 0 ? -b : b
	return d <= rel * m
}

function report(what) {
	if (++ndiff <= 5)
		printf "line %d: %s\n  expected: %s\n  actual:   %s\n", FNR, what, exp_line[FNR], $0
}

BEGIN {
	if (abs == "") abs = 1e-6
	if (rel == "") rel = 1e-9
}

FILENAME == ARGV[1] { exp_line[FNR] = $0; nexp = FNR; next }

{
	nact = FNR
	if (FNR > nexp) { report("extra line"); next }
	ne = tokens(exp_line[FNR], e)
	na = tokens($0, a)
	if (ne != na) { report("different shape"); next }
	for (i = 1; i <= ne; i++) {
		if (substr(e[i], 1, 1) == "T" ? e[i] != a[i] : !num_equal(substr(e[i], 2), substr(a[i], 2))) {
			report(substr(e[i], 1, 1) == "T" ? "text differs" : "number differs: " substr(e[i], 2) " vs " substr(a[i], 2))
			break
		}
	}
}

END {
	if (nact < nexp) {
		ndiff++
		printf "missing lines: expected %d, got %d; first missing: %s\n", nexp, nact, exp_line[nact + 1]
	}
	if (ndiff > 5)
		printf "... %d differing lines in all\n", ndiff
	exit ndiff > 0
}
