/* fuzz-hardpoint.c - the in-process fuzzing harness: the command
 * interpreter and the design-file loader.
 *
 * One entry point, LLVMFuzzerTestOneInput, for libFuzzer (clang
 * -fsanitize=fuzzer), for AFL++ persistent mode (afl-clang-fast
 * -fsanitize=fuzzer links AFL++'s own driver) and for driver.c, which runs
 * a corpus through it under ASan/UBSan in `make check`.
 *
 * The first byte of an input picks the mode: a byte 0 mod 4 runs the rest
 * as a command file on the default design (as -k -f would, going on after
 * errors); an odd byte loads the rest as a design file (as `load` does:
 * only the CMD_DATA commands run, and the first error stops it); a
 * byte 2 mod 4 imports the rest as a hard-point file into the default
 * design (as `import FILE` does): by its content, or, by the byte's upper
 * bits, as an Adams/Car subsystem, a Lotus table, an OptimumK CSV or a
 * plain table, and then exports it in that format and imports it again.
 * Either way the design it ends with must save into a text that loads back
 * to the same text (save -> load -> save byte-identical): if not, abort()
 * so the fuzzer records the input.
 *
 * Every input starts from a fresh session.  Its limits (session.h) keep
 * one input to microseconds: small sweeps and plots, a few optimizer
 * evaluations, a coarse cost grid in the designs it starts from (5 travel
 * steps by 3 rack nodes), no gnuplot, and files only by plain name in a scratch
 * directory, the working directory during an input and emptied after it:
 * every reader (reader.c) and every writer (save, export) checks the name
 * (session_check_path).  The scratch directory holds special entries that
 * every reader must refuse and every writer must leave alone (special[]: a
 * FIFO, a directory, symlinks to devices and to themselves, read-only
 * files past the size limit, with a long line, with a NUL byte, with a
 * byte-order mark); they are put back if an input changed them.  Nothing
 * touches the terminal: the session is not interactive and its output
 * goes nowhere, but a report that prints "nan" aborts (no report prints
 * NaN: '-' where there is no number), unless the input itself has the
 * word or may ask for help, whose text has it. */
#include <ctype.h>
#include <dirent.h>
#include <fcntl.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cmd.h"
#include "preset.h"
#include "serial.h"
#include "script.h"
#include "session.h"
#include "strbuf.h"

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
const char *__asan_default_options(void);

/* ASan's defaults, made for whole programs, cost a third of an input here:
 * a 256 MB quarantine of freed blocks (each allocation then touches fresh
 * pages) and 30-frame stacks recorded at every malloc and free.  A 16 MB
 * quarantine still holds the blocks freed during many inputs (an input
 * frees well under 1 MB), and 10 frames still name the caller; detection is
 * the same.  ASAN_OPTIONS overrides these. */
const char *__asan_default_options(void)
{
	return "quarantine_size_mb=16:malloc_context_size=10";
}

static struct design start;   /* the default design, built once */
static struct design blank;   /* the built-in defaults, for design files */
static struct design verified; /* the last design whose round trip passed */
static int have_verified;
static DIR *scratch_dir;      /* the scratch directory, open for emptying */
static char scratch[4096];
static int home = -1;         /* the directory to return to after an input */
static size_t out_bytes;      /* output is counted, not printed */

static int nan_allowed;        /* this input may print "nan" (see below) */

static void count(void *ctx, const char *text)
{
	(void)ctx;
	out_bytes += strlen(text);
}

/* The word nan (any case, "-nan" too) in text. */
static int has_nan(const char *text)
{
	for (const char *p = text; (p = strcasestr(p, "nan")) != NULL; p += 3)
		if ((p == text || !isalnum((unsigned char)p[-1])) && !isalnum((unsigned char)p[3]))
			return 1;
	return 0;
}

/* Reports: counted, and none prints NaN. */
static void count_out(void *ctx, const char *text)
{
	count(ctx, text);
	if (!nan_allowed && has_nan(text)) {
		fprintf(stderr, "a report printed nan:\n%s", text);
		abort();
	}
}

/* May the input print "nan" by itself: it has the word (echo nan, a
 * setting or a file with it), or a word that may be `help` (a prefix of
 * it, or ?), whose topics have the word in their text. */
static int input_may_print_nan(const uint8_t *data, size_t size)
{
	char w[8];
	size_t n = 0;

	for (size_t i = 0; i <= size; i++) {
		int c = i < size ? tolower(data[i]) : ' ';
		if (isalpha(c) || c == '?') {
			if (n < sizeof w - 1)
				w[n] = (char)c;
			n++;
			continue;
		}
		w[n < sizeof w - 1 ? n : sizeof w - 1] = '\0';
		if ((n > 0 && n <= 4 && strncmp(w, "help", n) == 0) || strcmp(w, "?") == 0)
			return 1;
		n = 0;
	}
	for (size_t i = 0; i + 3 <= size; i++)
		if (tolower(data[i]) == 'n' && tolower(data[i + 1]) == 'a' && tolower(data[i + 2]) == 'n')
			return 1;
	return 0;
}

