/* repl.c - the interactive front end on GNU readline (the only file that
 * includes it): prompt, persistent history, tab completion driven by the
 * command table, Ctrl-C, and the unsaved-changes question on quit and EOF.
 *
 * Lines are read through readline's callback interface under pselect(), so
 * this file owns SIGINT: at the prompt Ctrl-C cancels the half-typed line;
 * while a command runs it only sets s->interrupted, which long commands
 * poll.  A hang-up (SIGHUP, or SIGTERM) interrupts the command running,
 * then the unsaved design goes to the recovery file and the program ends,
 * as in the full-screen view (statefile.h); the next interactive start says
 * where it is.  No other signal ends the program or touches the design.
 * Commands run through cmd_run_line and write through the session sink;
 * nothing here interprets a command or prints a result of one. */
#include "repl.h"

#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <pwd.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/select.h>
#include <sys/stat.h>
#include <unistd.h>

#include <readline/history.h>
#include <readline/readline.h>

#include "engine.h"
#include "cmd.h"
#include "config.h"
#include "help.h"
#include "param.h"
#include "preset.h"
#include "reader.h"
#include "save.h"
#include "recover.h"
#include "statefile.h"
#include "strbuf.h"

#define HISTORY_MAX 1000
#define QUIT_QUESTION "The design has unsaved changes. Quit anyway? [y/N] "

/* ---- signals ---------------------------------------------------------- */

static volatile sig_atomic_t got_sigint, got_sigwinch, got_sighup, prompting;
static struct session *volatile live;  /* the session the handler flags */
static struct sigaction old_int, old_winch, old_hup, old_term;
static int tty_out;                    /* stdout is a terminal */

/* During a command the terminal has echoed ^C: end that line so the
 * command's "interrupted" starts a line of its own (write() is safe in a
 * handler).  At the prompt cancel_line() does the echo. */
static void on_signal(int sig)
{
	if (sig == SIGWINCH) {
		got_sigwinch = 1;
		return;
	}
	if (live)
		live->interrupted = 1;
	if (sig == SIGHUP || sig == SIGTERM) {
		got_sighup = sig;
		return;
	}
	got_sigint = 1;
	if (!prompting && tty_out)
		(void)!write(STDOUT_FILENO, "\n", 1);
}

/* SA_RESTART: a Ctrl-C during a command must not make its reads and
 * writes fail; pselect() at the prompt is interrupted regardless. */
static void signals_install(struct session *s)
{
	struct sigaction sa;

	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_signal;
	sigemptyset(&sa.sa_mask);
	sa.sa_flags = SA_RESTART;
	live = s;
	tty_out = isatty(STDOUT_FILENO);
	sigaction(SIGINT, &sa, &old_int);
	sigaction(SIGWINCH, &sa, &old_winch);
	sigaction(SIGHUP, &sa, &old_hup);
	sigaction(SIGTERM, &sa, &old_term);
}

static void signals_restore(void)
{
	sigaction(SIGINT, &old_int, NULL);
	sigaction(SIGWINCH, &old_winch, NULL);
	sigaction(SIGHUP, &old_hup, NULL);
	sigaction(SIGTERM, &old_term, NULL);
	live = NULL;
}

/* ---- reading one line ------------------------------------------------- */

enum got { GOT_LINE, GOT_EOF, GOT_INTR, GOT_HUP };

static char *line_read;
static int line_done;

static void on_line(char *line)
{
	line_read = line;
	line_done = 1;
	rl_callback_handler_remove();
}

/* After Ctrl-C: show ^C after the text, drop the line and give the
 * terminal back as readline found it. */
static void cancel_line(void)
{
	rl_point = rl_end;
	rl_redisplay();
	rl_echo_signal_char(SIGINT);
	rl_free_line_state();
	rl_callback_sigcleanup();
	rl_cleanup_after_signal();
	rl_callback_handler_remove();
	fputc('\n', rl_outstream ? rl_outstream : stdout);
	fflush(rl_outstream ? rl_outstream : stdout);
}

