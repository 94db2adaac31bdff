/* main.c - command line, start-up and batch mode.
 *
 * Loads the built-in default design, then runs -c commands, -f files and
 * FILE arguments in order, or standard input when it is not a terminal, or
 * the interactive REPL.  The only place that calls exit(). */
#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cmd.h"
#include "engine.h"
#include "config.h"
#include "preset.h"
#include "repl.h"
#include "script.h"
#include "session.h"
#include "recover.h"
#include "strbuf.h"
#include "tui.h"

enum { EXIT_CMD = 1, EXIT_USAGE = 2 };

/* ---- standard output: write errors, a reader gone, a closed descriptor ----
 * The first failed write stops the run (as Ctrl-C would, and quit): nobody
 * reads what follows.  At exit it is one line on stderr and status 1, or,
 * for a reader that went away (EPIPE), the quiet end by SIGPIPE that every
 * filter has (status 141 in the shell). */
static struct session *out_session;
static int out_errno;   /* the first write error on stdout, 0 if none */
static int out_closed;  /* descriptor 1 was closed at start */

static void out_failed(int e)
{
	if (!out_errno)
		out_errno = e ? e : EIO;
	if (out_session) {
		out_session->interrupted = 1;
		out_session->quit = 1;
	}
}

static void out_stdout(void *ctx, const char *text)
{
	(void)ctx;
	if (out_errno || !*text)
		return;
	if (out_closed)
		out_failed(EBADF);
	else if (fputs(text, stdout) == EOF || ferror(stdout))
		out_failed(errno);
}

static void err_stderr(void *ctx, const char *text)
{
	(void)ctx;
	if (!out_errno && !out_closed && fflush(stdout) == EOF)
		out_failed(errno);
	fputs(text, stderr);
}

/* Descriptors 0-2 closed at start get /dev/null, so that no file opened
 * later (a save's temporary file) becomes standard output. */
static void guard_descriptors(void)
{
	for (int fd = 0; fd <= 2; fd++)
		if (fcntl(fd, F_GETFD) < 0 && errno == EBADF) {
			if (open("/dev/null", fd == 0 ? O_RDONLY : O_WRONLY) != fd)
				exit(EXIT_CMD);
			if (fd == 1)
				out_closed = 1;
		}
}

/* The exit status once standard output is flushed. */
static int finish_stdout(int rc)
{
	if (!out_errno && !out_closed && (fflush(stdout) == EOF || ferror(stdout)))
		out_failed(errno);
	if (!out_errno)
		return rc;
	if (out_errno == EPIPE) {
		signal(SIGPIPE, SIG_DFL);
		raise(SIGPIPE);
	}
	fprintf(stderr, "hardpoint: cannot write standard output: %s\n",
	        out_closed ? "it is closed" : strerror(out_errno));
	return EXIT_CMD;
}

static void usage(FILE *f)
{
	fprintf(f, "Usage: hardpoint [OPTION]... [FILE]...\n"
	           "Kinematics of automotive front suspensions (");
	for (int k = 0; k < GEOM_NKINDS; k++)
		fprintf(f, "%s%s", k ? k + 1 < GEOM_NKINDS ? ", " : " or " : "",
		        kind_get((enum geom_kind)k)->title);
	fprintf(f, ")\nand their rack-and-pinion steering.\n"
	        "\n"
	        "With no FILE, -f or -c: an interactive session if standard input is a terminal,\n"
	        "else the commands on standard input.  Starts on the Peugeot 405 preset.\n"
	        "\n"
	        "  -f, --file=FILE       run the commands in FILE (as a FILE argument does)\n"
	        "  -c, --command=CMDS    run CMDS (';' separates commands)\n"
	        "  -k, --keep-going      in batch mode, go on after a failed command\n"
	        "  -q, --quiet           no start-up banner\n"
	        "      --csv             standard output carries only the CSV that\n"
	        "                        'export csv -' writes; every other report goes\n"
	        "                        to standard error\n"
	        "      --tui             after start-up (and any FILE, -f, -c), open the\n"
	        "                        full-screen view; leaving it quits\n"
	        "  -h, --help            show this help and exit\n"
	        "  -V, --version         show the version and exit\n"
	        "\n"
	        "Exit status: 0 success, 1 a command failed, 2 bad command line; a broken pipe\n"
	        "ends it by SIGPIPE, a hang-up by SIGHUP or SIGTERM (see hardpoint(1)).\n"
	        "Type 'help' in hardpoint for the commands; see hardpoint(1) and hardpoint(5).\n");
}

struct job { char kind; const char *arg; }; /* 'c' command, 'f' file */

struct opts {
	struct job *jobs;
	int njobs, quiet, keep_going, tui, csv;
};

/* One line for a bad command line (getopt's own messages are off). */
static int bad_option(char **argv)
{
	if (optopt == 'f' || optopt == 'c')
		fprintf(stderr, "hardpoint: option -%c needs an argument; try 'hardpoint --help'\n", optopt);
	else if (optopt)
		fprintf(stderr, "hardpoint: unknown option -%c; try 'hardpoint --help'\n", optopt);
	else
		fprintf(stderr, "hardpoint: unknown or incomplete option '%s'; try 'hardpoint --help'\n",
		        argv[optind - 1]);
	return EXIT_USAGE;
}

