#!/bin/sh
# files.sh - design files, atomic save, and the command-line modes, as TAP.
#
# save -> load -> save is byte-identical for every preset, and a loaded
# file rebuilds the same design (`show all`); save is atomic: a save that
# fails (missing directory, read-only directory, a directory in the way)
# says so in one line and leaves the old file as it was, and no temporary
# file (*.tmp.*) is ever left behind; a new file gets the umask's mode and a
# replaced one keeps its own.  Then the front end: -c, -f, FILE arguments
# and standard input run the same commands, in order; --help and --version
# exit 0, a bad option 2, a failing command 1 (and stops the rest unless -k).
#
# Environment (Makefile.am): HARDPOINT, srcdir.

: "${HARDPOINT:?HARDPOINT must name the program}" "${srcdir:?srcdir must name the source tree}"
. "${srcdir:-.}/tests/tap.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/files.XXXXXX") || exit 1
trap 'chmod -R u+w "$tmp" 2>/dev/null; rm -rf "$tmp"' EXIT HUP INT TERM
cd "$tmp" || exit 1



no_temp_files() { [ -z "$(find . -name '*.tmp.*')" ]; }

presets=$("$HARDPOINT" -c preset | awk '{ print $1 }')
[ -n "$presets" ]
ok $? "preset lists the built-in designs"

# --- save, load, save -----------------------------------------------------------
for p in $presets; do
	rm -f a.hp b.hp
	"$HARDPOINT" -c "preset $p; save a.hp" && "$HARDPOINT" -c "load a.hp; save b.hp" && cmp -s a.hp b.hp
	ok $? "$p: save, load, save gives the same bytes"
	"$HARDPOINT" -c "preset $p; show all" >show-preset 2>&1
	"$HARDPOINT" -c "load a.hp; show all" >show-loaded 2>&1
	cmp -s show-preset show-loaded
	ok $? "$p: the loaded file rebuilds the same design (show all)"
	"$HARDPOINT" -c "load a.hp; diff" >out 2>&1 && [ "$(cat out)" = "no differences" ]
	ok $? "$p: after load, diff finds no differences"
done
[ "$(sed -n 1p a.hp)" = "# hardpoint design" ]
ok $? "a saved design starts with '# hardpoint design'"
"$HARDPOINT" -c 'point A 500 690 190; set radius 310; save c.hp' && "$HARDPOINT" -c 'load c.hp; show A; show radius' >out &&
	[ "$(cat out)" = "$(printf 'A      500.000    690.000    190.000\nradius 310')" ]
ok $? "an edited design saves and loads back with its edits"
"$HARDPOINT" -c 'load c.hp; move A 1 0 0; save' && "$HARDPOINT" -c 'load c.hp; show A' >out &&
	[ "$(cat out)" = "A      501.000    690.000    190.000" ]
ok $? "save with no name writes the file the design was loaded from"
"$HARDPOINT" -c 'save' >out 2>err
[ $? -eq 1 ] && [ "$(wc -l <err)" -eq 1 ] && grep -q 'no file name' err
ok $? "save with no name and no file loaded fails with one line"
no_temp_files
ok $? "no temporary files left after the saves"

# --- atomic save ---------------------------------------------------------------------
umask 022
rm -f new.hp
"$HARDPOINT" -c 'save new.hp' && [ "$(stat -c %a new.hp)" = 644 ]
ok $? "a new file gets the umask's mode (0666 & ~022 = 644)"
cp a.hp keep.hp
chmod 640 keep.hp
"$HARDPOINT" -c 'preset suv; save keep.hp' && [ "$(stat -c %a keep.hp)" = 640 ] && grep -q '^type wishbone' keep.hp
ok $? "replacing a file keeps its mode and replaces its content"

echo 'old content' >old.hp
cp old.hp old.copy
"$HARDPOINT" -c 'save no-such-dir/old.hp' >out 2>err
rc=$?
[ $rc -eq 1 ] && [ "$(wc -l <err)" -eq 1 ] && grep -q "cannot write 'no-such-dir/old.hp'" err && [ ! -s out ]
ok $? "save into a missing directory fails with one line"

