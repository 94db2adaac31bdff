#!/bin/sh
# cycles.sh - the layers of src/ and the cycles of its graphs.
#
# src/ has four folders, one per layer, from the bottom: engine, numeric,
# cmd, ui (docs/DESIGN.md).  Three graphs are read:
#   include: header -> header it includes (`#include "x.h"`);
#   module:  x -> y when x.c or x.h includes y.h (x.c and x.h are module x);
#   call:    x -> y when the code of x.o calls (or takes the address of) a
#            function that y.o defines, read from the objects' relocations
#            (readelf), so a call through a header of another name counts.
#            A table of function pointers (the command table, the kinds'
#            registry) is data, not a call.
# Each graph must have no cycle (a strongly connected set of two or more
# nodes, or a node with a loop), and every edge must point to the same
# folder or one below.  Files outside src/engine/ reach the engine through
# its one face, engine.h, only.  docs/DESIGN.md's map names every folder,
# and every source file is in a folder it names.
#
# A cycle still being broken may be listed in KNOWN with the work that
# breaks it: it is a TODO (an expected failure) until it is gone, and the
# test fails once it is gone and still listed, so the list only shrinks.
#
# Environment (Makefile.am): srcdir; the objects are read from the build
# tree, the current directory (the call graph is skipped when unbuilt).

: "${srcdir:?srcdir must name the source tree}"
. "${srcdir:-.}/tests/tap.sh"

# "graph: members|why" of each cycle not broken yet, '|'-separated.
KNOWN=''
LAYERS='engine numeric cmd ui'

tmp=$(mktemp -d "${TMPDIR:-/tmp}/cycles.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT HUP INT TERM

# "FILE FOLDER" of every source file, by base name (base names are unique).
for d in $LAYERS; do
	for f in "$srcdir/src/$d"/*.[ch]; do
		[ -e "$f" ] && echo "${f##*/} $d"
	done
done >"$tmp/files"
dups=$(awk '{ print $1 }' "$tmp/files" | sort | uniq -d | tr '\n' ' ')
[ -z "$dups" ]
ok $? "every source file's base name is unique across the folders${dups:+ (not: $dups)}"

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
	}' "$srcdir"/src/*/*.c "$srcdir"/src/*/*.h | sort -u
}

# The call graph of the built objects: module -> module.  An object is
# PREFIX-MODULE.o (automake names it after its library or program).
calls() {
	for o in src/*/*.o; do
		[ -e "$o" ] || continue
		m=${o##*/}
		m=${m%.o}
		m=${m#*-}
		nm --defined-only "$o" | awk -v m="$m" 'NF == 3 && $2 == "T" { print "D", m, $3 }'
		readelf -rW "$o" | awk -v m="$m" '
			/^Relocation section/ { sec = $3; gsub(/\047/, "", sec) }
			sec ~ /^\.rela\.text/ && NF >= 5 && $5 !~ /^\./ { s = $5; sub(/@.*/, "", s); print "U", m, s }'
	done | awk '$1 == "D" { def[$3] = $2; next } { n++; um[n] = $2; us[n] = $3 }
		END { for (i = 1; i <= n; i++) if ((us[i] in def) && def[us[i]] != um[i]) print um[i], def[us[i]] }' |
		sort -u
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

# The edges of a graph that point up a layer: "FROM (folder) -> TO (folder)".
upward() { # edges file, node naming: file | module
	awk -v naming="$2" -v layers="$LAYERS" '
	BEGIN { n = split(layers, l, " "); for (i = 1; i <= n; i++) rank[l[i]] = i }
	FILENAME == ARGV[1] { f = $1; folder[f] = $2; if (naming == "module") { sub(/\.[ch]$/, "", f); folder[f] = $2 } next }
	($1 in folder) && ($2 in folder) && rank[folder[$2]] > rank[folder[$1]] {
		printf "%s (%s) -> %s (%s)\n", $1, folder[$1], $2, folder[$2] }' "$tmp/files" "$1"
}

if [ -n "$(ls src/*/*.o 2>/dev/null)" ] && command -v readelf >/dev/null && command -v nm >/dev/null; then
	graphs='include module call'
else
	graphs='include module'
	skip "the call graph needs the built objects in src/*/ and readelf and nm"
fi
for g in $graphs; do
	case $g in
	call) calls >"$tmp/$g.edges" ;;
	*) edges $g >"$tmp/$g.edges" ;;
	esac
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
	naming=module
	[ $g = include ] && naming=file
	upward "$tmp/$g.edges" $naming >"$tmp/$g.up"
	[ ! -s "$tmp/$g.up" ]
	ok $? "every $g edge points to its own folder or one below ($LAYERS, bottom first)"
	sed 's/^/# up: /' "$tmp/$g.up"
done

# Every known cycle is still there (else drop it from KNOWN).
[ -z "$KNOWN" ] || echo "$KNOWN" | tr '|' '\n' | paste - - | while IFS="$(printf '\t')" read -r k _; do
	g=${k%%:*}
	grep -qx "${k#*: }" "$tmp/$g.cycles"
	echo "$? $k"
done >"$tmp/known"
: >>"$tmp/known"
while read -r st k; do
	ok "$st" "the known cycle '$k' is still there (else drop it from KNOWN)"
done <"$tmp/known"

# Outside the engine, the engine is engine.h: no other engine header is
# included by name (tests of the engine's insides may, in tests/unit/).
bad=""
engine_h=$(awk '$2 == "engine" && $1 ~ /\.h$/ && $1 != "engine.h" { print $1 }' "$tmp/files")
for f in "$srcdir"/src/numeric/*.[ch] "$srcdir"/src/cmd/*.[ch] "$srcdir"/src/ui/*.[ch] \
	"$srcdir"/bench/*.[ch] "$srcdir"/tests/fuzz/*.c; do
	for h in $(sed -n 's/^[ \t]*#[ \t]*include[ \t]*"\([^"]*\)".*/\1/p' "$f"); do
		echo "$engine_h" | grep -qx "$h" && bad="$bad ${f##*/}:$h"
	done
done
[ -z "$bad" ]
ok $? "outside src/engine/ the engine is included as engine.h only${bad:+ (not:$bad)}"

# docs/DESIGN.md's map names each folder, and no source file is outside them.
sed -n '/^## 1\./,/^## 2\./p' "$srcdir/docs/DESIGN.md" >"$tmp/map"
for d in $LAYERS; do
	grep -q "src/$d/" "$tmp/map"
	ok $? "docs/DESIGN.md's map names src/$d/"
done
stray=$(ls "$srcdir"/src/*.[ch] 2>/dev/null | sed 's|.*/src/||' | tr '\n' ' ')
for d in "$srcdir"/src/*/; do
	d=${d%/}
	d=${d##*/}
	echo " $LAYERS " | grep -q " $d " || stray="$stray$d/ "
done
[ -z "$stray" ]
ok $? "every source file is in a folder the map names${stray:+ (not: $stray)}"

echo "1..$n"
