#!/bin/sh
# compare.sh - the pose rates of this tree beside an older tree's, both
# built and run in the same run (`make bench`; docs/DESIGN.md, "Speed").
#
#   bench/compare.sh [REV]        REV: the base, 29e0c86 by default
#
# The base is exported from git (git archive, no worktree) into
# BENCH_OLD_DIR (default bench/old-REV under the build directory), built
# there once (its libraries only), and bench/poses.c is compiled against
# it; this tree's bench/poses is make's.  Then both run ROUNDS times
# (default 3), interleaved, and each figure is the best of its rounds:
# other processes only ever slow a run down.  With valgrind, each set is
# also counted in instructions per pose (callgrind, inside sweep_run),
# which the machine's load does not change.
#
# Environment (Makefile.am sets them): srcdir, builddir, CC, LINK_LIBS.
# Figures only: nothing here passes or fails, and without git or the
# base revision the comparison is skipped with a line that says so.

rev=${1:-29e0c86}
srcdir=${srcdir:-.}
builddir=${builddir:-.}
CC=${CC:-cc}
rounds=${ROUNDS:-3}
old=${BENCH_OLD_DIR:-$builddir/bench/old-$rev}
new=$builddir/bench/poses
tmp=$(mktemp -d "${TMPDIR:-/tmp}/hp-compare.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT HUP INT TERM

if ! git -C "$srcdir" rev-parse -q --verify "$rev^{commit}" >/dev/null 2>&1; then
	echo "pose rates against $rev: skipped (not a git checkout with $rev)"
	exit 0
fi

# --- the base, built once ---------------------------------------------------
if [ ! -f "$old/.built-$rev" ]; then
	echo "building $rev in $old (once; its log: $old.log)"
	rm -rf "$old" && mkdir -p "$old" &&
	git -C "$srcdir" archive "$rev" | tar -x -C "$old" &&
	(cd "$old" && ./bootstrap && ./configure -q && make libengine.a libcmd.a &&
	 { [ ! -f src/numeric/optim.c ] || make libnumeric.a; }) >"$old.log" 2>&1 || {
		echo "pose rates against $rev: skipped (the base does not build; see $old.log)"
		exit 0
	}
	touch "$old/.built-$rev"
fi
olibs="$old/libcmd.a"
[ -f "$old/libnumeric.a" ] && olibs="$olibs $old/libnumeric.a"
olibs="$olibs $old/libengine.a"
oinc="-I$old/src -I$old -include sweep.h" # a flat tree without engine.h
[ -d "$old/src/engine" ] && oinc="-I$old/src/cmd -I$old/src/numeric -I$old/src/engine -I$old"
# shellcheck disable=SC2086 # word lists
$CC -std=c11 -O2 -D_GNU_SOURCE $oinc -o "$old/poses" "$srcdir/bench/poses.c" $olibs $LINK_LIBS || {
	echo "pose rates against $rev: skipped (bench/poses.c does not build against it)"
	exit 0
}

# --- wall time: interleaved rounds, best of each -----------------------------
i=0
while [ "$i" -lt "$rounds" ]; do
	"$old/poses" | sed 's/^rate \([^ ]*\) [^ ]*/rate \1 base/' >>"$tmp/rates"
	"$new" >>"$tmp/rates"
	i=$((i + 1))
done

# --- instructions per pose ----------------------------------------------------
count() { # program preset set name
	valgrind --tool=callgrind --toggle-collect=sweep_run --callgrind-out-file=/dev/null \
		"$1" -n 2 "$2" ${3:+"$3"} >"$tmp/out" 2>"$tmp/err" || return
	n=$(awk '{print $4}' "$tmp/out")
	ir=$(sed -n 's/.*Collected : \([0-9]*\).*/\1/p' "$tmp/err")
	[ -n "$n" ] && [ -n "$ir" ] && echo "ir $2 $4 $((ir / n))" >>"$tmp/rates"
}
presets=$(awk '$1 == "rate" && $3 == "base" { print $2 }' "$tmp/rates" | sort -u)
if command -v valgrind >/dev/null 2>&1; then
	for p in $presets; do
		count "$old/poses" "$p" "" base
		for s in $(awk -v p="$p" '$1 == "rate" && $2 == p && $3 != "base" { print $3 }' "$tmp/rates" | sort -u); do
			count "$new" "$p" "$s" "$s"
		done
	done
fi

# --- the table ----------------------------------------------------------------
awk -v rev="$rev" '
function ratio(a, b) { return b > 0 ? sprintf("%5.2f", a / b) : "    -" }
function rate(p, s) { return (p SUBSEP s) in r ? sprintf("%6.2f", r[p, s] / 1e6) : "     -" }
function irs(p, s) { return (p SUBSEP s) in ir ? sprintf("%5d", ir[p, s]) : "    -" }
$1 == "rate" { k = $2 SUBSEP $3; if (!(k in r) || $4 > r[k]) r[k] = $4; if (!($2 in seen)) { seen[$2]; order[n++] = $2 } }
$1 == "ir" { ir[$2, $3] = $4 }
END {
	printf "pose rates, grid sweep (travel -80..80 by 2 x rack -60..60 by 2, 4941 poses), M poses/s,\n"
	printf "best of interleaved runs; ratio: this tree over %s built beside it (its whole, smaller table);\n", rev
	printf "ir: instructions per pose (callgrind, inside sweep_run)\n"
	printf "%-14s %8s %5s | %8s %5s %5s | %8s %5s %5s | %8s %5s\n", "preset", rev, "ir", "cost set", "ratio", "ir",
	       "full set", "ratio", "ir", "+loads", "ratio"
	slow = ""
	for (i = 0; i < n; i++) {
		p = order[i]
		printf "%-14s %8s %5s | %8s %5s %5s | %8s %5s %5s | %8s %5s\n", p, rate(p, "base"), irs(p, "base"),
		       rate(p, "cost"), ratio(r[p, "cost"], r[p, "base"]), irs(p, "cost"),
		       rate(p, "full"), ratio(r[p, "full"], r[p, "base"]), irs(p, "full"),
		       rate(p, "loads"), ((p SUBSEP "loads") in r) ? ratio(r[p, "loads"], r[p, "base"]) : "    -"
		if (slow == "" || r[p, "full"] < r[slow, "full"])
			slow = p
	}
	if (slow == "")
		exit
	c = r[slow, "cost"] / r[slow, "base"]; f = r[slow, "full"] / r[slow, "base"]
	printf "slowest preset (full set): %s: cost set %.2f (target >= 1.0%s), full set %.2f (target >= 0.85%s)\n",
	       slow, c, (c >= 1.0 ? "" : ", below"), f, (f >= 0.85 ? "" : ", below")
	if (!((slow SUBSEP "loads") in r))
		printf "(the full set with loads: no loads group yet; bench/poses.c BENCH_LOADS)\n"
}' "$tmp/rates"
