/* plot.c - the gnuplot process: spawn, write, read back, sentinel, timeout.
 *
 * One gnuplot per session, started on the first plot with fork/exec (never
 * a shell) and pipes for its stdin, stdout and stderr.  A script is
 * followed by `print 'HP-DONE-...'`, which gnuplot writes to stderr after
 * it has finished (and flushed) the plot; everything is read with poll()
 * against one deadline, so a gnuplot that hangs (or a plot the user stops
 * with Ctrl-C) is killed, one that dies is noticed (EOF, or EPIPE: SIGPIPE
 * is blocked around each write) and the next plot starts a new one.  Its stdout is the dumb terminal's picture; on stderr,
 * "line N: message" is an error, anything else (warnings, font noise) is
 * ignored.  Also here: quoting text for gnuplot and the window size.
 * Nothing else in hardpoint talks to gnuplot. */
#include "plot.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/ioctl.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "engine.h"

/* ---- the state ---- */

static void proc_reset(struct plot_proc *g)
{
	g->pid = 0;
	g->in = g->out = g->err = -1;
}

struct plot_state *plot_state_new(void)
{
	struct plot_state *p = xcalloc(1, sizeof *p);
	proc_reset(&p->proc);
	p->term.kind = PLOT_DUMB;
	return p;
}

static void close_fd(int *fd)
{
	if (*fd >= 0)
		close(*fd);
	*fd = -1;
}

static double now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

/* Wait for the child up to secs, then kill its process group.  Returns
 * the wait status, or -1 if it could not be collected. */
static int reap(struct plot_proc *g, double secs)
{
	double end = now() + secs;
	int status = -1;
	pid_t r;

	close_fd(&g->in);
	close_fd(&g->out);
	close_fd(&g->err);
	if (g->pid <= 0)
		return -1;
	while ((r = waitpid(g->pid, &status, WNOHANG)) == 0 && now() < end)
		nanosleep(&(struct timespec){ 0, 10000000 }, NULL);
	if (r == 0) {
		kill(-g->pid, SIGKILL);
		kill(g->pid, SIGKILL);
		while ((r = waitpid(g->pid, &status, 0)) < 0 && errno == EINTR)
			;
	}
	proc_reset(g);
	return r > 0 ? status : -1;
}

void plot_state_free(struct plot_state *p)
{
	if (!p)
		return;
	reap(&p->proc, 1.0); /* EOF on its stdin makes gnuplot exit */
	free(p->term.file);
	for (int i = 0; i < p->nlast; i++)
		free(p->last[i]);
	free(p->last);
	free(p);
}

/* ---- starting gnuplot ---- */

static const char *gnuplot_program(int *from_env)
{
	const char *e = getenv("HARDPOINT_GNUPLOT");
	*from_env = e && *e;
	return *from_env ? e : "gnuplot";
}

/* A pipe whose ends are close-on-exec and above 2, so dup2 onto 0-2 in
 * the child never meets them (hardpoint may run with 0-2 closed). */
static int make_pipe(int fd[2])
{
	int raw[2];

	if (pipe2(raw, O_CLOEXEC) != 0)
		return -1;
	for (int i = 0; i < 2; i++) {
		fd[i] = raw[i] > 2 ? raw[i] : fcntl(raw[i], F_DUPFD_CLOEXEC, 3);
		if (fd[i] != raw[i])
			close(raw[i]);
	}
	if (fd[0] < 0 || fd[1] < 0) {
		close_fd(&fd[0]);
		close_fd(&fd[1]);
		return -1;
	}
	return 0;
}

_Noreturn static void child(const char *prog, int in, int out, int err, int report)
{
	sigset_t none;
	int e;

	if (dup2(in, 0) < 0 || dup2(out, 1) < 0 || dup2(err, 2) < 0)
		_exit(126);
	setpgid(0, 0); /* the terminal's ^C is for hardpoint, not gnuplot */
	signal(SIGPIPE, SIG_DFL);
	sigemptyset(&none);
	sigprocmask(SIG_SETMASK, &none, NULL);
	execlp(prog, prog, (char *)NULL);
	e = errno;
	if (write(report, &e, sizeof e) < 0)
		_exit(127);
	_exit(127);
}

