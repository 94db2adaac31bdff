/* tui-gnuplot.c - the curve panel from gnuplot's dumb terminal (optional).
 *
 * The full-screen view always has its built-in text plot (tui-plot.c);
 * this draws the same samples with gnuplot when the user asks for it and
 * gnuplot is in PATH.  One short-lived gnuplot per picture, started
 * without a shell, its error output thrown away so nothing scribbles on
 * the screen, and killed if it takes longer than a few seconds.  The
 * script holds only numbers and fixed labels, never text a user typed. */
#include "tui-model.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

extern char **environ;

#define GNUPLOT_WAIT_MS 5000

int tui_gnuplot_found(void)
{
	const char *path = getenv("PATH");
	char buf[4096];

	while (path && *path) {
		size_t n = strcspn(path, ":");
		snprintf(buf, sizeof buf, "%.*s/gnuplot", (int)(n ? n : 1), n ? path : ".");
		if (access(buf, X_OK) == 0)
			return 1;
		path += n + (path[n] == ':');
	}
	return 0;
}

static void script(struct strbuf *b, int w, int h, const double *x, const double *y, size_t n,
                   const char *xlabel, const char *ylabel)
{
	sb_printf(b, "set term dumb size %d,%d\nunset key\nset xlabel '%s'\nset ylabel '%s'\n",
	          w, h, xlabel, ylabel);
	sb_add(b, "$d << EOD\n");
	for (size_t i = 0; i < n; i++) {
		if (isfinite(y[i]))
			sb_printf(b, "%.9g %.9g\n", x[i], y[i]);
		else
			sb_add(b, "\n"); /* a blank line breaks the curve */
	}
	sb_add(b, "EOD\nplot $d with lines\n");
}

static pid_t spawn(int *in, int *out)
{
	int pi[2], po[2];
	posix_spawn_file_actions_t fa;
	char *argv[] = { "gnuplot", NULL };
	pid_t pid;

	if (pipe(pi) != 0)
		return -1;
	if (pipe(po) != 0) {
		close(pi[0]);
		close(pi[1]);
		return -1;
	}
	posix_spawn_file_actions_init(&fa);
	posix_spawn_file_actions_adddup2(&fa, pi[0], 0);
	posix_spawn_file_actions_adddup2(&fa, po[1], 1);
	posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
	posix_spawn_file_actions_addclose(&fa, pi[1]);
	posix_spawn_file_actions_addclose(&fa, po[0]);
	if (posix_spawnp(&pid, "gnuplot", &fa, NULL, argv, environ) != 0)
		pid = -1;
	posix_spawn_file_actions_destroy(&fa);
	close(pi[0]);
	close(po[1]);
	if (pid < 0) {
		close(pi[1]);
		close(po[0]);
		return -1;
	}
	*in = pi[1];
	*out = po[0];
	return pid;
}

static int write_all(int fd, const char *p, size_t n)
{
	while (n > 0) {
		ssize_t k = write(fd, p, n);
		if (k < 0 && errno == EINTR)
			continue;
		if (k <= 0)
			return -1;
		p += k;
		n -= (size_t)k;
	}
	return 0;
}

/* Read fd to its end, at most GNUPLOT_WAIT_MS; 0 at the end, -1 timed out. */
static int read_all(int fd, struct strbuf *out)
{
	char buf[4096];
	for (;;) {
		struct pollfd pf = { fd, POLLIN, 0 };
		int k = poll(&pf, 1, GNUPLOT_WAIT_MS);
		ssize_t r;
		if (k < 0 && errno == EINTR)
			continue;
		if (k <= 0)
			return -1;
		r = read(fd, buf, sizeof buf - 1);
		if (r < 0 && errno == EINTR)
			continue;
		if (r <= 0)
			return 0;
		buf[r] = '\0';
		for (char *c = buf; *c; c++)
			if (*c == '\f' || *c == '\r')
				*c = ' ';
		sb_add(out, buf);
	}
}

int tui_gnuplot_draw(int w, int h, const double *x, const double *y, size_t n,
                     const char *xlabel, const char *ylabel, struct strbuf *out,
                     char *why, size_t whysize)
{
	struct strbuf b;
	int in, fd, status = 0, rc;
	pid_t pid = spawn(&in, &fd);

	if (pid < 0) {
		snprintf(why, whysize, "cannot start gnuplot");
		return -1;
	}
	sb_init(&b);
	script(&b, w, h, x, y, n, xlabel, ylabel);
	rc = write_all(in, sb_str(&b), b.n);
	close(in);
	sb_free(&b);
	if (rc == 0)
		rc = read_all(fd, out);
	close(fd);
	if (rc != 0)
		kill(pid, SIGKILL);
	while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
		;
	if (rc != 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0 || out->n == 0) {
		snprintf(why, whysize, "gnuplot %s", rc != 0 ? "did not answer in time" : "failed");
		return -1;
	}
	return 0;
}