mkdir dirtarget
echo 'old content' >dirtarget/inside
"$HARDPOINT" -c 'save dirtarget' >out 2>err
rc=$?
[ $rc -eq 1 ] && [ "$(wc -l <err)" -eq 1 ] && grep -q "cannot write 'dirtarget'" err &&
	[ -d dirtarget ] && [ "$(cat dirtarget/inside)" = 'old content' ]
ok $? "save onto a directory fails with one line and leaves it alone"
no_temp_files
ok $? "the failed save removed its temporary file"

# As root, permissions do not stop writes: run that save as nobody instead,
# when setpriv can do that and nobody can reach the program.
mkdir ro
cp old.hp ro/old.hp
chmod 555 ro
chmod 755 .
as=
if [ -w ro ] && command -v setpriv >/dev/null; then
	as="setpriv --reuid=65534 --regid=65534 --clear-groups"
	if ! $as "$HARDPOINT" --version >/dev/null 2>&1 || ! $as sh -c '[ ! -w ro ]'; then
		as=none
	fi
fi
if [ "$as" = none ] || { [ -z "$as" ] && [ -w ro ]; }; then
	skip "read-only directory: cannot drop root to test it"
	skip "read-only directory: old file intact"
else
	$as "$HARDPOINT" -c 'save ro/old.hp' >out 2>err
	rc=$?
	[ $rc -eq 1 ] && [ "$(wc -l <err)" -eq 1 ] && grep -q "cannot write 'ro/old.hp'" err
	ok $? "save into a read-only directory fails with one line${as:+ (run as nobody)}"
	cmp -s ro/old.hp old.copy && [ -z "$(find ro -name '*.tmp.*')" ]
	ok $? "read-only directory: the old file is intact and no temporary file is left"
fi
chmod 755 ro

# A name so long that the temporary name next to it cannot be made (the
# 255-byte limit of a file name): the save must fail cleanly, or, if it can
# save, replace the file whole; either way never leave it half written.
long=$(printf '%0248d' 0 | tr 0 x).hp
cp old.hp "$long"
"$HARDPOINT" -c "save $long" >out 2>err
rc=$?
if [ $rc -eq 0 ]; then
	head -n 1 "$long" | grep -qx '# hardpoint design' && [ ! -s err ]
else
	[ $rc -eq 1 ] && [ "$(wc -l <err)" -eq 1 ] && cmp -s "$long" old.copy
fi
ok $? "save to a 251-byte name (its temporary name would be too long) either replaces the file whole or fails in one line leaving it intact"
no_temp_files
ok $? "no temporary files left after the failed saves"

"$HARDPOINT" -c 'sweep travel -20 20 10; export csv s.csv; export csv -' >out
grep -v '^ ' out | grep -v '^$' >csv-stdout
cmp -s s.csv csv-stdout
ok $? "export csv FILE writes what export csv - prints"
"$HARDPOINT" -c 'sweep travel -20 20 10; export csv no-such-dir/s.csv' >out 2>err
[ $? -eq 1 ] && [ "$(wc -l <err)" -eq 1 ] && grep -q "cannot write 'no-such-dir/s.csv'" err
ok $? "export csv into a missing directory fails with one line"
no_temp_files
ok $? "no temporary files left after export"

# --- command-line modes ---------------------------------------------------------------
"$HARDPOINT" -c 'show params' >by-c
echo 'show params' >cmds.hp
"$HARDPOINT" -f cmds.hp >by-f
"$HARDPOINT" cmds.hp >by-arg
echo 'show params' | "$HARDPOINT" >by-stdin
[ -s by-c ] && cmp -s by-c by-f && cmp -s by-c by-arg && cmp -s by-c by-stdin
ok $? "-c, -f, a FILE argument and standard input give the same output"
grep -q '^  radius ' by-stdin
ok $? "stdin mode runs the commands (show params lists radius)"
"$HARDPOINT" -c 'echo 1' -f cmds.hp -c 'echo 2' >out && [ "$(sed -n 1p out)" = 1 ] && [ "$(tail -n 1 out)" = 2 ]
ok $? "-c and -f run in the order given"
printf 'point A 500 690 190\n' >edit.hp
"$HARDPOINT" -f edit.hp -c 'show A' >out && [ "$(cat out)" = "A      500.000    690.000    190.000" ]
ok $? "one session runs through all of them (an edit in -f is seen by -c)"