static void spawn_error(struct strbuf *why, const char *prog, int from_env, int e)
{
	if (e == ENOENT && !from_env)
		sb_add(why, "gnuplot not found: install the Debian package gnuplot-nox"
		            " (or point HARDPOINT_GNUPLOT at it)");
	else if (e == ENOENT)
		sb_printf(why, "gnuplot not found: HARDPOINT_GNUPLOT is '%.200s'", prog);
	else
		sb_printf(why, "cannot run gnuplot '%.200s': %s", prog, strerror(e));
}

/* The child reports an exec failure as its errno on a close-on-exec pipe;
 * a successful exec closes it, and read() sees EOF. */
static int exec_result(int report)
{
	int e = 0;
	ssize_t n;

	while ((n = read(report, &e, sizeof e)) < 0 && errno == EINTR)
		;
	return n == (ssize_t)sizeof e ? e : 0;
}

static void parent_ends(struct plot_proc *g, pid_t pid, int in[2], int out[2], int err[2])
{
	g->pid = pid;
	g->in = in[1];
	g->out = out[0];
	g->err = err[0];
	close(in[0]);
	close(out[1]);
	close(err[1]);
	fcntl(g->in, F_SETFL, O_NONBLOCK);
	fcntl(g->out, F_SETFL, O_NONBLOCK);
	fcntl(g->err, F_SETFL, O_NONBLOCK);
}

static int spawn(struct plot_proc *g, struct strbuf *why)
{
	int in[2] = { -1, -1 }, out[2] = { -1, -1 }, err[2] = { -1, -1 }, rep[2] = { -1, -1 };
	int from_env, e;
	const char *prog = gnuplot_program(&from_env);
	pid_t pid;

	if (make_pipe(in) || make_pipe(out) || make_pipe(err) || make_pipe(rep)) {
		e = errno;
		for (int i = 0; i < 2; i++) {
			close_fd(&in[i]);
			close_fd(&out[i]);
			close_fd(&err[i]);
			close_fd(&rep[i]);
		}
		sb_printf(why, "cannot start gnuplot: %s", strerror(e));
		return -1;
	}
	if ((pid = fork()) == 0)
		child(prog, in[0], out[1], err[1], rep[1]);
	if (pid > 0)
		setpgid(pid, pid); /* as the child does: whichever runs first */
	close(rep[1]);
	e = pid < 0 ? errno : exec_result(rep[0]);
	close(rep[0]);
	parent_ends(g, pid < 0 ? 0 : pid, in, out, err);
	if (pid < 0 || e) {
		reap(g, 1.0);
		spawn_error(why, prog, from_env, e);
		return -1;
	}
	return 0;
}

/* Still running?  Collects it if it exited since the last plot. */
static int running(struct plot_proc *g)
{
	int status;

	if (g->pid <= 0)
		return 0;
	if (waitpid(g->pid, &status, WNOHANG) == 0)
		return 1;
	g->pid = 0;
	reap(g, 0);
	return 0;
}

/* ---- one exchange ---- */

double plot_timeout(void)
{
	const char *e = getenv("HARDPOINT_GNUPLOT_TIMEOUT");
	char *end;
	double t;

	if (!e || !*e)
		return PLOT_TIMEOUT;
	t = strtod(e, &end);
	return *end || !(t > 0 && t <= 3600) ? PLOT_TIMEOUT : t;
}

struct exchange {
	const char *data;        /* the script with its sentinel */
	size_t len, sent;
	char sentinel[64];
	struct strbuf *out, err;
	int out_eof, err_eof, epipe;
};

static void add_bytes(struct strbuf *b, const char *p, size_t n)
{
	sb_printf(b, "%.*s", (int)n, p); /* binary noise may lose its NUL bytes */
}

/* Read what is there; 1 at EOF, 0 otherwise. */
static int drain(int fd, struct strbuf *b)
{
	char buf[8192];
	ssize_t n;

	while ((n = read(fd, buf, sizeof buf)) > 0)
		add_bytes(b, buf, (size_t)n);
	return n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR);
}

/* SIGPIPE is blocked around the write (and a pending one taken back), so a
 * dead gnuplot is an EPIPE even in a program that does not ignore it. */
