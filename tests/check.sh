#!/bin/sh
# tests/check.sh - plausibility warnings through the program, as TAP.
#
# The issue's case (a ball joint typed above the strut top mount) warns
# at once, on standard error, naming the points, with exit status 0 and
# standard output untouched; `check` lists every warning; a warning the
# design already had is not repeated; undo and redo are changes too; in a
# command file the warning is located file:line:; `load` of a bad design
# warns once, at the load; every built-in preset passes every check.
# The checks themselves are tested against hand calculations in
# tests/unit/test-sanity.c.  Environment (Makefile.am): HARDPOINT, srcdir.

: "${HARDPOINT:?HARDPOINT must name the program}"
. "${srcdir:-.}/tests/tap.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/check-test.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' HUP INT TERM
cd "$tmp" || exit 1

hp() { "$HARDPOINT" -q "$@" </dev/null; }
lines() { wc -l < "$1" | tr -d ' '; }
first() { head -c "${2:-200}" "$1" | tr '\n' ' '; }
up='point A 503.46 687.25 900'

rc=0; hp -c "$up" >out 2>err || rc=$?
ok "$([ $rc -eq 0 ] && [ ! -s out ]; echo $?)" "a ball joint above the top mount: exit 0, nothing on stdout"
ok "$([ "$(lines err)" -eq 4 ] && [ "$(grep -c '^-c:1: warning: ' err)" -eq 4 ]; echo $?)" \
	"four warnings on stderr, located at the -c ($(first err 120))"
ok "$(grep -q 'lower ball joint A (z 900.0 mm) is above the upper end of the steering axis C0' err &&
	grep -q 'caster 135.6 deg .*steering axis A-C0.*(check caster)' err &&
	grep -q 'kingpin inclination 104.8 deg' err && grep -q 'scrub radius 3538.4 mm' err; echo $?)" \
	"the warnings name the points and the checks"

rc=0; hp -c "$up" -c check >out 2>err || rc=$?
ok "$([ $rc -eq 0 ] && grep -q '^4 plausibility warnings' out &&
	[ "$(grep -c '^  [a-z-]* *\[A, C0' out)" -eq 4 ]; echo $?)" "check lists all four with their points ($(first out 160))"
rc=0; hp -c "$up" -c 'move A 0 0 1' -c 'set radius 310' >out 2>err || rc=$?
ok "$([ $rc -eq 0 ] && [ "$(lines err)" -eq 4 ]; echo $?)" "warnings the design already has are not repeated ($(lines err) lines)"
rc=0; hp -c "$up" -c undo -c check -c redo >out 2>err || rc=$?
ok "$([ $rc -eq 0 ] && grep -q '^no plausibility warnings' out && [ "$(grep -c '^-c:4: warning' err)" -eq 4 ]; echo $?)" \
	"undo clears them, redo brings them back, as a change ($(grep -c warning err) warnings)"

printf 'echo start\n%s\ncheck\n' "$up" > study.hp
rc=0; hp -f study.hp >out 2>err || rc=$?
ok "$([ $rc -eq 0 ] && [ "$(grep -c '^study.hp:2: warning: ' err)" -eq 4 ] && grep -q '^4 plausibility' out; echo $?)" \
	"in a command file the warning says file:line ($(first err 80))"
hp -c "$up" -c 'save bad.hp' 2>/dev/null
rc=0; hp -c 'load bad.hp' >out 2>err || rc=$?
ok "$([ $rc -eq 0 ] && [ "$(lines err)" -eq 4 ] && [ "$(grep -c '^-c:1: warning: ' err)" -eq 4 ]; echo $?)" \
	"load of an implausible design warns once, at the load ($(first err 80))"

for p in $(hp -c preset | awk '{ print $1 }'); do
	rc=0; hp -c "preset $p" -c check >out 2>err || rc=$?
	ok "$([ $rc -eq 0 ] && [ ! -s err ] && grep -q '^no plausibility warnings' out; echo $?)" \
		"preset $p passes every check ($(first err 120))"
done
# The 405's strut points read as a wishbone (type ... keep, no equivalent
# built): C (on the strut) is now the
# upper ball joint, and the axis A-C leans in by atan(103.59 / 212.468)
# = 26.0 deg (y 687.25 -> 583.66, z 191.5 -> 403.968).
rc=0; hp -c 'type wishbone keep' >out 2>err || rc=$?
ok "$([ $rc -eq 0 ] && [ "$(lines err)" -eq 1 ] && grep -q 'kingpin inclination 26.0 deg .*(steering axis A-C)' err; echo $?)" \
	"the 405's points as a wishbone: KPI 26 deg about A-C ($(first err))"
echo "1..$n"