/* Readline ends a line at EOF itself only in bracketed-paste mode. */
static void eof_newline(void)
{
	const char *bp = rl_variable_value("enable-bracketed-paste");

	if (!bp || strcmp(bp, "on") != 0)
		fputc('\n', rl_outstream ? rl_outstream : stdout);
}

/* Wait for input with mask (SIGINT unblocked) in force: > 0 input,
 * -1 with errno EINTR after a signal. */
static int wait_input(const sigset_t *mask)
{
	int fd = fileno(rl_instream ? rl_instream : stdin);
	fd_set in;

	FD_ZERO(&in);
	FD_SET(fd, &in);
	return pselect(fd + 1, &in, NULL, NULL, NULL, mask);
}

/* Edit one line after prompt.  GOT_LINE: *out is the line (malloc'd, the
 * caller frees it); GOT_EOF / GOT_INTR / GOT_HUP: *out is NULL.  The
 * signals are blocked except inside pselect(), so none is missed between
 * checks.
 * With fresh, its interrupted flag is cleared as a line is accepted, so a
 * Ctrl-C typed after Enter belongs to the command that line runs. */
static enum got prompt_read(const char *prompt, char **out, struct session *fresh)
{
	sigset_t block, old;
	enum got got = GOT_EOF;

	sigemptyset(&block);
	sigaddset(&block, SIGINT);
	sigaddset(&block, SIGWINCH);
	sigaddset(&block, SIGHUP);
	sigaddset(&block, SIGTERM);
	sigprocmask(SIG_BLOCK, &block, &old);
	prompting = 1;
	got_sigint = 0;
	line_done = 0;
	line_read = NULL;
	rl_eof_found = 0;  /* else readline ends the next line with a second newline */
	rl_readline_state &= ~(unsigned long)RL_STATE_EOF;
	if (got_sigwinch) {  /* resized while a command ran */
		got_sigwinch = 0;
		rl_reset_screen_size();
	}
	rl_callback_handler_install(prompt, on_line);
	for (;;) {
		int r = got_sighup ? -1 : wait_input(&old);
		if (got_sighup) { /* the terminal is gone: give back its modes, read no more */
			rl_callback_handler_remove();
			got = GOT_HUP;
			break;
		}
		if (got_sigwinch) {
			got_sigwinch = 0;
			rl_resize_terminal();
		}
		if (got_sigint) {
			cancel_line();
			got = GOT_INTR;
			break;
		}
		if (r < 0 && errno == EINTR)
			continue;
		if (r < 0) {
			rl_callback_handler_remove();
			fputc('\n', rl_outstream ? rl_outstream : stdout);
			break;
		}
		rl_callback_read_char();
		if (line_done) {
			got = line_read ? GOT_LINE : GOT_EOF;
			if (!line_read)
				eof_newline();
			break;
		}
	}
	if (fresh && got == GOT_LINE)
		fresh->interrupted = 0;
	prompting = 0;
	sigprocmask(SIG_SETMASK, &old, NULL);
	*out = got == GOT_LINE ? line_read : NULL;
	return got;
}

/* A yes/no question: 1 for y..., 0 for anything else or Ctrl-C.  End of
 * input answers yes (gdb's rule): it is a second Ctrl-D, or a terminal
 * that is gone, where asking again would loop. */
static int ask(const char *question)
{
	char *ans = NULL;
	enum got g = prompt_read(question, &ans, NULL);
	int yes = g == GOT_EOF || (ans && (ans[0] == 'y' || ans[0] == 'Y'));

	free(ans);
	return yes;
}

/* ---- the sink --------------------------------------------------------- */

static void out_stdout(void *ctx, const char *text)
{
	(void)ctx;
	fputs(text, stdout);
}

static void err_stderr(void *ctx, const char *text)
{
	(void)ctx;
	fflush(stdout);
	fputs(text, stderr);
}

static int confirm(void *ctx, const char *question)
{
	(void)ctx;
	return ask(question);
}