static void fresh(struct session *s)
{
	session_init(s);
	s->sink.out = count_out;
	s->sink.err = count;
	s->keep_going = 1;
	s->limits = (struct session_limits){
		.rows = 16, .evals = 1, .loops = 256, .read_bytes = 1 << 16,
		.no_spawn = 1, .local_files = 1,
	};
}

/* The special entries of the scratch directory, which readers refuse
 * and writers leave alone (the dictionary, dict.sh, has their names). */
enum special_kind { SP_FIFO, SP_DIR, SP_LINK, SP_FILE };
#define TEXT(t) t, sizeof t - 1
static const struct special {
	const char *name;
	enum special_kind kind;
	const char *text;   /* SP_LINK: the target; SP_FILE: the start of the file */
	size_t len;         /* SP_FILE: the bytes of text */
	size_t size;        /* SP_FILE: its size (sparse past the text) */
} special[] = {
	{ "fifo", SP_FIFO, NULL, 0, 0 },
	{ "dir", SP_DIR, NULL, 0, 0 },
	{ "zero", SP_LINK, "/dev/zero", 0, 0 },
	{ "null", SP_LINK, "/dev/null", 0, 0 },
	{ "full", SP_LINK, "/dev/full", 0, 0 },
	{ "tty", SP_LINK, "/dev/tty", 0, 0 },
	{ "loop", SP_LINK, "loop", 0, 0 },
	{ "big", SP_FILE, TEXT("echo big\n"), 1 << 20 },         /* past the harness's read_bytes */
	{ "long", SP_FILE, TEXT("echo x"), 5000 },                 /* one line of 5000 bytes */
	{ "nul", SP_FILE, TEXT("echo a\0b\n"), 9 },
	{ "bom.csv", SP_FILE, TEXT("\xef\xbb\xbfname,x,y,z\r\nA,1,2,3\r\n"), 24 },
};
#define NSPECIAL (sizeof special / sizeof special[0])

static int is_special(const char *name)
{
	for (size_t i = 0; i < NSPECIAL; i++)
		if (strcmp(name, special[i].name) == 0)
			return 1;
	return 0;
}

/* A special file: its text, then 'x' to its size ("long"), or a hole
 * ("big"); read-only, so that save and export refuse it. */
