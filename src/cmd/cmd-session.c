/* cmd-session.c - session commands: undo, redo, echo, quit. */
#include <string.h>
#include <stdio.h>

#include "cmd.h"
#include "cmd-check.h"
#include "handlers.h"
#include "strbuf.h"

int cmd_undo(struct session *s, int argc, char **argv)
{
	struct design before = s->d;

	(void)argc; (void)argv;
	if (session_undo(s) != 0)
		return session_err(s, "nothing to undo");
	check_after_change(s, &before);
	return 0;
}

int cmd_redo(struct session *s, int argc, char **argv)
{
	struct design before = s->d;

	(void)argc; (void)argv;
	if (session_redo(s) != 0)
		return session_err(s, "nothing to redo");
	check_after_change(s, &before);
	return 0;
}

int cmd_echo(struct session *s, int argc, char **argv)
{
	struct strbuf b;

	sb_init(&b);
	for (int i = 1; i < argc; i++) {
		if (i > 1)
			sb_add(&b, " ");
		sb_add(&b, argv[i]);
	}
	session_out(s, "%s\n", sb_str(&b));
	sb_free(&b);
	return 0;
}

int cmd_quit(struct session *s, int argc, char **argv)
{
	static const struct choice words[] = { { "force", 1 }, { "!", 1 }, { NULL, 0 } };
	int force = 0;

	if (argc > 1 && choice_lookup(words, argv[1], &force, NULL) != 0) {
		char what[80];
		snprintf(what, sizeof what, "unknown option '%.40s'", argv[1]);
		return cmd_usage_error(s, what, NULL);
	}
	if (!force && s->interactive && session_dirty(s)) {
		if (!s->sink.confirm ||
		    !s->sink.confirm(s->sink.ctx, "The design has unsaved changes. Quit anyway? [y/N] "))
			return 0;
	}
	s->quit = 1;
	return 0;
}
