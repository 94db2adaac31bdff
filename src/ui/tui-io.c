/* tui-io.c - what the full-screen view says and asks: the message line,
 * the sink that captures command output while the view is open, running
 * a command line, the frame (the one place that recomputes and redraws),
 * the line editor of the prompts, yes/no questions and the pager.
 *
 * Below the key table (tui-keys.c) and above the screen (tui-screen.c);
 * tui.c owns the run loop and the signals.  No curses here. */
#include <signal.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "tui-int.h"
#include "engine.h"

double tui_now_ms(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return 1e3 * (double)ts.tv_sec + 1e-6 * (double)ts.tv_nsec;
}

void tui_message(struct tui *t, int err, const char *fmt, ...)
{
	va_list ap;
	char *nl;

	va_start(ap, fmt);
	vsnprintf(t->msg, sizeof t->msg, fmt, ap);
	va_end(ap);
	if ((nl = strchr(t->msg, '\n')) != NULL)
		*nl = '\0';
	t->msg_err = err;
}

/* ---- the frame ---- */

/* resample 0: draw the samples there are (while a command runs). */
static void curve_picture(struct tui *t, int resample)
{
	const struct tui_rect *c = &t->lay.curve;
	char why[200];

	if (resample)
		tui_model_curve(&t->m, t->s, t->curve, t->axis, (size_t)(c->w > 2 ? c->w : 2));
	tui_plot_draw(&t->plot, c->w, c->h - 1, t->m.cx, t->m.cy, t->m.ncurve);
	if (!t->gnuplot || !resample)
		return;
	t->gplot.n = 0;
	if (t->gplot.p)
		t->gplot.p[0] = '\0';
	if (tui_gnuplot_draw(t->s, c->w, c->h - 1, t->m.cx, t->m.cy, t->m.ncurve, &t->gplot,
	                     why, sizeof why) != 0) {
		t->gnuplot = 0;
		tui_message(t, 1, "%s: back to the built-in plot", why);
	}
}

/* The geometry panel's picture: every frame, since the selection marks a
 * point in it; not while a command runs (the design may be half made). */
static void geometry_picture(struct tui *t)
{
	const struct tui_rect *g = &t->lay.geom;

	if (!t->geo || t->lay.too_small || t->live)
		return;
	tui_geo_draw(&t->geo_pic, t->s, (enum view_kind)t->geo_view, g->w - 1, g->h - 1, t->utf8, t->row);
}

void tui_frame(struct tui *t, unsigned flags)
{
	double t0 = tui_now_ms();
	int w, h;

	if (flags & TUI_LAYOUT) {
		screen_size(&w, &h);
		tui_layout(w, h, t->geo, &t->lay);
		screen_relayout();
		flags |= TUI_CURVE;
	}
	/* Not while a command runs (a question it asks, a resize): the model
	 * would rebuild the rig under it.  The frame after it catches up. */
	if (!t->live && ((flags & TUI_DESIGN) || t->m.gen != t->s->gen)) {
		tui_model_analyse(&t->m, t->s);
		flags |= TUI_CURVE;
	}
	if ((flags & TUI_CURVE) && !t->lay.too_small)
		curve_picture(t, !t->live);
	if (t->sens && !t->live)
		tui_model_sens(&t->m, t->s, t->row, t->col);
	geometry_picture(t);
	screen_draw(t);
	screen_flush();
	t->frame_ms = tui_now_ms() - t0;
}

/* ---- the sink while the view is open ---- */

static void log_add(struct tui *t, const char *text)
{
	if (t->log.n + strlen(text) > TUI_LOG_MAX) { /* drop the older half */
		const char *cut = strchr(t->log.p + t->log.n / 2, '\n');
		struct strbuf b;
		sb_init(&b);
		sb_add(&b, cut ? cut + 1 : "");
		sb_free(&t->log);
		t->log = b;
	}
	sb_add(&t->log, text);
}