static void make_file(const struct special *sp)
{
	int fd = open(sp->name, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
	char x[5000];

	if (fd < 0)
		return;
	(void)!write(fd, sp->text, sp->len);
	if (sp->size > sizeof x) {
		(void)!ftruncate(fd, (off_t)sp->size);
	} else if (sp->size > sp->len) {
		memset(x, 'x', sp->size - sp->len);
		(void)!write(fd, x, sp->size - sp->len);
	}
	fchmod(fd, 0444);
	close(fd);
}

/* Each special entry as it should be, put back if it is not. */
static void keep_specials(void)
{
	for (size_t i = 0; i < NSPECIAL; i++) {
		const struct special *sp = &special[i];
		struct stat st;
		int ok = lstat(sp->name, &st) == 0;
		switch (sp->kind) {
		case SP_FIFO: ok = ok && S_ISFIFO(st.st_mode); break;
		case SP_DIR: ok = ok && S_ISDIR(st.st_mode); break;
		case SP_LINK: ok = ok && S_ISLNK(st.st_mode); break;
		case SP_FILE: ok = ok && S_ISREG(st.st_mode) && (size_t)st.st_size == sp->size &&
		                   !(st.st_mode & 0222); break;
		}
		if (ok)
			continue;
		if (sp->kind == SP_DIR) {
			rmdir(sp->name);
			unlink(sp->name);
		} else {
			unlink(sp->name);
		}
		switch (sp->kind) {
		case SP_FIFO: mkfifo(sp->name, 0600); break;
		case SP_DIR: mkdir(sp->name, 0700); break;
		case SP_LINK: (void)!symlink(sp->text, sp->name); break;
		case SP_FILE: make_file(sp); break;
		}
	}
}

/* Remove what the input saved or exported (only plain names are allowed),
 * and keep the special entries.  The directory stays open: rewinding it
 * costs two system calls, opening and closing it five. */
static void empty_scratch(void)
{
	struct dirent *e;

	if (!scratch_dir)
		return;
	rewinddir(scratch_dir);
	while ((e = readdir(scratch_dir)) != NULL)
		if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..") && !is_special(e->d_name))
			unlink(e->d_name);
	keep_specials();
}

static void remove_scratch(void)
{
	if (chdir(scratch) == 0) {
		empty_scratch();
		for (size_t i = 0; i < NSPECIAL; i++)
			if (special[i].kind == SP_DIR)
				rmdir(special[i].name);
			else
				unlink(special[i].name);
		if (fchdir(home) == 0)
			rmdir(scratch);
	}
}

/* Where the scratch directory goes: $HP_FUZZ_TMPDIR, else a memory file
 * system (/dev/shm), where save's fsync costs nothing, else $TMPDIR or /tmp.
 * On a disk, the fsyncs of one save take milliseconds: most of an input. */
static const char *scratch_parent(void)
{
	const char *dir = getenv("HP_FUZZ_TMPDIR");

	if (dir && *dir)
		return dir;
	if (access("/dev/shm", W_OK | X_OK) == 0)
		return "/dev/shm";
	dir = getenv("TMPDIR");
	return dir && *dir ? dir : "/tmp";
}

/* A design to start inputs from: the built-in defaults, then text (a
 * preset), then a coarse cost grid.  The defaults' grid, 17 travel steps by
 * 13 rack nodes, made the cost, metrics, sensitivity and optimize of every
 * input evaluate 221 poses per cost: most of a campaign's time.  5 by 3
 * runs the same code; an input may still set a finer grid. */
static void start_design(struct design *d, const char *text)
{
	struct session s;

	fresh(&s);
	s.depth++;
	if ((text && script_run_text(&s, text, "preset") != 0) ||
	    script_run_text(&s, "set cost-step 40\nset cost-nodes 3\n", "harness") != 0)
		abort();
	*d = s.d;
	session_free(&s);
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
	(void)argc;
	(void)argv;
	snprintf(scratch, sizeof scratch, "%s/hp-fuzz.XXXXXX", scratch_parent());
	if (!mkdtemp(scratch) || (home = open(".", O_RDONLY | O_DIRECTORY | O_CLOEXEC)) < 0) {
		perror("hardpoint fuzz: scratch directory");
		exit(1);
	}
	atexit(remove_scratch);
	if (!(scratch_dir = opendir(scratch)) || chdir(scratch) != 0) {
		perror("hardpoint fuzz: scratch directory");
		exit(1);
	}
	keep_specials();
	if (fchdir(home) != 0)
		exit(1);
	start_design(&start, preset_find(PRESET_DEFAULT)->text);
	start_design(&blank, NULL);
	return 0;
}

static void saved_form(const struct design *d, struct strbuf *b)
{
	sb_init(b);
	design_write(d, b);
}

/* save -> load -> save must give the same text, and the load must work.
 * The check is a function of the design's bytes alone (design_write reads
 * only the design, and the load starts from design_init), so a design
 * byte-identical to the last one that passed passes again: many inputs end
 * on the default design, or on the one the input before ended on. */
static void check_round_trip(const struct design *d)
{
	struct session t;
	struct strbuf a, b;

	if (have_verified && memcmp(d, &verified, sizeof *d) == 0)
		return;
	saved_form(d, &a);
	fresh(&t);
	design_init(&t.d);
	t.depth++;
	t.keep_going = 0;
	if (script_run_text(&t, sb_str(&a), "saved") != 0) {
		fprintf(stderr, "saved design does not load:\n%s", sb_str(&a));
		abort();
	}
	saved_form(&t.d, &b);
	if (strcmp(sb_str(&a), sb_str(&b)) != 0) {
		fprintf(stderr, "save -> load -> save differs:\n%s---\n%s", sb_str(&a), sb_str(&b));
		abort();
	}
	sb_free(&a);
	sb_free(&b);
	session_free(&t);
	verified = *d;
	have_verified = 1;
}

/* The input as a hard-point file, imported as `import` does: by its
 * content, or as the format the mode byte's upper bits name; an import
 * that worked is exported in that format and imported again. */
static void import_points(struct session *s, uint8_t mode, const uint8_t *data, size_t size)
{
	static const char *const how[] = {
		"import points.csv", "import points.csv format adams", "import points.csv format lsa",
		"import points.csv format optimumk", "import points.csv format points",
	};
	static const char *const back[] = {
		"export points again.csv; import again.csv", "export adams again.sub; import again.sub",
		"export lsa again.shk; import again.shk", "export optimumk again.csv; import again.csv",
		"export points again.csv; import again.csv",
	};
	unsigned k = (unsigned)(mode >> 2) % (sizeof how / sizeof how[0]);
	FILE *f = fopen("points.csv", "wb");

	if (!f)
		abort();
	if (fwrite(data, 1, size, f) != size || fclose(f) != 0)
		abort();
	if (cmd_run_line(s, how[k]) == 0)
		cmd_run_line(s, back[k]);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct session s;
	FILE *f;

	if (size == 0 || chdir(scratch) != 0)
		return 0;
	nan_allowed = input_may_print_nan(data, size);
	fresh(&s);
	if (data[0] & 1) {
		s.d = s.base = blank;
		s.depth++;  /* as load runs a design file: data, CMD_DATA commands only */
		s.design_file = "fuzz";
	} else {
		s.d = s.base = start;
	}
	if ((data[0] & 3) == 2) {
		import_points(&s, data[0], data + 1, size - 1);
	} else if (size > 1 && (f = fmemopen((void *)(data + 1), size - 1, "r")) != NULL) {
		script_run_stream(&s, f, "fuzz");
		fclose(f);
	}
	check_round_trip(&s.d);
	session_free(&s);
	empty_scratch();
	if (fchdir(home) != 0)  /* libFuzzer writes its files where it started */
		abort();
	return 0;
}