static void send_some(struct plot_proc *g, struct exchange *x)
{
	sigset_t pipe_set, old;
	ssize_t n;

	sigemptyset(&pipe_set);
	sigaddset(&pipe_set, SIGPIPE);
	sigprocmask(SIG_BLOCK, &pipe_set, &old);
	n = write(g->in, x->data + x->sent, x->len - x->sent);
	if (n < 0 && errno == EPIPE)
		sigtimedwait(&pipe_set, NULL, &(struct timespec){ 0, 0 });
	sigprocmask(SIG_SETMASK, &old, NULL);
	if (n > 0)
		x->sent += (size_t)n;
	else if (n < 0 && errno != EAGAIN && errno != EINTR)
		x->epipe = 1; /* it is gone; reading tells how */
}

/* The sentinel as a whole line of stderr (a command echoed in an error
 * message starts with "gnuplot> ", so it cannot match). */
static int finished(const struct exchange *x)
{
	const char *e = sb_str(&x->err), *p = e;
	size_t k = strlen(x->sentinel);

	while ((p = strstr(p, x->sentinel)) != NULL) {
		if ((p == e || p[-1] == '\n') && (p[k] == '\n' || p[k] == '\r'))
			return 1;
		p += k;
	}
	return 0;
}

/* Poll until the sentinel, EOF, the deadline or a stop request: 0 done,
 * 1 died, 2 timeout, 4 stopped, 5 wrote more than PLOT_MAX_OUTPUT.  A signal (Ctrl-C) makes poll() return
 * EINTR even under SA_RESTART, so the stop flag is seen at once. */
static int converse(struct plot_proc *g, struct exchange *x, double deadline)
{
	while (!finished(x)) {
		struct pollfd p[3] = { { g->out, POLLIN, 0 }, { g->err, POLLIN, 0 },
		                       { g->in, POLLOUT, 0 } };
		int np = x->sent < x->len && !x->epipe ? 3 : 2;
		double left = deadline - now(), ms;
		int r;

		if (x->out_eof || x->err_eof)
			return 1;
		if (left <= 0)
			return 2;
		if (g->stop && *g->stop)
			return 4;
		ms = ceil(left * 1000);
		r = poll(p, (nfds_t)np, (int)ms);
		if (r < 0 && errno != EINTR)
			return 1;
		if (r <= 0)
			continue;
		if (p[0].revents)
			x->out_eof = drain(g->out, x->out);
		if (p[1].revents)
			x->err_eof = drain(g->err, &x->err);
		if (x->out->n > PLOT_MAX_OUTPUT || x->err.n > PLOT_MAX_OUTPUT)
			return 5;
		if (np == 3 && p[2].revents)
			send_some(g, x);
	}
	drain(g->out, x->out); /* flushed before the sentinel was printed */
	return 0;
}

/* ---- gnuplot's messages ---- */

/* The first "line N: message" of gnuplot's stderr that is not a warning,
 * with the "system error:" line after it if any; 0 if there is none. */
static int gnuplot_error(const char *err, struct strbuf *why)
{
	size_t len;

	for (const char *p = err; *p; p += len + (p[len] == '\n')) {
		const char *l = p + strspn(p, " \t"), *msg, *next;
		int k = 0;

		len = strcspn(p, "\n");
		if (sscanf(l, "line %*d:%n", &k) != 0 || k == 0)
			continue;
		msg = l + k + strspn(l + k, " \t");
		if (strncasecmp(msg, "warning:", 8) == 0)
			continue;
		sb_printf(why, "gnuplot: %.*s", (int)strcspn(msg, "\r\n"), msg);
		next = p + len + (p[len] == '\n');
		if (strncmp(next, "system error: ", 14) == 0)
			sb_printf(why, " (%.*s)", (int)strcspn(next + 14, "\r\n"), next + 14);
		return 1;
	}
	return 0;
}

/* Last non-blank line of text, for "gnuplot exited: ..." */
static void last_line(const char *text, struct strbuf *b)
{
	const char *best = NULL;
	size_t blen = 0;

	for (const char *p = text; *p; ) {
		size_t len = strcspn(p, "\n");
		if (strspn(p, " \t\r") < len) {
			best = p;
			blen = len;
		}
		p += len + (p[len] == '\n');
	}
	if (best)
		sb_printf(b, ": %.*s", (int)(blen > 200 ? 200 : blen), best);
}