"$HARDPOINT" --help >out 2>err
[ $? -eq 0 ] && grep -q '^Usage: hardpoint' out && [ ! -s err ]
ok $? "--help prints the usage on stdout and exits 0"
"$HARDPOINT" -h >out 2>err
[ $? -eq 0 ] && grep -q '^Usage: hardpoint' out
ok $? "-h exits 0"
"$HARDPOINT" --version >out 2>err
[ $? -eq 0 ] && grep -q '^hardpoint [0-9]' out && [ "$(wc -l <out)" -eq 1 ]
ok $? "--version prints one line and exits 0"
"$HARDPOINT" --no-such-option >out 2>err
[ $? -eq 2 ] && [ ! -s out ] && head -n 1 err | grep -q 'no-such-option'
ok $? "a bad option exits 2 and names the option on stderr"
"$HARDPOINT" -f >out 2>err
[ $? -eq 2 ] && [ ! -s out ]
ok $? "-f without its argument exits 2"

"$HARDPOINT" -c 'bogus' >out 2>err
[ $? -eq 1 ] && [ "$(wc -l <err)" -eq 1 ]
ok $? "a failing -c exits 1 with one line on stderr"
"$HARDPOINT" -c 'bogus' -c 'echo later' >out 2>/dev/null
[ $? -eq 1 ] && [ ! -s out ]
ok $? "a failing -c stops the later ones"
"$HARDPOINT" -k -c 'bogus' -c 'echo later' >out 2>/dev/null
[ $? -eq 1 ] && [ "$(cat out)" = later ]
ok $? "with -k the later ones run and the exit status is still 1"
"$HARDPOINT" -f no-such-file.hp >out 2>err
[ $? -eq 1 ] && [ "$(wc -l <err)" -eq 1 ] && grep -q "cannot open 'no-such-file.hp'" err
ok $? "-f of a missing file exits 1 with one line"
"$HARDPOINT" -c 'echo a; quit; echo b' -c 'echo c' >out 2>err
[ $? -eq 0 ] && [ "$(cat out)" = a ]
ok $? "quit ends the batch with status 0"
printf 'echo a\nquit\necho b\n' | "$HARDPOINT" >out 2>err
[ $? -eq 0 ] && [ "$(cat out)" = a ]
ok $? "quit ends standard input"
: | "$HARDPOINT" >out 2>err
[ $? -eq 0 ] && [ ! -s out ] && [ ! -s err ]
ok $? "empty standard input: nothing printed, status 0"

# A read-only file (0444) the user owns is not replaced, even as root, as
# cp without -f would not: save, export csv, export csv append, export points.
"$HARDPOINT" -q -c 'save ro.hp; sweep travel -10 10 10; export csv ro.csv' >/dev/null || exit 1
chmod 444 ro.hp ro.csv
cp ro.hp ro.hp.before
cp ro.csv ro.csv.before
for c in 'save ro.hp' 'sweep travel -10 10 10; export csv ro.csv' 'sweep travel -10 10 10; export csv ro.csv append' \
	'export points ro.csv'; do
	"$HARDPOINT" -q -c "$c" >/dev/null 2>err
	[ $? -eq 1 ] && [ "$(wc -l <err)" -eq 1 ] && grep -q 'read-only to you' err &&
		cmp -s ro.hp ro.hp.before && cmp -s ro.csv ro.csv.before
	ok $? "$c: a read-only file is refused in one line and left as it was"
done
chmod 644 ro.hp
"$HARDPOINT" -q -c 'save ro.hp' 2>err
ok $? "once writable it is saved"

echo "1..$n"
