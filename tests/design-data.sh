#!/bin/sh
# design-data.sh - a design file is data, as a user meets it: a received
# design that tries to write a file, read another file or start a program
# is refused through every entry that builds a design from a file (load,
# compare FILE, diff FILE, plot ... with FILE), in one line naming the file
# and line, and nothing is written, read or started.  -f and source keep
# full power.  tests/unit/test-design-data checks every command of the table.
#
# Environment (Makefile.am): HARDPOINT, srcdir.

: "${HARDPOINT:?HARDPOINT must name the program}" "${srcdir:?srcdir must name the source tree}"
. "${srcdir:-.}/tests/tap.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/design-data.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT HUP INT TERM
cd "$tmp" || exit 1
# A gnuplot that only says it was started.
printf '#!/bin/sh\ntouch "%s/started"\ncat >/dev/null\n' "$tmp" >fake-gnuplot
chmod +x fake-gnuplot
HARDPOINT_GNUPLOT=$tmp/fake-gnuplot
export HARDPOINT_GNUPLOT
hp() { timeout 60 "$HARDPOINT" "$@"; }

# attack NAME LINE: a design file evil.hp whose second line is LINE
attack() {
	printf 'preset peugeot405\n%s\nmove A 0 0 -50\n' "$2" >evil.hp
	for entry in 'load evil.hp' 'compare evil.hp' 'diff evil.hp' 'plot camber with evil.hp' \
		'plot geometry side with evil.hp'; do
		rm -f victim* started
		hp -q -k -c "term dumb; $entry; show A" >out 2>err
		rc=$?
		[ $rc -eq 1 ] && [ "$(wc -l <err)" -eq 1 ] &&
			grep -q "^evil.hp:2: '$1' is not allowed in a design file" err &&
			[ ! -e victim ] && [ ! -e victim.csv ] && [ ! -e victim.png ] && [ ! -e started ] &&
			grep -q "191.500" out
		ok $? "$entry: '$2' is refused at evil.hp:2, nothing written or started, the design kept"
	done
}

attack save 'save victim'
attack export 'sweep travel; export csv victim.csv'
attack export 'export points victim'
attack term 'term png victim.png; plot camber'
attack plot 'plot camber'
attack import 'import points /etc/passwd'
attack dynamics 'dynamics csv /dev/zero'
attack source 'source /dev/stdin'
attack quit 'quit force'

# A design that a command file loads: its own lines are data too.
printf 'preset peugeot405\nsave victim\n' >evil.hp
printf 'load evil.hp\n' >study.hp
hp -q -f study.hp >out 2>err
[ $? -eq 1 ] && [ ! -e victim ] && grep -q "^evil.hp:2: 'save' is not allowed" err
ok $? "-f study.hp that loads evil.hp: evil.hp's save is refused"

# -f and source run programs: every command.
printf 'preset peugeot405\nsave victim\n' >trusted.hp
hp -q -f trusted.hp 2>err && [ -s victim ]
ok $? "-f FILE may save: a file the user runs is a program"
rm -f victim
hp -q -c 'source trusted.hp' 2>err && [ -s victim ]
ok $? "source FILE may save"
rm -f victim

# A saved design loads back: every line save writes is data.
hp -q -c 'preset sports; free A 5; constrain rc-height > 40; target perfect 10 30; save full.hp' &&
	hp -q -c 'load full.hp; save again.hp' 2>err && cmp -s full.hp again.hp
ok $? "a saved design with free points, constraints and a target loads as data"

echo "1..$n"
[ "$failed" -eq 0 ]
