# one-reader.awk - find what opens a file for reading in C sources.
#
# Prints "FILE:LINE: WHY" for each place in the files given that opens a
# file for reading, or reads from one, outside the checked reader
# (src/cmd/reader.c, which tests/one-reader.sh does not pass), and exits 1
# if there is any.  Comments are ignored; string literals are text, not
# code.  What it flags:
#
#   - fopen, fopen64, fdopen, fmemopen, popen: unless the mode, the last
#     argument, is a string literal of writing only ("w", "a", "wb", "we",
#     ...: no 'r', no '+');
#   - open, open64, openat, openat64, openat2: unless the flags say
#     O_WRONLY (and neither O_RDONLY nor O_RDWR), or O_DIRECTORY (a
#     directory, which cannot be read as a file);
#   - O_RDONLY and O_RDWR anywhere else (a flags variable built apart);
#   - freopen, tmpfile, mmap, syscall, name_to_handle_at,
#     open_by_handle_at, readline's read_history, read_history_range and
#     history_truncate_file (which reads the file), always;
#   - the functions that read a stream or a descriptor (fgets, getline,
#     getdelim, fread, fscanf, vfscanf, getc, fgetc, getc_unlocked,
#     fgetc_unlocked, read, pread, readv, preadv): unless the file is one
#     of READS (a comma-separated list of paths: the gnuplot pipe's code);
#   - any of these names that is not called where it stands (taken as a
#     function pointer, or renamed by a macro: #define OPEN fopen).
#
# ALLOW is a list, separated by "|", of FILE:CALL where CALL is a call's
# text with its white space removed, as `open("/dev/null",fd==0?O_RDONLY:O_WRONLY)`.
#
# Usage: awk -v ALLOW='...' -v READS='...' -f one-reader.awk FILE...

function flag(why, at) {
	printf "%s:%d: %s\n", cur, line_of(at), why
	bad = 1
}

function line_of(at,    k) {
	for (k = nl; k > 1 && lstart[k] > at; k--)
		;
	return k
}

# Strip one line, carrying the state (st: 0 code, 1 comment, 3 string, 4
# character) from the line before: cl is the line with comments as
# spaces, bl the same with the insides of literals as spaces too.
function strip(text,    i, n, c, d) {
	n = length(text)
	cl = ""; bl = ""
	if (st == 2)
		st = 0
	for (i = 1; i <= n; i++) {
		c = substr(text, i, 1)
		d = substr(text, i + 1, 1)
		if (st == 0) {
			if (c == "/" && d == "*") { st = 1; cl = cl "  "; bl = bl "  "; i++; continue }
			if (c == "/" && d == "/") { st = 2; cl = cl sprintf("%*s", n - i + 1, ""); bl = cl; break }
			if (c == "\"") st = 3
			else if (c == "'") st = 4
			cl = cl c; bl = bl c
		} else if (st == 1) {
			if (c == "*" && d == "/") { st = 0; cl = cl "  "; bl = bl "  "; i++; continue }
			cl = cl " "; bl = bl " "
		} else {
			if (c == "\\") { cl = cl c d; bl = bl "  "; i++; continue }
			if ((st == 3 && c == "\"") || (st == 4 && c == "'")) { st = 0; bl = bl c }
			else bl = bl " "
			cl = cl c
		}
	}
}

# The argument text of the call whose '(' is at p in bare (the text of code
# between the parentheses); call_end is where it ends.
function args_at(p,    depth, k, n, c) {
	depth = 0
	n = length(bare)
	for (k = p; k <= n; k++) {
		c = substr(bare, k, 1)
		if (c == "(") depth++
		else if (c == ")" && --depth == 0) {
			call_end = k
			return substr(code, p + 1, k - p - 1)
		}
	}
	call_end = n
	return substr(code, p + 1)
}

function squeeze(s) {
	gsub(/[ \t\n]+/, "", s)
	return s
}

function has_word(s, w) {
	return s ~ ("(^|[^A-Za-z0-9_])" w "([^A-Za-z0-9_]|$)")
}

function allowed(call,    k, n, parts) {
	n = split(ALLOW, parts, "|")
	for (k = 1; k <= n; k++)
		if (parts[k] == cur ":" call)
			return 1
	return 0
}

