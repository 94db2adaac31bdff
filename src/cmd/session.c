/* session.c - session state, output sink, undo/redo and the cached rig. */
#include "session.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dyn-state.h"
#include "plot.h"
#include "serial.h"
#include "strbuf.h"
#include "engine.h"

void session_init(struct session *s)
{
	memset(s, 0, sizeof *s);
	design_init(&s->d);
	s->base = s->d;
	table_init(&s->table);
	s->gen = 1;
	s->limits = (struct session_limits){
		.rows = SWEEP_MAX_ROWS, .evals = 10000000, .loops = LOOP_MAX_TOTAL,
		.read_bytes = SESSION_MAX_READ,
	};
}

void session_init_child(struct session *child, struct session *parent)
{
	session_init(child);
	child->sink = parent->sink;
	child->loc = parent->loc;
	child->limits = parent->limits;
	child->parent = parent;
}

int session_keep_going(const struct session *s)
{
	return s->keep_going && !s->design_file && !session_interrupted(s);
}

int session_interrupted(const struct session *s)
{
	for (; s; s = s->parent)
		if (s->interrupted)
			return 1;
	return 0;
}

int session_check_path(struct session *s, const char *path)
{
	if (s->limits.local_files && (strchr(path, '/') || !strcmp(path, "..") || !*path))
		return session_err(s, "'%.80s': only plain names in the current directory here", path);
	return 0;
}

void session_free(struct session *s)
{
	table_free(&s->table);
	free(s->steer_rows);
	free(s->roll_rows);
	free(s->hist_block);
	free(s->file);
	free(s->data_header);
	s->data_header = NULL;
	free(s->opt_kept);
	s->opt_kept = NULL;
	plot_state_free(s->plot);
	if (s->study)
		s->study_free(s->study);
	dyn_state_free(s->dyn);
	s->dyn = NULL;
	s->hist = s->hist_block = NULL;
	s->hist_cap = 0;
	s->file = NULL;
	s->plot = NULL;
	s->study = NULL;
}

void session_vout(struct session *s, const char *fmt, va_list ap)
{
	struct strbuf b;
	sb_init(&b);
	sb_vprintf(&b, fmt, ap);
	if (s->sink.out)
		s->sink.out(s->sink.ctx, sb_str(&b));
	sb_free(&b);
}

void session_data(struct session *s, const char *text)
{
	if (s->sink.data)
		s->sink.data(s->sink.ctx, text);
	else if (s->sink.out)
		s->sink.out(s->sink.ctx, text);
}

void session_out(struct session *s, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	session_vout(s, fmt, ap);
	va_end(ap);
}

static void add_location(struct session *s, struct strbuf *b)
{
	const struct script_loc *l = s->loc;
	if (!l || !l->file)
		return;
	if (l->line > 0)
		sb_printf(b, "%s:%ld: ", l->file, l->line);
	else /* about the file, before any line of it */
		sb_printf(b, "%s: ", l->file);
}

static void add_sources(struct session *s, struct strbuf *b)
{
	const struct script_loc *l = s->loc;
	if (!l || !l->file)
		return;
	for (l = l->up; l && l->file; l = l->up)
		sb_printf(b, " [sourced from %s:%ld]", l->file, l->line);
}

/* "in loop r = 320 (3 of 5): ", outermost loop first. */
static void add_loops(const struct loop_frame *l, struct strbuf *b, int inner)
{
	if (!l)
		return;
	add_loops(l->up, b, 0);
	if (!l->up)
		sb_add(b, "in loop ");
	sb_printf(b, "%s = %s (%zu of %zu)%s", l->name, l->value, l->i, l->n, inner ? ": " : ", ");
}

static int is_control(const unsigned char *p, size_t i, size_t n)
{
	return (p[i] < 0x20 && i + 1 < n) || p[i] == 0x7f ||
	       (p[i] == 0xc2 && i + 1 < n && p[i + 1] >= 0x80 && p[i + 1] < 0xa0);
}

/* Send one line of error text: the control bytes in it (ESC, BEL, CR,
 * a newline inside it, DEL, and C1 controls written in UTF-8), which a
 * file's contents may bring into a message and which could retitle or
 * reprogram a terminal, go as \xHH. */
static void send_err(struct session *s, const struct strbuf *b)
{
	const unsigned char *p = (const unsigned char *)sb_str(b);
	size_t n = strlen((const char *)p), i = 0;
	struct strbuf e;

	while (i < n && !is_control(p, i, n))
		i++;
	if (i == n) {
		if (s->sink.err)
			s->sink.err(s->sink.ctx, sb_str(b));
		return;
	}
	sb_init(&e);
	sb_printf(&e, "%.*s", (int)i, (const char *)p);
	for (; i < n; i++) {
		char c[2] = { (char)p[i], 0 };
		if (p[i] == 0xc2 && is_control(p, i, n))
			sb_printf(&e, "\\xc2\\x%02x", p[++i]);
		else if (is_control(p, i, n))
			sb_printf(&e, "\\x%02x", p[i]);
		else
			sb_add(&e, c);
	}
	if (s->sink.err)
		s->sink.err(s->sink.ctx, sb_str(&e));
	sb_free(&e);
}