/* A long command's status line, redrawn in place on the terminal (stderr)
 * and cut to the screen width; NULL clears it. */
static void progress(void *ctx, const char *line)
{
	const char *ce = rl_get_termcap("ce");
	int rows, cols;

	(void)ctx;
	if (!isatty(STDERR_FILENO))
		return;
	rl_get_screen_size(&rows, &cols);
	fflush(stdout);
	fprintf(stderr, "\r%.*s%s", line ? (cols > 1 ? cols - 1 : 79) : 0, line ? line : "",
	        ce && *ce ? ce : "\033[K");
	fflush(stderr);
}

/* ---- history ---------------------------------------------------------- */

static char hist_path[PATH_MAX];
static int hist_added;  /* lines added this session, to append at exit */

static int history_path(char *buf, size_t size)
{
	const char *env = getenv("HARDPOINT_HISTFILE");

	if (env && *env)
		return snprintf(buf, size, "%s", env) < (int)size ? 0 : -1;
	return state_file("history", ".hardpoint_history", buf, size);
}

/* HARDPOINT_HISTFILE=/dev/null (or any file that is not a regular file)
 * means no history: nothing is read or written, and nothing is said. */
static int history_regular(const char *path)
{
	struct stat st;
	return stat(path, &st) != 0 || S_ISREG(st.st_mode);
}

/* The lines of the history file, through the checked reader; a line it
 * refuses (too long) is skipped with its one-line error. */
static void history_load(struct session *s)
{
	struct reader r;
	char *line;
	int got;

	using_history();
	stifle_history(HISTORY_MAX);
	hist_added = 0;
	if (history_path(hist_path, sizeof hist_path) != 0 || !history_regular(hist_path)) {
		hist_path[0] = '\0';
		return;
	}
	if (reader_open(&r, s, hist_path, READER_MAY_BE_ABSENT | READER_PROGRAM_DATA) <= 0)
		return;
	while ((got = reader_line(&r, &line)) != 0)
		if (got > 0)
			add_history(line);
		else if (!reader_more(&r))
			break;
	reader_close(&r);
}

/* The file's lines (other sessions may have added theirs meanwhile), then
 * this session's, cut to the last HISTORY_MAX, replace the file at once
 * (a new one private, mode 0600). */
static void history_save(struct session *s)
{
	int n = hist_added < history_length ? hist_added : history_length;
	struct strbuf b;
	const char *why, *keep;
	char *old = NULL;
	size_t len, lines = 0;

	int intr = s->interrupted, rc;

	if (!hist_path[0] || n == 0)
		return;
	s->interrupted = 0; /* a Ctrl-C or a hang-up that ended the session does not stop this */
	rc = reader_slurp(s, hist_path, READER_MAY_BE_ABSENT | READER_PROGRAM_DATA, &old, &len);
	s->interrupted = intr;
	if (rc < 0)
		return;
	sb_init(&b);
	sb_add(&b, old ? old : "");
	free(old);
	for (int i = history_length - n; i < history_length; i++) {
		HIST_ENTRY *e = history_get(history_base + i);
		sb_printf(&b, "%s\n", e ? e->line : "");
	}
	for (const char *p = sb_str(&b); *p; p++)
		lines += *p == '\n';
	keep = sb_str(&b);
	for (; lines > HISTORY_MAX; lines--)
		keep = strchr(keep, '\n') + 1;
	if (save_atomic_mode(hist_path, keep, strlen(keep), 0600, &why) != 0)
		fprintf(stderr, "hardpoint: cannot save the history to %s: %s\n", hist_path, why);
	sb_free(&b);
}

/* Remember a line unless it is blank or repeats the one before. */
static void history_note(const char *line)
{
	HIST_ENTRY *last = history_length > 0 ? history_get(history_base + history_length - 1) : NULL;

	if (line[strspn(line, " \t")] == '\0' || (last && strcmp(last->line, line) == 0))
		return;
	add_history(line);
	hist_added++;
}