/* The last line of text[0..n) into the message line. */
static void last_line(struct tui *t, const char *text, size_t n, int err)
{
	const char *p;

	while (n > 0 && text[n - 1] == '\n')
		n--;
	for (p = text + n; p > text && p[-1] != '\n'; p--)
		;
	tui_message(t, err, "%.*s", (int)(text + n - p), p);
}

/* While a long command runs, show its progress now and then: the message
 * line only, since recomputing would rebuild the rig under the command. */
static void live_update(struct tui *t)
{
	double now = tui_now_ms();
	if (!t->live || now - t->live_ms < 50)
		return;
	t->live_ms = now;
	screen_draw_message(t);
}

static void sink_out(void *ctx, const char *text)
{
	struct tui *t = ctx;
	sb_add(&t->out, text);
	log_add(t, text);
	if (t->live && t->nerr == 0) {
		last_line(t, t->out.p, t->out.n, 0);
		live_update(t);
	}
}

static void sink_err(void *ctx, const char *text)
{
	struct tui *t = ctx;
	if (t->nerr++ == 0)
		tui_message(t, 1, "%s", text);
	log_add(t, text);
}

static int sink_confirm(void *ctx, const char *question)
{
	return tui_confirm(ctx, question);
}

static void sink_progress(void *ctx, const char *line)
{
	struct tui *t = ctx;
	if (!line) {
		t->msg[0] = '\0';
		return;
	}
	tui_message(t, 0, "%s", line);
	live_update(t);
}

static int count_lines(const char *text)
{
	int n = 0;
	for (const char *p = text; *p; p++)
		n += *p == '\n' || (p[1] == '\0');
	return n;
}

unsigned tui_command(struct tui *t, const char *line)
{
	unsigned long gen = t->s->gen;
	int lines;

	sb_free(&t->out);
	t->nerr = 0;
	t->msg[0] = '\0';
	t->live = 1;
	t->live_ms = tui_now_ms();
	cmd_run_line(t->s, line);
	t->live = 0;
	if (tui_sig_int) { /* the command was told; it is not news afterwards */
		tui_sig_int = 0;
		t->s->interrupted = 0;
	}
	lines = count_lines(sb_str(&t->out));
	if (lines > 1)
		tui_pager(t, line, sb_str(&t->out));
	else if (lines == 1 && t->nerr == 0)
		last_line(t, t->out.p, t->out.n, 0);
	return TUI_DRAW | (t->s->gen != gen ? TUI_DESIGN : 0u) | (t->s->quit ? TUI_LEAVE : 0u);
}

/* ---- prompts ---- */

static void redraw(struct tui *t, int key)
{
	if (key == TK_RESIZE)
		tui_frame(t, TUI_LAYOUT);
	else {
		screen_draw(t);
		screen_flush();
	}
}

int tui_confirm(struct tui *t, const char *question)
{
	struct tui_prompt *p = &t->prompt;
	int key = TK_RESIZE, yes;

	memset(p, 0, sizeof *p);
	snprintf(p->label, sizeof p->label, "%s", question);
	p->active = p->yesno = 1;
	do {
		redraw(t, key);
		key = screen_key();
	} while (key == TK_RESIZE);
	yes = key == 'y' || key == 'Y';
	p->active = 0;
	return yes;
}

static void hist_add(struct tui *t, const char *line)
{
	if (!*line || (t->nhist && strcmp(t->hist[t->nhist - 1], line) == 0))
		return;
	if (t->nhist == TUI_HISTORY) {
		free(t->hist[0]);
		memmove(t->hist, t->hist + 1, (TUI_HISTORY - 1) * sizeof t->hist[0]);
		t->nhist--;
	}
	t->hist[t->nhist++] = xstrdup(line);
}

static void set_text(struct tui_prompt *p, const char *text)
{
	snprintf(p->text, sizeof p->text, "%s", text);
	p->len = p->cur = strlen(p->text);
}

static void insert(struct tui_prompt *p, int c)
{
	if (p->len + 1 >= sizeof p->text)
		return;
	memmove(p->text + p->cur + 1, p->text + p->cur, p->len - p->cur + 1);
	p->text[p->cur++] = (char)c;
	p->len++;
}