function reads_here(    k, n, parts) {
	n = split(READS, parts, ",")
	for (k = 1; k <= n; k++)
		if (parts[k] == cur)
			return 1
	return 0
}

# The mode argument of a stdio open: a literal of writing only?
function write_mode(a,    m) {
	m = a
	sub(/.*,[ \t\n]*/, "", m)
	sub(/[ \t\n]*$/, "", m)
	return m ~ /^"[wa][bcemx]*"$/
}

function keep(at) {
	ok_from[++nok] = at
	ok_to[nok] = call_end
}

function check(name, at, p,    a) {
	a = args_at(p)
	if (allowed(name "(" squeeze(a) ")")) {
		keep(at)
	} else if (name ~ /^(fopen|fopen64|fdopen|fmemopen|popen)$/) {
		if (!write_mode(a))
			flag(name " opens for reading (its mode is not a literal \"w\" or \"a\")", at)
	} else if (name ~ /^(open|open64|openat|openat64|openat2)$/) {
		if (has_word(a, "O_DIRECTORY") ||
		    (has_word(a, "O_WRONLY") && !has_word(a, "O_RDONLY") && !has_word(a, "O_RDWR")))
			keep(at)
		else
			flag(name " without O_WRONLY opens for reading", at)
	} else if (name ~ READERS) {
		if (!reads_here())
			flag(name " reads a file outside the checked reader", at)
	} else {
		flag(name " reads a file", at)
	}
}

function inside_ok(at,    k) {
	for (k = 1; k <= nok; k++)
		if (at >= ok_from[k] && at <= ok_to[k])
			return 1
	return 0
}

# The names on line i of the file, at their places in bare.
function scan_line(i,    rest, off, name, at, nlen, after, before) {
	rest = bareL[i]
	off = lstart[i] - 1
	while (match(rest, /[A-Za-z_][A-Za-z0-9_]*/)) {
		name = substr(rest, RSTART, RLENGTH)
		at = off + RSTART
		nlen = RLENGTH
		before = substr(rest, 1, RSTART - 1)
		rest = substr(rest, RSTART + RLENGTH)
		off = at + nlen - 1
		if (name == "O_RDONLY" || name == "O_RDWR") {
			fl_at[++nflag] = at
			fl_name[nflag] = name
			continue
		}
		if (name !~ NAMES)
			continue
		if (before ~ /(\.|->)[ \t]*$/)
			continue # a member of that name
		after = substr(bare, at + nlen, 200)
		if (!match(after, /^[ \t\n]*\(/)) {
			flag(name " named but not called here (a pointer to it, or a macro)", at)
			continue
		}
		check(name, at, at + nlen + RLENGTH - 1)
	}
}

function finish(    i, k) {
	if (nl == 0)
		return
	nok = 0
	nflag = 0
	for (i = 1; i <= nl; i++)
		scan_line(i)
	for (k = 1; k <= nflag; k++)
		if (!inside_ok(fl_at[k]))
			flag(fl_name[k] " outside a write-only or directory open", fl_at[k])
	nl = 0
	code = bare = ""
	st = 0
}

BEGIN {
	READERS = "^(fgets|getline|getdelim|fread|fscanf|vfscanf|getc|fgetc|getc_unlocked|fgetc_unlocked|" \
	          "read|pread|readv|preadv)$"
	NAMES = "^(fopen|fopen64|fdopen|fmemopen|popen|freopen|freopen64|tmpfile|tmpfile64|mmap|mmap64|" \
	        "syscall|open|open64|openat|openat64|openat2|name_to_handle_at|open_by_handle_at|" \
	        "read_history|read_history_range|history_truncate_file|" \
	        "fgets|getline|getdelim|fread|fscanf|vfscanf|getc|fgetc|getc_unlocked|fgetc_unlocked|" \
	        "read|pread|readv|preadv)$"
}
FNR == 1 { finish(); cur = FILENAME }
{
	strip($0)
	lstart[++nl] = length(code) + 1
	bareL[nl] = bl
	code = code cl "\n"
	bare = bare bl "\n"
}
END { finish(); exit bad }