/* ---- completion ------------------------------------------------------- */

static char **cands;
static size_t ncands, capcands;

static void cand_add(const char *word)
{
	if (ncands == capcands) {
		capcands = capcands ? 2 * capcands : 64;
		cands = xrealloc(cands, capcands * sizeof *cands);
	}
	cands[ncands++] = xstrdup(word);
}

static void cands_clear(void)
{
	for (size_t i = 0; i < ncands; i++)
		free(cands[i]);
	free(cands);
	cands = NULL;
	ncands = capcands = 0;
}

static void add_words(const char *const *words)
{
	for (; words && *words; words++)
		cand_add(*words);
}

static void add_commands(int aliases)
{
	size_t n;
	const struct cmd *t = cmd_table(&n);

	for (size_t i = 0; i < n; i++) {
		cand_add(t[i].name);
		if (aliases && t[i].alias)
			cand_add(t[i].alias);
	}
}

/* Help topics: the commands and the *.txt files of the help directory. */
static void add_topics(void)
{
	DIR *d = opendir(help_dir());
	struct dirent *e;

	add_commands(0);
	if (!d)
		return;
	while ((e = readdir(d)) != NULL) {
		char name[256];
		size_t len = strlen(e->d_name);
		if (len > 4 && len < sizeof name && e->d_name[0] != '.' &&
		    strcmp(e->d_name + len - 4, ".txt") == 0) {
			memcpy(name, e->d_name, len - 4);
			name[len - 4] = '\0';
			cand_add(name);
		}
	}
	closedir(d);
}

static void add_kind(const struct cmd *c)
{
	size_t n;
	int ids[CH_COUNT];

	switch (c->complete) {
	case CMPL_COMMAND: add_commands(1); break;
	case CMPL_POINT:
		for (int i = 0; i < PT_COUNT; i++)
			cand_add(geom_point_name(i));
		break;
	case CMPL_PARAM:
		for (size_t i = 0, np = param_count(); i < np; i++)
			cand_add(param_get(i)->name);
		break;
	case CMPL_PRESET:
		for (const struct preset *p = preset_table(&n), *e = p + n; p < e; p++)
			cand_add(p->name);
		break;
	case CMPL_TOPIC: add_topics(); break;
	case CMPL_WORDS:
		add_words(c->words);
		for (int i = 0, k = c->charac ? charac_list(c->charac, ids) : 0; i < k; i++)
			cand_add(charac_info(ids[i])->name);
		break;
	case CMPL_METRIC:
		for (int i = 0; metric_info(i); i++)
			cand_add(metric_info(i)->name);
		break;
	case CMPL_KIND:
		for (int i = 0; i < GEOM_NKINDS; i++)
			cand_add(kind_name((enum geom_kind)i));
		break;
	case CMPL_FILE: case CMPL_NONE: break;
	}
}

/* The words a setting's value can be (set NAME VALUE). */
static void add_param_values(const char *name)
{
	const struct param *p = param_find(name, NULL);

	if (p && (p->kind == P_TRACK || p->kind == P_AXIS))
		cand_add("auto");
	if (p && p->kind == P_LIMIT)
		cand_add("none");
	if (p && p->kind == P_CHOICE)
		for (const struct choice *c = p->words; c->name; c++)
			if (choice_name(p->words, c->value) == c->name) /* not the aliases */
				cand_add(c->name);
}

/* Does word k of the usage synopsis name a file ("export csv FILE|-")? */
static int usage_wants_file(const struct cmd *c, int k)
{
	const char *p = c->usage;

	for (int i = 0; i < k && p; i++)
		if ((p = strchr(p, ' ')) != NULL)
			p++;
	return p && strncmp(p + strspn(p, "["), "FILE", 4) == 0;
}

static char *next_cand(const char *text, int state)
{
	static size_t i;
	size_t len = strlen(text);

	if (!state)
		i = 0;
	while (i < ncands)
		if (strncasecmp(cands[i++], text, len) == 0)
			return xstrdup(cands[i - 1]);
	return NULL;
}

