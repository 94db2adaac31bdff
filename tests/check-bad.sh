#!/bin/sh
# check-bad.sh - the bad-input corpus, as TAP.
#
# Each tests/bad/NAME.hp holds one bad thing between `echo before` and
# `echo after`.  Its first comment lines say what the one-line error must
# contain (`# expect: TEXT`, one or more), optionally where it is reported
# (`# at: FILE:LINE`; by default the file itself at the line before `echo
# after`), and optionally text that must never be printed (`# never:
# TEXT`).  Run as `hardpoint -f NAME.hp` from a scratch copy of the corpus,
# each must exit 1 without a crash, print exactly one line on stderr that
# starts with FILE:LINE: and names the problem, and stop there (before ran,
# after did not); with -k the lines after it run and the status is still 1.
# Cases that cannot be committed as text (an overlong line, NUL and control
# bytes, a chain of files nested past the limit) are generated here.  Then:
# failed commands leave the design exactly as it was, and errors from -c
# and standard input carry their own locations.
#
# Environment (Makefile.am): HARDPOINT, srcdir.

: "${HARDPOINT:?HARDPOINT must name the program}" "${srcdir:?srcdir must name the source tree}"
. "${srcdir:-.}/tests/tap.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bad.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT HUP INT TERM



cp "$srcdir"/tests/bad/*.hp "$srcdir"/tests/bad/*.inc "$tmp/" || exit 1
cd "$tmp" || exit 1

# --- generated cases ---------------------------------------------------------
long=$(printf '%05000d' 0 | tr 0 A)
printf '# expect: line longer than 4096 bytes\n# never: AAAAAAAAAA\necho before\necho %s\necho after\n' \
	"$long" >overlong-line.hp
printf '# expect: non-text byte 0x00\n# never: nul\necho before\necho nul\000byte\necho after\n' >nul-byte.hp
printf '# expect: non-text byte 0x01\n# never: ctrl\necho before\necho ctrl\001byte\necho after\n' >control-byte.hp
# More words than a line may have (CMD_MAX_ARGS).
max=$(sed -n 's/^#define CMD_MAX_ARGS \([0-9]*\).*/\1/p' "$srcdir/src/cmd/cmd.h")
printf '# expect: too many words on the line\n# never: %s\necho before\necho %s\necho after\n' \
	"$((max + 9))" "$(seq 1 $((max + 10)) | tr '\n' ' ')" >too-many-words.hp
# A chain deep-1.inc -> deep-2.inc -> ...: with the -f file counted, the
# file at depth LIMIT - 1 is the one whose `source` goes past the limit.
limit=$(sed -n 's/^#define SCRIPT_MAX_DEPTH \([0-9]*\).*/\1/p' "$srcdir/src/cmd/script.h")
printf '# expect: command files nested more than %s deep\n# at: deep-%s.inc:1\necho before\nsource deep-1.inc\necho after\n' \
	"$limit" "$((limit - 1))" >nested-too-deep.hp
i=1
while [ $i -le $((limit + 3)) ]; do
	echo "source deep-$((i + 1)).inc" >"deep-$i.inc"
	i=$((i + 1))
done
echo 'echo bottom' >"deep-$i.inc"

# --- the corpus ------------------------------------------------------------------
for f in *.hp; do
	name=${f%.hp}
	at=$(sed -n 's/^# at: //p' "$f")
	if [ -z "$at" ]; then
		after=$(grep -a -n -x 'echo after' "$f" | cut -d: -f1)
		at="$f:$((after - 1))"
	fi
	"$HARDPOINT" -f "$f" >out 2>err </dev/null
	rc=$?
	[ "$rc" -eq 1 ]
	ok $? "$name: exit status 1 (got $rc$([ "$rc" -ge 128 ] && echo ', a crash'))"
	st=0
	[ "$(wc -l <err)" -eq 1 ] || st=1
	case $(cat err) in "$at: "*) ;; *) st=1 ;; esac
	sed -n 's/^# expect: //p' "$f" >expect
	while IFS= read -r want; do
		grep -qF -- "$want" err || st=1
	done <expect
	ok $st "$name: one line on stderr, at $at:, saying $(head -n 1 expect)"
	[ $st -eq 0 ] || diag err
	st=0
	grep -qx before out && ! grep -qx after out || st=1
	sed -n 's/^# never: //p' "$f" >never
	while IFS= read -r bad; do
		! grep -qF -- "$bad" out || st=1
	done <never
	ok $st "$name: the lines before it ran, the ones after did not"
	"$HARDPOINT" -k -f "$f" >out 2>err </dev/null
	rc=$?
	st=0
	[ "$rc" -eq 1 ] && grep -qx after out || st=1
	while IFS= read -r bad; do
		! grep -qF -- "$bad" out || st=1
	done <never
	ok $st "$name: with -k the lines after it run and the exit status is still 1 (got $rc)"
done

# --- a failed command leaves the design exactly as it was ---------------------
"$HARDPOINT" -c 'save before.hp; show all' >show-before || exit 1
cat >fails.hp <<'EOF'
point A 1 2 nan
point A 1 2
move A 1 x 0
move A 1e400 0 0
set radius 10
set radius nan
set travel -10 10 0
set forward +z
set track automatic
type trailing-arm
preset beetle
load load-bad.inc
load no-such-design.hp
point Q 1 2 3
point A none
sweep travel 0 10 0
solve nan
EOF
nfails=$(grep -c . fails.hp)
"$HARDPOINT" -k -f fails.hp -c 'show all; save after.hp' >show-after 2>err
rc=$?
[ "$rc" -eq 1 ] && [ "$(wc -l <err)" -eq "$nfails" ]
ok $? "each of $nfails failing edits fails with one line (-k)"
cmp -s show-before show-after
ok $? "after them show all is what it was before"
cmp -s before.hp after.hp
ok $? "after them the saved design is byte for byte what it was before"
"$HARDPOINT" -k -f fails.hp -c undo >/dev/null 2>err
tail -n 1 err | grep -q 'nothing to undo'
ok $? "failed commands are no undo steps: undo after them has nothing to undo"
"$HARDPOINT" -k -f fails.hp -c 'diff' 2>/dev/null >out
[ "$(cat out)" = "no differences" ]
ok $? "after them diff finds no differences from the start-up design"

# --- where errors from -c and standard input are reported ----------------------
"$HARDPOINT" -c 'echo a; bogus' >out 2>err
[ $? -eq 1 ] && [ "$(cat err)" = "-c:1: unknown command 'bogus' (type 'help' for the list)" ]
ok $? "-c: the error is '-c:1: ...', exit status 1"
[ "$(cat out)" = a ]
ok $? "-c: the commands before the error on the line ran"
printf 'echo one\n\necho two\npoint Q 1 2 3\necho three\n' | "$HARDPOINT" >out 2>err
[ $? -eq 1 ] && [ "$(wc -l <err)" -eq 1 ] && grep -q "^<stdin>:4: point: unknown point 'Q'" err &&
	[ "$(cat out)" = "$(printf 'one\ntwo')" ]
st=$?
ok $st "stdin: the error is '<stdin>:4: ...' and the batch stops there"
[ $st -eq 0 ] || diag err

echo "1..$n"
