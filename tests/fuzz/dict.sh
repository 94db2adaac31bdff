#!/bin/sh
# dict.sh - a libFuzzer/AFL++ dictionary of hardpoint's words, from its
# registries and tables, so that it follows them:
#
#   tests/fuzz/dict.sh WORDS [SRCDIR] >hardpoint.dict
#
# WORDS is the program tests/fuzz/words (built by make check, or `make
# tests/fuzz/words`): every command and alias and the words of its usage,
# every setting and its choices, every hard point (and POINT.x/.y/.z),
# metric, characteristic and CSV column, topology and preset.  From the
# sources in SRCDIR (default: this tree): every keyword and option of the
# choice and option tables of src/cmd and src/engine (struct choice,
# struct optdef).  Then the special paths a reader must refuse (/dev/zero,
# /dev/stdin, directories, ...), the harness's special files (a FIFO, a
# directory, symlinks to devices and to themselves, a file past the size
# limit, one with a long line: fuzz-hardpoint.c), the language's own
# tokens and numbers at the edges of the grammar.  One entry a line, as
# both fuzzers read it; entries of printable ASCII only, at most 40 bytes.
set -e
words=${1:?usage: dict.sh WORDS [SRCDIR]}
src=${2:-$(cd "$(dirname "$0")/../.." && pwd)}
{
	"$words"
	awk '/struct (choice|optdef) [A-Za-z_0-9]+\[\][^=]*=/ { inside = 1 }
		inside { s = $0
			while (match(s, /"([^"\\]|\\.)*"/)) { print substr(s, RSTART + 1, RLENGTH - 2); s = substr(s, RSTART + RLENGTH) } }
		inside && /};/ { inside = 0 }' "$src"/src/cmd/*.c "$src"/src/engine/*.c
	# paths no reader may read: devices, a FIFO, directories, loops
	printf '%s\n' /dev/zero /dev/null /dev/stdin /dev/stdout /dev/stderr /dev/full /dev/tty /dev/urandom \
		/proc/self/fd/0 /proc/self/mem /etc/passwd /tmp / . .. ./ '../x' '~' 'a b' 'x.hp' 'x.csv'
	# the harness's scratch entries (fuzz-hardpoint.c, special[])
	printf '%s\n' fifo dir zero null full tty loop big long nul bom.csv
	# the language, and numbers at its edges
	printf '%s\n' for in '=' '{' '}' '$' '${' '$$' ';' '#' '"' "'" '\' '+-' '-' '--' \
		1e6 -1e6 1e-6 1e-310 1e308 1e400 -0 0x10 nan inf -inf 1e9 4096 10000 1000000 9007199254740991
} | LC_ALL=C grep -v '^$' | LC_ALL=C grep -v '[^ -~]' | LC_ALL=C grep -v '^.\{41,\}$' | LC_ALL=C sort -u |
	sed 's/\\/\\\\/g; s/"/\\"/g; s/.*/"&"/'
