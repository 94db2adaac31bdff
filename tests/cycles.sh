#!/bin/sh
# cycles.sh - the include graph and the module graph of src/ have no cycles.
#
# Reads the `#include "x.h"` lines of src/*.c and src/*.h.  The include
# graph has an edge from each header to each header it includes.  The
# module graph joins x.c and x.h into one module x, with an edge from x to
# y when x.c or x.h includes y.h.  A cycle is a set of two or more nodes
# that all reach each other (a strongly connected component).  Each graph
# must have none.  A cycle still being broken is
# listed in KNOWN below with the work that breaks it: it is reported as a
# TODO (an expected failure) until it is gone, and the test fails once it
# is gone and still listed, so the list only shrinks.
#
# Also the engine stays below the command layer: no source of libengine.a
# (Makefile.am) includes a header of a module outside it.
#
# Environment (Makefile.am): srcdir.

: "${srcdir:?srcdir must name the source tree}"
. "${srcdir:-.}/tests/tap.sh"

# "graph: members|why" of each cycle not broken yet, '|'-separated; none
# today (the last, cost <-> design <-> metric, went with the cost split).
KNOWN=''

tmp=$(mktemp -d "${TMPDIR:-/tmp}/cycles.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT HUP INT TERM

# FROM TO lines: the includes of each file, by module name (or file name);
# only the headers of src/ count.
edges() { # $1 = module | include
	awk -v mode="$1" '
	function base(path) { sub(".*/", "", path); return path }
	BEGIN { for (i = 1; i < ARGC; i++) have[base(ARGV[i])] = 1 }
	FNR == 1 { f = base(FILENAME); m = f; sub(/\.[ch]$/, "", m); skip = mode == "include" && f !~ /\.h$/ }
	!skip && /^[ \t]*#[ \t]*include[ \t]*"/ {
		h = $0; sub(/^[^"]*"/, "", h); sub(/".*/, "", h)
		if (!(h in have)) next
		if (mode == "include") { if (h != f) print f, h }
		else { t = h; sub(/\.h$/, "", t); if (t != m) print m, t }
	}' "$srcdir"/src/*.c "$srcdir"/src/*.h | sort -u
}

# The cycles of an edge list, one per line, members sorted: Tarjan's
# strongly connected components of two or more nodes, or one with a loop.
cycles() {
	awk '
	function visit(v,   k, w, line) {
		index_[v] = low[v] = ++counter
		stack[++top] = v
		on[v] = 1
		for (k = 1; k <= nout[v]; k++) {
			w = out[v, k]
			if (!(w in index_)) {
				visit(w)
				if (low[w] < low[v]) low[v] = low[w]
			} else if (on[w] && index_[w] < low[v])
				low[v] = index_[w]
		}
		if (low[v] != index_[v])
			return
		line = ""
		do {
			w = stack[top--]
			on[w] = 0
			line = line " " w
		} while (w != v)
		if (line != " " v || self[v])
			print substr(line, 2)
	}
	{ node[$1] = node[$2] = 1; out[$1, ++nout[$1]] = $2; if ($1 == $2) self[$1] = 1 }
	END { for (v in node) if (!(v in index_)) visit(v) }' | while read -r line; do
		echo "$line" | tr ' ' '\n' | sort | tr '\n' ' ' | sed 's/ $//'
		echo
	done | sort
}

for g in include module; do
	edges $g >"$tmp/$g.edges"
	[ -s "$tmp/$g.edges" ]
	ok $? "src/ has $g edges to check ($(wc -l <"$tmp/$g.edges") of them)"
	cycles <"$tmp/$g.edges" >"$tmp/$g.cycles"
	while read -r c; do
		why=$(echo "$KNOWN" | tr '|' '\n' | paste - - | awk -F '\t' -v k="$g: $c" '$1 == k { print $2 }')
		if [ -n "$why" ]; then
			n=$((n + 1))
			echo "not ok $n - no $g cycle: $c # TODO $why"
		else
			ok 1 "no $g cycle: $c"
			alt=$(echo "$c" | sed 's/ /\\|/g')
			grep "^\($alt\) \($alt\)\$" "$tmp/$g.edges" | sed 's/^/# edge: /'
		fi
	done <"$tmp/$g.cycles"
	[ -s "$tmp/$g.cycles" ] || ok 0 "the $g graph has no cycles"
done

# Every known cycle is still there (else drop it from KNOWN).
[ -z "$KNOWN" ] || echo "$KNOWN" | tr '|' '\n' | paste - - | while IFS="$(printf '\t')" read -r k _; do
	g=${k%%:*}
	grep -qx "${k#*: }" "$tmp/$g.cycles"
	echo "$? $k"
done >"$tmp/known"
while read -r st k; do
	ok "$st" "the known cycle '$k' is still there (else drop it from KNOWN)"
done <"$tmp/known"

# The engine includes only engine headers.
engine=$(sed -e ':a' -e '/\\$/N; s/\\\n//; ta' "$srcdir/Makefile.am" | grep '^libengine_a_SOURCES' |
	grep -o 'src/[a-z0-9_-]*\.[ch]' | sed 's|src/||' | sort -u)
bad=""
for f in $(echo "$engine" | grep '\.[ch]$'); do
	for h in $(sed -n 's/^[ \t]*#[ \t]*include[ \t]*"\([^"]*\)".*/\1/p' "$srcdir/src/$f"); do
		echo "$engine" | grep -qx "$h" || bad="$bad $f:$h"
	done
done
[ -z "$bad" ]
ok $? "the engine's sources include only engine headers${bad:+ (not:$bad)}"

# docs/DESIGN.md's architecture diagram names every source file of the
# engine in its engine rows and every other in the rows above: by name,
# or by its family ("cmd-*.c", "report*.c").
sed -n '/^## 1\. Architecture/,/^The cost is split/p' "$srcdir/docs/DESIGN.md" >"$tmp/diagram"
named() { # file, rows
	fam=${1%%-*}
	grep -qw -- "$1" "$2" || grep -qF -- "$fam-*.c" "$2" || grep -qF -- "${1%%[-.]*}*.c" "$2"
}
sed -n '/^engine/,$p' "$tmp/diagram" >"$tmp/engine-rows"
sed -n '1,/^engine/p' "$tmp/diagram" | sed '$d' >"$tmp/upper-rows"
all=$(sed -e ':a' -e '/\\$/N; s/\\\n//; ta' "$srcdir/Makefile.am" | grep -E '^(nodist_)?(libengine_a|libcmd_a|hardpoint|TUI)_SOURCES' |
	grep -o 'src/[a-z0-9_-]*\.c' | sed 's|src/||' | sort -u)
bad=""
for f in $all; do
	if echo "$engine" | grep -qx "$f"; then named "$f" "$tmp/engine-rows" || bad="$bad $f"
	else named "$f" "$tmp/upper-rows" || bad="$bad $f"; fi
done
[ -n "$all" ] && [ -z "$bad" ]
ok $? "docs/DESIGN.md's diagram names every source file in its layer${bad:+ (not:$bad)}"

echo "1..$n"
