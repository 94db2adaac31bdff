#!/bin/sh
# install.sh - make install ships what the manual says, and the installed
# program finds it under its own prefix.
#
# A copy of the built tree is configured again with a non-default prefix
# (as a user re-running ./configure --prefix=NEW would) and rebuilt, then
# installed into a DESTDIR.  The rebuilt program must look for its help
# under the new prefix (the generated src/cmd/paths.h rebuilt help.o: `help -k`
# names the directory it looked in, and says the topics are missing rather
# than that no topic mentions the word); run from another directory with
# HARDPOINT_DATADIR at the installed data it lists and shows help topics,
# finds a phrase a topic wraps across lines, loads the presets and runs an
# installed study's first commands; the studies, docs and man pages are
# where hardpoint(1) FILES says.  Needs srcdir and HARDPOINT (in the built tree).

: "${srcdir:?srcdir must name the source tree}" "${HARDPOINT:?HARDPOINT must name the program}"
builddir=$(dirname "$HARDPOINT")
. "${srcdir:-.}/tests/tap.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/install.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT HUP INT TERM

if [ "$(cd "$srcdir" && pwd)" != "$(cd "$builddir" && pwd)" ]; then
	skip "an in-tree build is needed to copy (this is a VPATH build)"
	echo "1..$n"
	exit 0
fi
cp -a "$builddir" "$tmp/tree" 2>/dev/null
rm -rf "$tmp/tree/.git"
cd "$tmp/tree" || exit 1
prefix=/opt/hardpoint-test
./configure --prefix=$prefix >"$tmp/configure.log" 2>&1 && make -j2 >"$tmp/make.log" 2>&1
ok $? "re-running configure with --prefix=$prefix and make rebuilds the tree"
[ $? -eq 0 ] || diag "$tmp/make.log"
grep -q "\"$prefix/share/hardpoint\"" src/cmd/paths.h
ok $? "the generated src/cmd/paths.h names the new prefix"
make install DESTDIR="$tmp/dest" >"$tmp/install.log" 2>&1
ok $? "make install DESTDIR=... runs"
root=$tmp/dest$prefix
data=$root/share/hardpoint
st=0
for f in bin/hardpoint share/man/man1/hardpoint.1 share/man/man5/hardpoint.5 \
	share/hardpoint/help/for.txt share/hardpoint/presets/suv.hp \
	share/hardpoint/studies/family.hp share/doc/hardpoint/README.md \
	share/doc/hardpoint/DESIGN.md share/doc/hardpoint/case-studies.md; do
	[ -f "$root/$f" ] || { echo "# missing $root/$f"; st=1; }
done
ok $st "the program, man pages, help, presets, studies and docs are installed"
for f in share/hardpoint/studies share/doc/hardpoint; do
	grep -q "$f" "$srcdir/man/hardpoint.1" || { echo "# hardpoint(1) does not name $f"; st=1; }
done
ok $st "hardpoint(1) names where the studies and docs are installed"

mkdir "$tmp/elsewhere" && cd "$tmp/elsewhere" || exit 1
hp=$root/bin/hardpoint
env -u HARDPOINT_DATADIR "$hp" -c 'help -k bump' >out 2>err
[ $? -eq 1 ] && grep -q "no help topics found in $prefix/share/hardpoint/help" err
ok $? "the installed program looks under the new prefix and says the topics are missing"
export HARDPOINT_DATADIR="$data"
"$hp" -c 'help for' | head -n 1 | grep -q '^for VAR in'
ok $? "help shows an installed topic"
"$hp" -c 'help -k "bump steer"' >out && grep -q '^plot ' out
ok $? "help -k finds a phrase that a topic wraps across lines (plot: 'its bump / steer')"
"$hp" -c 'preset' >out && [ "$(wc -l <out)" -ge 9 ] && "$hp" -c 'preset suv; show statics' >/dev/null
ok $? "the presets list and load"
sed -n '1,/^optimize/p' "$data/studies/family.hp" | grep -v '^optimize' >study.hp
"$hp" -f study.hp >/dev/null
ok $? "an installed study's set-up (up to its optimization) runs"
echo "1..$n"
[ "$failed" -eq 0 ]
