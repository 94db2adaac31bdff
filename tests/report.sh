#!/bin/sh
# report.sh - report FILE: one document, every section and figure in it,
# a valid PDF or HTML, as TAP.
#
# The sections are the rows of cmd-report.c's table (their titles are
# read from it, so a new row is checked too); the figures are counted in
# the document against the count the command prints.  A PDF must start
# and end as PDF does and, where Ghostscript is installed, render every
# page; an HTML page must parse (xmllint, where installed) with an inline
# SVG per figure whose axes are labelled in words.
#
# Environment (Makefile.am): HARDPOINT, srcdir.

: "${HARDPOINT:?HARDPOINT must name the program}" "${srcdir:?srcdir must name the source tree}"
. "${srcdir:-.}/tests/tap.sh"
if ! command -v gnuplot >/dev/null 2>&1; then
	echo "1..0 # SKIP no gnuplot"
	exit 0
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/report.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT HUP INT TERM
cd "$tmp" || exit 1
titles=$(sed -n 's/^	{ "\([^"]*\)", NULL, .*/\1/p' "$srcdir/src/cmd/cmd-report.c")
nsec=$(printf '%s\n' "$titles" | grep -c .)

for p in peugeot405 suv; do
	"$HARDPOINT" -c "preset $p; report r.html" >out 2>err
	ok $? "$p: report r.html runs"
	figs=$(sed -n 's/^report: wrote r.html (\([0-9]*\) sections, \([0-9]*\) figures)$/\2/p' out)
	secs=$(sed -n 's/^report: wrote r.html (\([0-9]*\) sections.*/\1/p' out)
	[ -n "$figs" ] && [ "$figs" -ge 11 ] && [ "$(grep -c '<svg' r.html)" -eq "$figs" ] &&
		[ "$secs" -ge "$nsec" ] && [ "$(grep -c '^<h2>' r.html)" -eq "$secs" ]
	ok $? "$p: the HTML has every figure inline as SVG ($figs), and a heading per section ($secs)"
	good=0
	printf '%s\n' "$titles" | while read -r t; do grep -qF "<h2>$t</h2>" r.html || exit 1; done || good=1
	ok $good "$p: every section of the table has its heading"
	# a section whose command exists is there: loads, where hardpoint has them
	if "$HARDPOINT" -c 'help loads' >/dev/null 2>&1; then
		grep -q '<h2>Loads</h2>' r.html
		ok $? "$p: the loads section is there, as the loads command is"
	else
		skip "no loads command"
	fi
	grep -q 'roll-centre height \[mm\]' r.html && grep -q 'camber angle \[deg\]' r.html &&
		! grep -q 'rc_height \[mm\]' r.html && grep -q 'top of the wheel outward' r.html
	ok $? "$p: the figures' axes are labelled in words, with the sign convention"
	if command -v xmllint >/dev/null 2>&1; then
		# HTML4's parser knows no SVG tags; any other complaint fails
		xmllint --html --noout r.html 2>xerr
		! grep -E 'parser error|validity error' xerr | grep -qv 'Tag [a-zA-Z0-9]* invalid'
		ok $? "$p: the HTML parses"
	else
		skip "no xmllint"
	fi
	"$HARDPOINT" -c "preset $p; report r.pdf" >out 2>err
	ok $? "$p: report r.pdf runs"
	head -c 5 r.pdf | grep -q '^%PDF-' && tail -c 8 r.pdf | grep -q '%%EOF' && [ ! -e r.pdf.part ]
	ok $? "$p: the PDF starts and ends as a PDF, and no part file is left"
	pages=$(grep -ac '/Type /Page$\|/Type /Page[^s]' r.pdf)
	figs=$(sed -n 's/^report: wrote r.pdf ([0-9]* sections, \([0-9]*\) figures)$/\1/p' out)
	[ "$pages" -ge $((figs + nsec)) ]
	ok $? "$p: a page per figure and at least one per section ($pages pages, $figs figures)"
	if command -v gs >/dev/null 2>&1; then
		gs -q -dNODISPLAY -dBATCH -dNOPAUSE -sDEVICE=nullpage r.pdf >gs.out 2>&1 && ! grep -qi error gs.out
		ok $? "$p: Ghostscript renders every page"
	else
		skip "no Ghostscript"
	fi
done
"$HARDPOINT" -c 'report r.txt' >out 2>err
[ $? -eq 1 ] && grep -q "extension says the format: .pdf or .html" err && [ ! -e r.txt ]
ok $? "a file that is neither .pdf nor .html is refused in one line"
printf 'preset peugeot405\nreport evil.html\n' >evil.hp
"$HARDPOINT" -c 'load evil.hp' >out 2>err
[ $? -eq 1 ] && [ ! -e evil.html ] && grep -q 'evil.hp:2' err
ok $? "a design file may not write a report"
echo "1..$n"
