/* tui-frame.c - the full-screen view's frame time: "tui frame: N ms".
 *
 * Opens the view's screen on a virtual xterm of 120x40 (curses writing to
 * /dev/null), then edits A.z up and down through the command layer, as the
 * + and - keys do, and times what the view does after every edit:
 * recompute the sweeps, statics, Ackermann and cost, resample the curve,
 * draw every panel and send the update; then the same with the geometry
 * panel (G) showing the front view in braille cells, which solves and
 * draws the mechanism at every frame.  Figures only; the budget is one
 * frame (16 ms at 60 Hz) for the default sweep. */
#include <stdio.h>
#include <stdlib.h>

#include "cmd.h"
#include "preset.h"
#include "script.h"
#include "session.h"
#include "tui-int.h"

#define EDITS 400

static int by_value(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

static void quiet(void *ctx, const char *text) { (void)ctx; (void)text; }

static int start(struct session *s)
{
	const struct preset *p = preset_find(PRESET_DEFAULT);

	session_init(s);
	s->sink.out = s->sink.err = quiet;
	if (!p || script_run_text(s, p->text, p->name) != 0)
		return -1;
	s->base = s->d;
	return 0;
}

/* EDITS edits of A.z, each followed by a frame; the mean, median and
 * worst frame and the model's mean, ms. */
static void edits(struct session *s, struct tui *t, double *mean, double *median, double *worst,
                  double *model)
{
	double sum = 0, compute = 0, ms[EDITS];

	tui_frame(t, TUI_LAYOUT | TUI_DESIGN | TUI_DRAW);
	for (int i = 0; i < EDITS; i++) {
		cmd_run_line(s, i % 2 ? "move A 0 0 -1" : "move A 0 0 1");
		tui_frame(t, TUI_DESIGN | TUI_DRAW);
		ms[i] = t->frame_ms;
		sum += t->frame_ms;
		compute += t->m.compute_ms;
	}
	qsort(ms, EDITS, sizeof ms[0], by_value);
	*mean = sum / EDITS;
	*median = ms[EDITS / 2];
	*worst = ms[EDITS - 1];
	*model = compute / EDITS;
}

int main(void)
{
	struct session s;
	struct tui t;
	FILE *out = fopen("/dev/null", "w"), *in = fopen("/dev/null", "r");
	char why[160];
	double mean, median, worst, model;

	if (!out || !in || start(&s) != 0) {
		fprintf(stderr, "tui-frame: cannot set up the session\n");
		return 1;
	}
	tui_init(&t, &s, 0);
	if (screen_open(&t, out, in, "xterm", why, sizeof why) != 0) {
		fprintf(stderr, "tui-frame: %s\n", why);
		return 1;
	}
	screen_set_size(120, 40);
	edits(&s, &t, &mean, &median, &worst, &model);
	printf("tui frame: %.3f ms (mean of %d edits of A.z at 120x40 on %s, %zu-pose travel sweep,"
	       " model %.3f ms of it; median %.3f, worst %.3f ms)\n", mean, EDITS, PRESET_DEFAULT,
	       t.m.sweep.n, model, median, worst);
	t.geo = 1;
	t.utf8 = 1;
	edits(&s, &t, &mean, &median, &worst, &model);
	printf("tui frame, geometry panel: %.3f ms (the same, with the front view in braille in %dx%d"
	       " cells%s%s; median %.3f, worst %.3f ms)\n", mean, t.geo_pic.w, t.geo_pic.h,
	       *t.geo_pic.why ? ", not drawn: " : "", t.geo_pic.why, median, worst);
	screen_close();
	tui_free(&t);
	session_free(&s);
	fclose(out);
	fclose(in);
	return 0;
}
