#!/bin/sh
# dict.sh - a libFuzzer/AFL++ dictionary of hardpoint's words, from the
# program itself (so it follows the tables it is built from):
#
#   tests/fuzz/dict.sh HARDPOINT >hardpoint.dict
#
# Commands (help), settings and their values (show params), every word of
# every preset's saved design (point names, characteristics of weight and
# desired, types, setting values) and the presets' names, the plot quantities and
# the CSV columns (characteristic names), plus the language's own tokens
# and a few numbers at the edges of the grammar (the presets' own numbers
# are left out: the fuzzer finds numbers well by itself).
# One "word" a line, as both fuzzers read it.
set -e
hp=${1:?usage: dict.sh HARDPOINT}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/dict.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
{
	"$hp" -q -c help | awk '/^  [a-z]/ { print $1 }'
	"$hp" -q -c 'show params' | awk '{ print $1; print $2 }'
	"$hp" -q -c preset | awk '{ print $1 }'
	for p in $("$hp" -q -c preset | awk '{ print $1 }'); do
		"$hp" -q -c "preset $p; save d.hp" && tr -s ' \t' '\n\n' <d.hp
	done
	"$hp" -q -c 'sweep travel -10 10 10; export csv -' | grep '^travel_mm,' | tr ',' '\n' |
		sed 's/_\(mm\|deg\|pct\|n_per_mm\|deg_per_mm\)$//'
	printf '%s\n' for in '{' '}' '$' '${' ';' '#' all travel rack grid roll table lock bump inner \
		points csv png svg text append with - on off '+x' '-x' '+y' '-y' 1e6 -1e6 1e-310 0x10 nan inf
} | grep -v '^$' | grep -v '^#' | grep -v '^[-+0-9.]*$' | sort -u | awk '
	length($0) <= 40 { gsub(/\\/, "\\\\"); gsub(/"/, "\\\""); printf "\"%s\"\n", $0 }'
