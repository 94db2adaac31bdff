#!/bin/sh
# man.sh - the manual pages render cleanly and say what the program does.
#
# Checks (TAP): both pages format with groff -ww without a warning; every
# option of `hardpoint --help` is in hardpoint(1)'s OPTIONS and every exit
# status it documents is the one the program returns; every environment
# variable the source reads is in ENVIRONMENT; the `hardpoint -c` lines of
# EXAMPLES run; and the annotated example of hardpoint(5) runs and prints,
# saves and reports exactly what the page shows.  Needs HARDPOINT and
# srcdir (Makefile.am sets both).

: "${HARDPOINT:?set HARDPOINT to the program}"
. "${srcdir:-.}/tests/tap.sh"
: "${srcdir:=.}"
man1=$srcdir/man/hardpoint.1
man5=$srcdir/man/hardpoint.5
tmp=$(mktemp -d "${TMPDIR:-/tmp}/man-test.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT



# roff text as plain text: the escapes these pages use.
unroff() {
	sed -e 's/\\-/-/g' -e "s/\\\\(aq/'/g" -e 's/\\(dq/"/g' -e 's/\\&//g' \
	    -e 's/\\(+-/+-/g' -e 's/\\e/\\/g'
}

# The body of section $2 of page $1, unescaped.
section() {
	awk -v s="$2" '/^\.SH /{on = ($0 == ".SH " s); next} on' "$1" | unroff
}

# Block $3 (1, 2, ...) between .EX and .EE in section $2 of page $1.
block() {
	awk -v s="$2" -v k="$3" '
		/^\.SH /{on = ($0 == ".SH " s); next}
		on && /^\.EX/{b++; inb = 1; next}
		on && /^\.EE/{inb = 0; next}
		on && inb && b == k' "$1" | unroff
}

# --- rendering ---
for page in "$man1" "$man5"; do
	if command -v groff >/dev/null 2>&1; then
		warn=$(groff -man -Tutf8 -ww -z "$page" 2>&1)
		ok "$([ -z "$warn" ]; echo $?)" "$(basename "$page") renders without warnings${warn:+: $warn}"
	else
		skip "groff is not installed"
	fi
done

# --- hardpoint(1): options, exit status, environment, examples ---
section "$man1" OPTIONS > "$tmp/options"
"$HARDPOINT" --help > "$tmp/help"
ok $? "hardpoint --help exits 0"
for opt in $(grep -o -e '--[a-z-]*' -e '^ *-[A-Za-z],' "$tmp/help" | tr -d ' ,' | sort -u); do
	grep -q -e "$opt" "$tmp/options"
	ok $? "OPTIONS documents $opt"
done

section "$man1" "EXIT STATUS" > "$tmp/exit"
expect_exit() { # expect_exit CODE DESCRIPTION ARGS...
	code=$1 what=$2
	shift 2
	"$HARDPOINT" "$@" > /dev/null 2>&1
	ok "$([ $? -eq "$code" ]; echo $?)" "exit status $code for $what"
	grep -q "^\.B $code\$" "$tmp/exit"
	ok $? "EXIT STATUS documents $code"
}
expect_exit 0 "success" -c 'echo'
expect_exit 1 "a failed command" -c 'frobnicate'
expect_exit 2 "a bad command line" --no-such-option
# The statuses listed are those the program exits with, as --help says;
# the signals it may end by (SIGPIPE: 141 in a shell) are not statuses.
listed=$(sed -n 's/^\.B \([0-9][0-9]*\)$/\1/p' "$tmp/exit" | tr '\n' ' ')
said=$(sed -n 's/^Exit status: //p' "$tmp/help" | grep -o '[0-9][0-9]* [a-z]' | cut -d' ' -f1 | tr '\n' ' ')
[ "$listed" = "0 1 2 " ] && [ "$said" = "$listed" ]
ok $? "EXIT STATUS lists 0, 1 and 2, as --help does, and no signal's number (listed: $listed; --help: $said)"

section "$man1" ENVIRONMENT > "$tmp/env"
for var in $(sed -n 's/.*getenv("\([A-Za-z_]*\)").*/\1/p' "$srcdir"/src/*/*.c | sort -u); do
	grep -q "^\.B $var\$" "$tmp/env"
	ok $? "ENVIRONMENT documents $var (read by the source)"
done

k=1
while block "$man1" EXAMPLES $k > "$tmp/ex$k" && [ -s "$tmp/ex$k" ]; do
	grep '^hardpoint -c ' "$tmp/ex$k" >> "$tmp/examples"
	k=$((k + 1))
done
[ -s "$tmp/examples" ]
ok $? "EXAMPLES has hardpoint -c lines"
while IFS= read -r line; do
	(cd "$tmp" && eval "\"\$HARDPOINT\" ${line#hardpoint }" > /dev/null 2>&1)
	ok $? "EXAMPLES line runs: $line"
done < "$tmp/examples"

# --- hardpoint(5): the annotated example and the bad file ---
mkdir "$tmp/run"
block "$man5" EXAMPLE 1 > "$tmp/run/lowered.study"
block "$man5" EXAMPLE 2 > "$tmp/want-out"
block "$man5" EXAMPLE 3 > "$tmp/want-head"
block "$man5" EXAMPLE 4 > "$tmp/want-points"
block "$man5" EXAMPLE 5 > "$tmp/run/bad.study"
block "$man5" EXAMPLE 6 > "$tmp/want-err"

(cd "$tmp/run" && "$HARDPOINT" -f lowered.study > ../out 2> ../err)
ok $? "hardpoint(5) example exits 0"
cmp -s "$tmp/out" "$tmp/want-out"
ok $? "hardpoint(5) example prints what the page shows"
[ ! -s "$tmp/err" ]
ok $? "hardpoint(5) example reports no error $(head -n 1 "$tmp/err")"
saved=$tmp/run/lowered.hp
head -n "$(wc -l < "$tmp/want-head")" "$saved" 2>/dev/null | cmp -s - "$tmp/want-head"
ok $? "the saved design file begins as the page shows"
# The points block, as consecutive lines from where its first line is.
first=$(grep -n -F -x "$(head -n 1 "$tmp/want-points")" "$saved" 2>/dev/null | head -n 1)
sed -n "${first%%:*}"',$p' "$saved" 2>/dev/null | head -n "$(wc -l < "$tmp/want-points")" |
	cmp -s - "$tmp/want-points"
ok $? "the saved design file has the points the page shows, in order"

(cd "$tmp/run" && "$HARDPOINT" -f bad.study > ../out 2> ../err)
ok "$([ $? -eq 1 ]; echo $?)" "hardpoint(5) bad file exits 1"
[ "$(cat "$tmp/out")" = "first" ]
ok $? "hardpoint(5) bad file stops at its error (prints only 'first')"
cmp -s "$tmp/err" "$tmp/want-err"
ok $? "hardpoint(5) bad file reports the error the page shows"

echo "1..$n"
[ "$failed" -eq 0 ]
