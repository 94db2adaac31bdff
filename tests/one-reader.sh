#!/bin/sh
# one-reader.sh - every file hardpoint reads goes through the checked
# reader (src/cmd/reader.c): no other source in src/ opens a file for
# reading or reads one (tests/one-reader.awk says what counts).  The
# checker is checked too: the reader itself, and each of a set of
# snippets that read a file in the obvious ways, must be flagged; writes,
# comments and strings must not.  Prints TAP.
#
# Environment (Makefile.am): srcdir.

: "${srcdir:?srcdir must name the source tree}"
. "${srcdir:-.}/tests/tap.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/one-reader.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT HUP INT TERM
cd "$srcdir" || exit 1

# What may stay: descriptor 0 given /dev/null at start when it was closed
# (reading it gives end of file at once; main.c), and the gnuplot pipes'
# reads (plot.c: what gnuplot prints, from pipes it made).
ALLOW='src/ui/main.c:open("/dev/null",fd==0?O_RDONLY:O_WRONLY)'
READS=src/cmd/plot.c
check() { awk -v ALLOW="$ALLOW" -v READS="$READS" -f tests/one-reader.awk "$@"; }

sources=$(find src -name '*.[ch]' ! -path src/cmd/reader.c | sort)
[ -n "$sources" ] && [ -f src/cmd/reader.c ]
ok $? "the sources and the reader are there"
check $sources >"$tmp/found"
ok $? "no source but src/cmd/reader.c opens or reads a file ($(echo $sources | wc -w) files)"
[ -s "$tmp/found" ] && diag "$tmp/found"
check src/cmd/reader.c >"$tmp/reader" 2>&1
[ $? -ne 0 ] && grep -q 'open without O_WRONLY' "$tmp/reader" && grep -q 'fdopen' "$tmp/reader"
ok $? "the checker sees the reader's own open and fdopen"

# Each snippet reads a file and must be flagged.
n_bad=0
bad() {
	n_bad=$((n_bad + 1))
	printf '%s\n' "$2" >"$tmp/bad-$n_bad.c"
	check "$tmp/bad-$n_bad.c" >"$tmp/out" 2>&1
	[ $? -ne 0 ] && [ -s "$tmp/out" ]
	ok $? "flagged: $1"
}
bad 'fopen "r"' 'FILE *f = fopen(path, "r");'
bad 'fopen "rb"' 'FILE *f = fopen(path, "rb");'
bad 'fopen "r+"' 'FILE *f = fopen(path, "r+");'
bad 'fopen "w+"' 'FILE *f = fopen(path, "w+");'
bad 'fopen with a variable mode' 'FILE *f = fopen(path, mode);'
bad 'fopen over lines' 'FILE *f = fopen(
	path,
	"r");'
bad 'fopen with space before (' 'FILE *f = fopen  (path, "r");'
bad 'fopen64' 'FILE *f = fopen64(path, "r");'
bad 'freopen' 'freopen(path, "w", stdout);'
bad 'fdopen "r"' 'FILE *f = fdopen(fd, "r");'
bad 'popen "r"' 'FILE *f = popen("cat x", "r");'
bad 'fmemopen' 'FILE *f = fmemopen(buf, n, "r");'
bad 'open O_RDONLY' 'int fd = open(path, O_RDONLY);'
bad 'open O_RDONLY with other flags' 'int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);'
bad 'open 0' 'int fd = open(path, 0);'
bad 'open O_RDWR' 'int fd = open(path, O_RDWR | O_CREAT, 0600);'
bad 'open with the flags in a variable' 'int fl = O_RDONLY; int fd = open(path, fl);'
bad 'open with a variable that adds O_WRONLY' 'int fl = O_RDONLY; int fd = open(path, fl | O_WRONLY);'
bad 'open over lines' 'int fd = open(path,
	O_RDONLY);'
bad 'openat' 'int fd = openat(AT_FDCWD, path, O_RDONLY);'
bad 'open64' 'int fd = open64(path, O_RDONLY);'
bad 'a pointer to fopen' 'FILE *(*op)(const char *, const char *) = fopen; op(path, "r");'
bad 'a macro for fopen' '#define OPEN fopen
FILE *f = OPEN(path, "r");'
bad 'a macro for open' '#define OPEN(p) open(p, O_RDONLY)'
bad 'read_history' 'read_history(path);'
bad 'history_truncate_file' 'history_truncate_file(path, 10);'
bad 'fgets' 'while (fgets(line, sizeof line, f)) n++;'
bad 'fread' 'n = fread(buf, 1, sizeof buf, f);'
bad 'getline' 'n = getline(&line, &cap, f);'
bad 'read' 'n = read(fd, buf, sizeof buf);'
bad 'getc' 'c = getc(f);'
bad 'mmap' 'p = mmap(NULL, n, PROT_READ, MAP_PRIVATE, fd, 0);'
bad 'syscall' 'fd = syscall(SYS_open, path, 0);'
bad 'tmpfile' 'FILE *f = tmpfile();'

# Each snippet writes, or only mentions a reader in a comment or a string.
n_good=0
good() {
	n_good=$((n_good + 1))
	printf '%s\n' "$2" >"$tmp/good-$n_good.c"
	check "$tmp/good-$n_good.c" >"$tmp/out" 2>&1
	ok $? "not flagged: $1"
	[ -s "$tmp/out" ] && diag "$tmp/out"
}
good 'fopen "w"' 'FILE *f = fopen(path, "w");'
good 'fopen "ab"' 'FILE *f = fopen(path, "ab");'
good 'fdopen "w"' 'FILE *f = fdopen(fd, "w");'
good 'open O_WRONLY' 'int fd = open(path, O_WRONLY | O_CREAT | O_EXCL, 0600);'
good 'open of a directory' 'int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);'
good 'a comment' '/* fopen(path, "r"); open(path, O_RDONLY); */ int x;'
good 'a line comment' 'int x; // fd = open(path, O_RDONLY); fgets(b, n, f);'
good 'a string' 'puts("cannot open: read(fd) and fopen(p, \"r\") failed");'
good 'members of those names' 'p->open[0] = s.read + q.fopen;'

echo "1..$n"
[ "$failed" -eq 0 ]