static void erase_at(struct tui_prompt *p, size_t at)
{
	if (at >= p->len)
		return;
	memmove(p->text + at, p->text + at + 1, p->len - at);
	p->len--;
}

/* One editing key; 1 accept, -1 cancel, 0 go on. */
static int edit_key(struct tui *t, int key, int *hpos, int history)
{
	struct tui_prompt *p = &t->prompt;

	switch (key) {
	case TK_ENTER: return 1;
	case TK_ESC: case TK_NONE: case TK_EOF: case TK_CTRL('g'): return -1;
	case TK_BACKSPACE: if (p->cur > 0) erase_at(p, --p->cur); break;
	case TK_DELETE: case TK_CTRL('d'): erase_at(p, p->cur); break;
	case TK_LEFT: case TK_CTRL('b'): if (p->cur > 0) p->cur--; break;
	case TK_RIGHT: case TK_CTRL('f'): if (p->cur < p->len) p->cur++; break;
	case TK_HOME: case TK_CTRL('a'): p->cur = 0; break;
	case TK_END: case TK_CTRL('e'): p->cur = p->len; break;
	case TK_CTRL('u'): memmove(p->text, p->text + p->cur, p->len - p->cur + 1);
		p->len -= p->cur; p->cur = 0; break;
	case TK_CTRL('k'): p->text[p->cur] = '\0'; p->len = p->cur; break;
	case TK_UP: if (history && *hpos > 0) set_text(p, t->hist[--*hpos]); break;
	case TK_DOWN:
		if (history && *hpos < t->nhist)
			set_text(p, ++*hpos < t->nhist ? t->hist[*hpos] : "");
		break;
	default:
		if (key >= 0x20 && key < 0x7f)
			insert(p, key);
	}
	return 0;
}

int tui_ask(struct tui *t, const char *label, const char *init, char *buf, size_t size,
            int history)
{
	struct tui_prompt *p = &t->prompt;
	int hpos = t->nhist, rc = 0, key = 0;

	memset(p, 0, sizeof *p);
	snprintf(p->label, sizeof p->label, "%s", label);
	set_text(p, init ? init : "");
	p->active = 1;
	while (rc == 0) {
		redraw(t, key);
		key = screen_key();
		rc = key == TK_RESIZE ? 0 : edit_key(t, key, &hpos, history);
	}
	p->active = 0;
	if (rc < 0)
		return 0;
	snprintf(buf, size, "%s", p->text);
	if (history)
		hist_add(t, p->text);
	return 1;
}

/* ---- the pager ---- */

static int pager_key(struct tui *t, int key, int nlines, int page)
{
	int top = t->pager_top;

	switch (key) {
	case 'q': case 'Q': case TK_ESC: case TK_ENTER: case TK_NONE: case TK_EOF: return 1;
	case TK_UP: case 'k': top--; break;
	case TK_DOWN: case 'j': top++; break;
	case TK_PGUP: case 'b': top -= page; break;
	case TK_PGDN: case ' ': top += page; break;
	case TK_HOME: case 'g': top = 0; break;
	case TK_END: case 'G': top = nlines - page; break;
	default: break;
	}
	if (top > nlines - page)
		top = nlines - page;
	t->pager_top = top < 0 ? 0 : top;
	return 0;
}

void tui_pager(struct tui *t, const char *title, const char *text)
{
	int key = TK_RESIZE;

	snprintf(t->pager_title, sizeof t->pager_title, "%s", title);
	sb_free(&t->pager);
	sb_add(&t->pager, text);
	t->pager_top = 0;
	t->mode = MODE_PAGER;
	do {
		redraw(t, key);
		key = screen_key();
	} while (pager_key(t, key, tui_text_rows(sb_str(&t->pager), t->lay.w),
	                   t->lay.h > 3 ? t->lay.h - 2 : 1) == 0);
	t->mode = MODE_MAIN;
}

struct sink tui_sink(struct tui *t)
{
	return (struct sink){ .out = sink_out, .err = sink_err, .confirm = sink_confirm,
	                      .progress = sink_progress, .ctx = t };
}