static int parse_args(int argc, char **argv, struct opts *o)
{
	static const struct option lo[] = {
		{ "file", required_argument, NULL, 'f' }, { "command", required_argument, NULL, 'c' },
		{ "keep-going", no_argument, NULL, 'k' }, { "quiet", no_argument, NULL, 'q' },
		{ "help", no_argument, NULL, 'h' }, { "version", no_argument, NULL, 'V' },
		{ "tui", no_argument, NULL, 'T' }, { "csv", no_argument, NULL, 'C' },
		{ NULL, 0, NULL, 0 },
	};
	int c;

	o->jobs = calloc((size_t)argc + 1, sizeof *o->jobs);
	if (!o->jobs)
		return EXIT_USAGE;
	opterr = 0;
	while ((c = getopt_long(argc, argv, "+f:c:kqhV", lo, NULL)) != -1) {
		switch (c) {
		case 'f': case 'c': o->jobs[o->njobs++] = (struct job){ (char)c, optarg }; break;
		case 'k': o->keep_going = 1; break;
		case 'q': o->quiet = 1; break;
		case 'T': o->tui = 1; break;
		case 'C': o->csv = 1; break;
		case 'h': usage(stdout); exit(finish_stdout(0));
		case 'V': printf("hardpoint %s\n", PACKAGE_VERSION); exit(finish_stdout(0));
		default: return bad_option(argv);
		}
	}
	for (; optind < argc; optind++)
		o->jobs[o->njobs++] = (struct job){ 'f', argv[optind] };
	return 0;
}

/* Sessions that hung up left their unsaved work: say how many and where,
 * at each interactive start while the files are there.  Under --tui the
 * view shows it (printed before, the view would wipe it at once). */
static void recovery_notice(struct strbuf *b, int tui)
{
	if (recover_notice(b) == 0 && b->n == 0)
		return;
	if (!tui)
		fprintf(stderr, "hardpoint: %s\n", sb_str(b));
}

/* The end of a session that hung up: by the signal, as without a handler
 * (status 129 for SIGHUP in the shell), once the terminal is given back. */
static int end_by_signal(int sig)
{
	signal(sig, SIG_DFL);
	raise(sig);
	return 128 + sig;
}

static int load_default(struct session *s)
{
	const struct preset *p = preset_find(PRESET_DEFAULT);
	int rc;

	s->depth++; /* the start-up design is not an undo step */
	rc = !p ? -1 : script_run_text(s, p->text, "preset " PRESET_DEFAULT);
	s->depth--;
	if (rc != 0)
		return -1;
	s->base = s->d;
	return 0;
}

static int run_jobs(struct session *s, const struct opts *o)
{
	int rc = 0, nc = 0;
	for (int i = 0; i < o->njobs && !s->quit; i++) {
		/* errors in the N-th -c are located "-c:N:" */
		struct script_loc loc = { "-c", 0, NULL };
		int r;
		if (o->jobs[i].kind == 'c') {
			loc.line = ++nc;
			s->loc = &loc;
			r = cmd_run_line(s, o->jobs[i].arg);
			s->loc = NULL;
		} else {
			r = script_run_file(s, o->jobs[i].arg);
		}
		if (r != 0) {
			rc = EXIT_CMD;
			if (!s->keep_going)
				break;
		}
	}
	return rc;
}

int main(int argc, char **argv)
{
	struct session s;
	struct opts o = { 0 };
	struct strbuf notice;
	int rc, sig;

	guard_descriptors();
	rc = parse_args(argc, argv, &o);

	if (rc) {
		free(o.jobs);
		return rc;
	}
	signal(SIGPIPE, SIG_IGN);
	session_init(&s);
	out_session = &s;
	s.sink.out = o.csv ? err_stderr : out_stdout;
	s.sink.data = out_stdout;
	s.sink.err = err_stderr;
	s.keep_going = o.keep_going;
	s.fe.tui = tui_run;
	if (load_default(&s) != 0)
		return EXIT_CMD;
	sb_init(&notice);
	if (isatty(STDIN_FILENO) && (!o.njobs || o.tui))
		recovery_notice(&notice, o.tui);
	if (o.njobs)
		rc = run_jobs(&s, &o);
	else if (isatty(STDIN_FILENO) && !o.tui)
		rc = repl_run(&s, o.quiet);
	else if (!o.tui)
		rc = script_run_stream(&s, stdin, "<stdin>") ? EXIT_CMD : 0;
	if (o.tui && rc == 0 && !s.quit)
		rc = tui_main(&s, notice.n ? sb_str(&notice) : NULL) ? EXIT_CMD : 0;
	sb_free(&notice);
	rc = finish_stdout(rc);
	out_session = NULL;
	sig = s.hung_up;
	session_free(&s);
	free(o.jobs);
	return sig ? end_by_signal(sig) : rc;
}