int session_err(struct session *s, const char *fmt, ...)
{
	struct strbuf b;
	va_list ap;

	sb_init(&b);
	add_location(s, &b);
	add_loops(s->loop, &b, 1);
	if (s->cmd)
		sb_printf(&b, "%s: ", s->cmd);
	va_start(ap, fmt);
	sb_vprintf(&b, fmt, ap);
	va_end(ap);
	if (s->cmd)
		sb_printf(&b, " (see 'help %s')", s->cmd);
	add_sources(s, &b);
	sb_add(&b, "\n");
	send_err(s, &b);
	sb_free(&b);
	return -1;
}

void session_warn(struct session *s, const char *fmt, ...)
{
	struct strbuf b;
	va_list ap;

	sb_init(&b);
	add_location(s, &b);
	sb_add(&b, "warning: ");
	va_start(ap, fmt);
	sb_vprintf(&b, fmt, ap);
	va_end(ap);
	add_sources(s, &b);
	sb_add(&b, "\n");
	send_err(s, &b);
	sb_free(&b);
}

void session_touch(struct session *s)
{
	s->gen++;
}

const struct rig *session_rig(struct session *s)
{
	if (s->rig_gen != s->gen) {
		s->rig_status = solve_setup(&s->rig, &s->d.g, &s->d.veh, &s->rig_why);
		s->rig_gen = s->gen;
	}
	if (s->rig_status != SOLVE_OK) {
		session_err(s, "the design cannot be solved: %s",
		            s->rig_why ? s->rig_why : solve_reason(s->rig_status));
		return NULL;
	}
	return &s->rig;
}

int session_need_rack(struct session *s, const char *what)
{
	const struct rig *r = session_rig(s);

	if (!r)
		return -1;
	if (r->steers)
		return 0;
	return session_err(s, "%s needs a rack: the %s has none, its axle does not steer "
	                   "(sweep travel and sweep roll work)", what, kind_name(s->d.g.kind));
}

int design_equal(const struct design *a, const struct design *b)
{
	struct strbuf x, y;
	int eq;

	if (memcmp(a, b, sizeof *a) == 0)  /* the same bytes save the same */
		return 1;
	sb_init(&x);
	sb_init(&y);
	design_write(a, &x);
	design_write(b, &y);
	eq = strcmp(sb_str(&x), sb_str(&y)) == 0;
	sb_free(&x);
	sb_free(&y);
	return eq;
}

/* hist points into a block of hist_cap states, which grows by doubling up
 * to twice SESSION_HISTORY: a session with a few changes (a fuzzing input,
 * a short command file) allocates a few states, not 4 MB.  Dropping the
 * oldest moves the pointer, and the states move back to the block's start
 * once every SESSION_HISTORY pushes, not at every push (a long command file
 * pushes at every command). */
static void push_undo(struct session *s, const struct design *d)
{
	size_t off = s->hist_block ? (size_t)(s->hist - s->hist_block) : 0;

	if (s->nundo == SESSION_HISTORY) {
		off++;
		s->nundo--;
	}
	if (off + s->nundo + 1 > s->hist_cap) {
		if (s->hist_cap < 2 * SESSION_HISTORY) {
			s->hist_cap = s->hist_cap ? 2 * s->hist_cap : 4;
			s->hist_block = xrealloc(s->hist_block, s->hist_cap * sizeof *s->hist);
		} else {
			memmove(s->hist_block, s->hist_block + off, s->nundo * sizeof *s->hist);
			off = 0;
		}
	}
	s->hist = s->hist_block + off;
	s->hist[s->nundo++] = *d;
}

/* A change is recorded when the bytes differ; whether it shows in the saved
 * form is settled only at undo (drop_invisible), so that a long command
 * file does not serialize the design twice per command. */
void session_commit(struct session *s, const struct design *before)
{
	session_touch(s);
	/* Inside preset/load (depth > 0) the whole command is one undo step. */
	if (s->depth > 0 || memcmp(before, &s->d, sizeof *before) == 0)
		return;
	push_undo(s, before);
	s->nredo = 0;
}

/* hist[0..nundo) are undo states, oldest first; hist[nundo..nundo+nredo)
 * are redo states, nearest first.  Moving between them is one copy. */
/* Undo states that save the same as the live design (only bytes, such as
 * a -0, differed) are not steps: drop them, keeping the redo states. */
static void drop_invisible(struct session *s)
{
	while (s->nundo > 0 && design_equal(&s->hist[s->nundo - 1], &s->d)) {
		memmove(s->hist + s->nundo - 1, s->hist + s->nundo, s->nredo * sizeof *s->hist);
		s->nundo--;
	}
}

int session_undo(struct session *s)
{
	struct design cur = s->d;
	drop_invisible(s);
	if (s->nundo == 0)
		return -1;
	s->d = s->hist[--s->nundo];
	s->hist[s->nundo] = cur;
	s->nredo++;
	session_touch(s);
	return 0;
}

int session_redo(struct session *s)
{
	struct design cur = s->d;
	if (s->nredo == 0)
		return -1;
	s->d = s->hist[s->nundo];
	s->hist[s->nundo++] = cur;
	s->nredo--;
	session_touch(s);
	return 0;
}

int session_dirty(const struct session *s)
{
	return !design_equal(&s->d, &s->base);
}

void session_set_base(struct session *s, const char *file)
{
	s->base = s->d;
	if (file) { /* file may be s->file itself: copy before freeing */
		char *copy = xstrdup(file);
		free(s->file);
		s->file = copy;
	}
}
