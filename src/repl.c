/* repl.c - the interactive read-eval-print loop on GNU readline. */
#include "repl.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <readline/history.h>
#include <readline/readline.h>

#include "cmd.h"
#include "config.h"

static void out_stdout(void *ctx, const char *text) { (void)ctx; fputs(text, stdout); }
static void err_stderr(void *ctx, const char *text)
{
	(void)ctx;
	fflush(stdout);
	fputs(text, stderr);
}

static int confirm(void *ctx, const char *question)
{
	char *ans = readline(question);
	int yes = ans && (ans[0] == 'y' || ans[0] == 'Y');
	(void)ctx;
	free(ans);
	return yes;
}

int repl_run(struct session *s, int quiet)
{
	char *line;

	s->interactive = 1;
	s->sink = (struct sink){ out_stdout, err_stderr, confirm, NULL };
	if (!quiet)
		printf("hardpoint %s: Peugeot 405 loaded. Type 'help' for commands.\n", PACKAGE_VERSION);
	while (!s->quit && (line = readline("hardpoint> ")) != NULL) {
		if (*line)
			add_history(line);
		cmd_run_line(s, line);
		free(line);
		fflush(stdout);
	}
	if (!s->quit)
		putchar('\n');
	return 0;
}