static void died(struct plot_proc *g, const struct exchange *x, struct strbuf *why)
{
	int st;

	if (g->pid > 0)  /* whatever it started goes with it (not yet reaped: the group is its) */
		kill(-g->pid, SIGKILL);
	st = reap(g, 1.0);

	if (st >= 0 && WIFSIGNALED(st))
		sb_printf(why, "gnuplot was killed by signal %d", WTERMSIG(st));
	else if (st >= 0 && WIFEXITED(st))
		sb_printf(why, "gnuplot exited with status %d before finishing the plot", WEXITSTATUS(st));
	else
		sb_add(why, "gnuplot stopped before finishing the plot");
	last_line(sb_str(&x->err), why);
	sb_add(why, "; the next plot starts a new one");
}

/* Timed out (r == 2), stopped (r == 4) or flooding (r == 5): kill it and
 * whatever it started (its process group). */
static void given_up(struct plot_proc *g, int r, double secs, struct strbuf *why)
{
	if (g->pid > 0)
		kill(-g->pid, SIGKILL);
	reap(g, 0);
	if (r == 2)
		sb_printf(why, "gnuplot did not finish within %g s (HARDPOINT_GNUPLOT_TIMEOUT); "
		          "stopped it, the next plot starts a new one", secs);
	else if (r == 5)
		sb_printf(why, "gnuplot wrote more than %d bytes for one plot; stopped it, "
		          "the next plot starts a new one", PLOT_MAX_OUTPUT);
	else
		sb_add(why, "interrupted: stopped gnuplot, the next plot starts a new one");
}

int plot_exec(struct plot_proc *g, const char *script, struct strbuf *out, struct strbuf *why)
{
	struct exchange x = { .out = out };
	struct strbuf full;
	double secs = plot_timeout();
	int r;

	if (!running(g) && spawn(g, why) < 0)
		return PLOT_EPROC;
	snprintf(x.sentinel, sizeof x.sentinel, "HP-DONE-%ld-%lu", (long)getpid(), ++g->seq);
	sb_init(&full);
	sb_init(&x.err);
	sb_printf(&full, "%s\nprint '%s'\n", script, x.sentinel);
	x.data = sb_str(&full);
	x.len = full.n;
	r = converse(g, &x, now() + secs);
	if (r == 1)
		died(g, &x, why);
	else if (r)
		given_up(g, r, secs, why);
	else if (gnuplot_error(sb_str(&x.err), why))
		r = 3;
	sb_free(&full);
	sb_free(&x.err);
	return r == 3 ? PLOT_EGNUPLOT : r ? PLOT_EPROC : 0;
}

/* ---- quoting ---- */

void plot_quote(struct strbuf *b, const char *text)
{
	sb_add(b, "'");
	for (const unsigned char *p = (const unsigned char *)text; *p; p++) {
		if (*p == '\'')
			sb_add(b, "''");
		else if (*p < 0x20 || *p == 0x7f)
			sb_add(b, " ");
		else
			sb_printf(b, "%c", *p);
	}
	sb_add(b, "'");
}

int plot_path_check(const char *path, const char **why)
{
	if (!*path) {
		*why = "the file name is empty";
		return -1;
	}
	for (const unsigned char *p = (const unsigned char *)path; *p; p++)
		if (*p < 0x20 || *p == 0x7f) {
			*why = "the file name holds a control character";
			return -1;
		}
	return 0;
}

int plot_quote_path(struct strbuf *b, const char *path, const char **why)
{
	struct strbuf t;

	if (plot_path_check(path, why) < 0)
		return -1;
	sb_init(&t);
	if (path[0] != '/' && strncmp(path, "./", 2) != 0 && strncmp(path, "../", 3) != 0)
		sb_add(&t, "./");
	sb_add(&t, path);
	plot_quote(b, sb_str(&t));
	sb_free(&t);
	return 0;
}

int plot_term_file(enum plot_term_kind k)
{
	return k != PLOT_DUMB && k != PLOT_SIXEL;
}

/* ---- the window ---- */

static int env_int(const char *name)
{
	const char *e = getenv(name);
	char *end;
	long v;

	if (!e || !*e)
		return 0;
	v = strtol(e, &end, 10);
	return *end || v <= 0 || v > 10000 ? 0 : (int)v;
}

void plot_window_size(int *cols, int *lines)
{
	struct winsize ws;
	int c = env_int("COLUMNS"), l = env_int("LINES");

	if ((!c || !l) && ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) == 0) {
		if (!c)
			c = ws.ws_col;
		if (!l)
			l = ws.ws_row;
	}
	*cols = (c > 0 ? c : 80) - 1;
	*lines = (l > 0 ? l : 25) - 1;
}