/* Split the line before the word being completed into the words of the
 * command it belongs to (after the last ';').  The count, or -1. */
static int words_before(int start, char *buf, char **argv)
{
	const char *rest, *why;
	char *p = buf;
	size_t len = (size_t)start;
	int argc;

	if (start < 0 || len > CMD_MAX_LINE)
		return -1;
	memcpy(buf, rl_line_buffer, len);
	if (len && rl_completion_quote_character && buf[len - 1] == rl_completion_quote_character)
		len--;  /* the opening quote of the word being completed */
	buf[len] = '\0';
	do {
		argc = cmd_split(p, argv, CMD_MAX_ARGS, &rest, &why);
		p = (char *)rest;
	} while (argc >= 0 && p);
	return argc;
}

/* Candidates for word argc of a line whose earlier words are argv.
 * Returns 1 to leave the word to readline's file-name completion. */
static int collect(int argc, char **argv)
{
	int amb;
	const struct cmd *c;

	if (argc == 0) {
		add_commands(1);
		return 0;
	}
	if (!(c = cmd_find(argv[0], &amb)))
		return 0;
	if (argc == 1 && c->complete == CMPL_FILE)
		return 1;
	if (argc == 1)
		add_kind(c);
	else if (argc == 2 && c->complete == CMPL_PARAM)
		add_param_values(argv[1]);
	else if (usage_wants_file(c, argc))
		return 1;
	return 0;
}

static char **complete(const char *text, int start, int end)
{
	char buf[CMD_MAX_LINE + 2], *argv[CMD_MAX_ARGS];
	int argc = words_before(start, buf, argv);
	char **matches = NULL;

	(void)end;
	rl_attempted_completion_over = 1;
	if (argc < 0)
		return NULL;
	if (collect(argc, argv)) {
		rl_attempted_completion_over = 0;
		return NULL;
	}
	if (ncands)
		matches = rl_completion_matches(text, next_cand);
	cands_clear();
	return matches;
}

/* ---- the loop --------------------------------------------------------- */

static void repl_setup(struct session *s)
{
	rl_readline_name = "hardpoint";
	rl_catch_signals = 0;
	rl_catch_sigwinch = 0;
	rl_attempted_completion_function = complete;
	rl_completer_word_break_characters = " \t\n;";
	rl_completer_quote_characters = "\"'";
	rl_filename_quote_characters = " \t;#\"'";
	history_load(s);
	signals_install(s);
	s->interactive = 1;
	s->sink = (struct sink){ .out = out_stdout, .err = err_stderr, .confirm = confirm,
	                         .progress = progress };
}

static void repl_teardown(struct session *s)
{
	signals_restore();
	history_save(s);
	clear_history();
	fflush(stdout);
}

/* End of input at the prompt: 1 to leave.  Unsaved changes ask first. */
static int eof_leaves(struct session *s)
{
	if (!session_dirty(s))
		return 1;
	if (ask(QUIT_QUESTION))
		return 1;
	puts("Not quitting: 'save FILE' keeps the design, 'quit force' leaves without saving.");
	return 0;
}

int repl_run(struct session *s, int quiet)
{
	repl_setup(s);
	if (!quiet)
		printf("hardpoint %s: Peugeot 405 loaded. Type 'help' for commands.\n", PACKAGE_VERSION);
	while (!s->quit && !got_sighup) {
		char *line;
		enum got g = prompt_read(session_dirty(s) ? "hardpoint*> " : "hardpoint> ", &line, s);

		if (g == GOT_HUP)
			break;
		if (g == GOT_EOF && eof_leaves(s))
			break;
		if (g != GOT_LINE)
			continue;
		history_note(line);
		cmd_run_line(s, line);
		free(line);
		fflush(stdout);
	}
	if (got_sighup)
		recover_hung_up(s, got_sighup);
	repl_teardown(s);
	return 0;
}
