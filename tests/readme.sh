#!/bin/sh
# readme.sh - the README's two commands are one line each and the first
# works as written both as root without sudo and as a user with sudo.
#
# The commands come out of README.md through .ci/readme-command, the very
# extraction .ci/run uses to run them verbatim in CI.  The first is run by
# sh and by bash in a scratch directory whose PATH holds only stubs
# (apt-get, make, and sudo or not) and whose ./bootstrap, ./configure and
# ./hardpoint are stubs: every step of the chain must run, apt-get must be
# called through sudo exactly when there is one.  The first session (the
# README's hardpoint block) runs as a command file and leaves a PNG and a
# design that loads back.  Needs srcdir (and HARDPOINT for the session).
. "${srcdir:-.}/tests/tap.sh"
: "${srcdir:=.}"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/readme-test.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT

first=$(sh "$srcdir/.ci/readme-command" 1 "$srcdir/README.md")
ok $? "the README's first block is one command"
second=$(sh "$srcdir/.ci/readme-command" 2 "$srcdir/README.md")
ok $? "the README's second block is one command"
for sh in sh bash; do
	$sh -n -c "$first" 2>/dev/null
	ok $? "$sh parses the first command"
done

# A stub that logs its name and arguments.
stub() {
	printf '#!/bin/sh\necho "%s $*" >>"%s/log"\n' "$2" "$tmp" >"$1"
	chmod +x "$1"
}

# Run the first command with sudo on PATH (with=1) or not; the log it leaves.
run_first() {
	rm -rf "$tmp/w" "$tmp/log"
	mkdir -p "$tmp/w/bin"
	for p in apt-get make; do stub "$tmp/w/bin/$p" "$p"; done
	if [ "$2" = 1 ]; then
		printf '#!/bin/sh\necho "sudo $1" >>"%s/log"\nexec "$@"\n' "$tmp" >"$tmp/w/bin/sudo"
		chmod +x "$tmp/w/bin/sudo"
	fi
	for p in bootstrap configure hardpoint; do stub "$tmp/w/$p" "./$p"; done
	(cd "$tmp/w" && PATH="$tmp/w/bin" "$1" -c "$first" </dev/null >/dev/null 2>&1)
}

# What the log must hold: apt-get twice (through sudo if with=1), then the build.
expect() {
	pre=""
	[ "$1" = 1 ] && pre="sudo apt-get
"
	printf '%sapt-get update\n%sapt-get install\n./bootstrap\n./configure\nmake\n./hardpoint\n' \
		"$pre" "$pre" >"$tmp/want"
	cut -d' ' -f1-2 "$tmp/log" | sed 's/^\(apt-get install\).*/\1/;s/^\(\.\/[a-z]*\|make\) .*/\1/;s/ $//' >"$tmp/got"
	cmp -s "$tmp/want" "$tmp/got" || { diag "$tmp/got"; return 1; }
}

for sh in /bin/sh bash; do
	shbin=$(command -v "$sh") || { skip "$sh not found"; skip "$sh not found"; continue; }
	run_first "$shbin" 0
	ok $? "$sh: as root without sudo, the first command runs through"
	expect 0
	ok $? "$sh: without sudo, apt-get is called directly, then the build and ./hardpoint"
	run_first "$shbin" 1
	ok $? "$sh: with sudo, the first command runs through"
	expect 1
	ok $? "$sh: with sudo, apt-get is called through sudo"
done

case $first in
*" ./hardpoint") ok 0 "the first command ends by starting ./hardpoint" ;;
*) ok 1 "the first command ends by starting ./hardpoint" ;;
esac
grep -q 'sh .ci/readme-command 1' "$srcdir/.ci/run" && grep -q 'sh .ci/readme-command 2' "$srcdir/.ci/run"
ok $? ".ci/run runs both README commands through .ci/readme-command"

# The first session: one block near the top, about ten commands, that runs
# as written (without gnuplot, less its plot lines) and leaves its files.
first_session() { awk '/^```hardpoint$/ { inb = 1; next } /^```/ && inb { exit } inb' "$srcdir/README.md"; }
lines=$(first_session | grep -c .)
top=$(awk '/^```hardpoint$/ { print NR; exit }' "$srcdir/README.md")
what=$(awk '/^## What it is/ { print NR; exit }' "$srcdir/README.md")
[ "$lines" -ge 5 ] && [ "$lines" -le 12 ] && [ -n "$top" ] && [ "$top" -lt "$what" ]
ok $? "the README's first session is $lines lines, before 'What it is'"
if [ -n "${HARDPOINT:-}" ]; then
	mkdir -p "$tmp/first"
	if [ -n "${GNUPLOT:-}" ] && [ -x "$GNUPLOT" ]; then first_session; else first_session | grep -v '^term \|^plot '; fi >"$tmp/first/first.hp"
	(cd "$tmp/first" && "$HARDPOINT" -f first.hp >out 2>err)
	ok $? "the first session runs as a command file (hardpoint -f)"
	[ ! -s "$tmp/first/err" ] && [ -s "$tmp/first/my405.hp" ] &&
		(cd "$tmp/first" && "$HARDPOINT" -c 'load my405.hp; save again.hp' && cmp -s my405.hp again.hp)
	ok $? "nothing on stderr, and the design it saves loads back, byte for byte"
	if [ -n "${GNUPLOT:-}" ] && [ -x "$GNUPLOT" ]; then
		head -c 8 "$tmp/first/camber.png" | od -An -c | grep -q 'P   N   G'
		ok $? "its plot is a PNG file"
	else
		skip "gnuplot not found: the first session's PNG"
	fi
	awk '$1 == "toe-range" { v[++k] = $2 } END { exit !(k == 2 && v[2] < v[1]) }' "$tmp/first/out"
	ok $? "lowering B lowers the bump steer it shows"
else
	skip "HARDPOINT not set: the first session"
fi
echo "1..$n"
[ "$failed" -eq 0 ]
