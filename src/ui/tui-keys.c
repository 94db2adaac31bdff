/* tui-keys.c - the keys of the full-screen view: one table of {key, name,
 * help, handler} that both dispatches the keys and generates the key help.
 *
 * Every edit goes through the command layer (point, type, target, save,
 * free, fix ...) or the session's undo/redo, so undo, the dirty check and
 * the error messages are the same as at the prompt; nothing here writes
 * into the design.  Handlers return what changed (TUI_* flags). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "engine.h"
#include "tui-int.h"

int tui_have_command(const char *name)
{
	int amb;
	const struct cmd *c = cmd_find(name, &amb);
	return c && strcmp(c->name, name) == 0;
}

static const char axis_name[3] = { 'x', 'y', 'z' };

static vec3 with_coord(vec3 v, int axis, double x)
{
	*v3_at(&v, axis) = x;
	return v;
}

/* A word the command splitter takes as it is: in double quotes. */
static void quote(struct strbuf *b, const char *text)
{
	sb_add(b, "\"");
	for (const char *p = text; *p; p++) {
		char c[3] = { '\\', *p, '\0' };
		sb_add(b, (*p == '"' || *p == '\\') ? c : c + 1);
	}
	sb_add(b, "\"");
}

static unsigned run_buf(struct tui *t, struct strbuf *b)
{
	unsigned f = tui_command(t, sb_str(b));
	sb_free(b);
	return f;
}

static unsigned set_point(struct tui *t, int pt, vec3 v)
{
	struct strbuf b;
	sb_init(&b);
	sb_printf(&b, "point %s ", geom_point_name(pt));
	sb_num(&b, v.x);
	sb_add(&b, " ");
	sb_num(&b, v.y);
	sb_add(&b, " ");
	sb_num(&b, v.z);
	return run_buf(t, &b);
}

static int selected_defined(struct tui *t)
{
	if (geom_has(&t->s->d.g, t->row))
		return 1;
	tui_message(t, 1, "point %s is not defined: press Enter to set it", geom_point_name(t->row));
	return 0;
}

/* ---- moving ---- */

static unsigned up(struct tui *t) { t->row = (t->row + PT_COUNT - 1) % PT_COUNT; return TUI_DRAW; }
static unsigned down(struct tui *t) { t->row = (t->row + 1) % PT_COUNT; return TUI_DRAW; }
static unsigned left(struct tui *t) { t->col = (t->col + 2) % 3; return TUI_DRAW; }
static unsigned right(struct tui *t) { t->col = (t->col + 1) % 3; return TUI_DRAW; }

/* ---- editing ---- */

static unsigned nudge(struct tui *t, double sign)
{
	vec3 v;
	double x;

	if (!selected_defined(t))
		return TUI_DRAW;
	v = t->s->d.g.pt[t->row];
	x = v3_get(v, t->col) + sign * tui_steps[t->step];
	x = round(x * 1e6) / 1e6; /* keep saved files free of 0.1 rounding tails */
	return set_point(t, t->row, with_coord(v, t->col, x == 0 ? 0.0 : x));
}

static unsigned plus(struct tui *t) { return nudge(t, 1); }
static unsigned minus(struct tui *t) { return nudge(t, -1); }

static unsigned step_down(struct tui *t)
{
	if (t->step > 0)
		t->step--;
	tui_message(t, 0, "step %g mm", tui_steps[t->step]);
	return TUI_DRAW;
}

static unsigned step_up(struct tui *t)
{
	if (t->step < TUI_NSTEPS - 1)
		t->step++;
	tui_message(t, 0, "step %g mm", tui_steps[t->step]);
	return TUI_DRAW;
}

static unsigned enter_value(struct tui *t)
{
	const char *name = geom_point_name(t->row);
	char label[64], text[256];
	struct strbuf b, init;
	int ok;

	sb_init(&b);
	sb_init(&init);
	if (!geom_has(&t->s->d.g, t->row)) {
		snprintf(label, sizeof label, "%s x y z (mm): ", name);
		if (tui_ask(t, label, "", text, sizeof text, 0))
			sb_printf(&b, "point %s %s", name, text);
	} else {
		vec3 v = t->s->d.g.pt[t->row];
		snprintf(label, sizeof label, "%s.%c (mm): ", name, axis_name[t->col]);
		sb_num(&init, v3_get(v, t->col));
		ok = tui_ask(t, label, sb_str(&init), text, sizeof text, 0);
		for (int a = 0; ok && a < 3; a++) {
			sb_add(&b, a == 0 ? "point " : " ");
			if (a == 0)
				sb_printf(&b, "%s ", name);
			if (a == t->col)
				quote(&b, text);
			else
				sb_num(&b, v3_get(v, a));
		}
	}
	sb_free(&init);
	if (b.n == 0) {
		sb_free(&b);
		return TUI_DRAW;
	}
	return run_buf(t, &b);
}

static unsigned remove_point(struct tui *t)
{
	char line[64];
	if (kind_requires(t->s->d.g.kind, t->row)) {
		tui_message(t, 1, "only the optional points %s can be removed",
		            kind_optional_list(t->s->d.g.kind));
		return TUI_DRAW;
	}
	snprintf(line, sizeof line, "point %s none", geom_point_name(t->row));
	return tui_command(t, line);
}

static unsigned toggle_type(struct tui *t)
{
	char line[64];
	snprintf(line, sizeof line, "type %s", kind_name(kind_next(t->s->d.g.kind)));
	return tui_command(t, line);
}

static unsigned next_target(struct tui *t)
{
	char line[64];
	snprintf(line, sizeof line, "target %s",
	         steer_target_name((enum steer_target)((t->s->d.steer.target + 1) % TARGET_COUNT)));
	return tui_command(t, line);
}

static unsigned toggle_free(struct tui *t)
{
	char line[64];
	unsigned f;
	int fr;

	if (!tui_have_command("free") || !tui_have_command("fix")) {
		tui_message(t, 1, "free and fixed points need the optimizer's free/fix commands");
		return TUI_DRAW;
	}
	if (!selected_defined(t))
		return TUI_DRAW;
	fr = tui_point_free(t->s, t->row, t->col);
	if (fr) {
		snprintf(line, sizeof line, "fix %s.%c", geom_point_name(t->row), axis_name[t->col]);
		return tui_command(t, line);
	}
	/* a range of a few steps, not free's default of 100 mm: the optimizer
	 * should move the point as far as the user is nudging it */
	snprintf(line, sizeof line, "free %s.%c +-%g", geom_point_name(t->row), axis_name[t->col],
	         TUI_FREE_STEPS * tui_steps[t->step]);
	f = tui_command(t, line);
	if (tui_point_free(t->s, t->row, t->col) && t->nerr == 0)
		tui_message(t, 0, "%s.%c free within +-%g mm (%d steps of %g mm); f fixes it; :free for another range",
		            geom_point_name(t->row), axis_name[t->col], TUI_FREE_STEPS * tui_steps[t->step],
		            TUI_FREE_STEPS, tui_steps[t->step]);
	return f;
}

static unsigned weight(struct tui *t)
{
	char text[256], line[300];

	if (!tui_have_command("weight")) {
		tui_message(t, 1, "cost weights need the 'weight' command (not in this build)");
		return TUI_DRAW;
	}
	if (!tui_ask(t, "weight (NAME VALUE, empty lists them): ", "", text, sizeof text, 0))
		return TUI_DRAW;
	snprintf(line, sizeof line, "weight %s", text);
	return tui_command(t, line);
}

static unsigned optimize(struct tui *t)
{
	if (!tui_have_command("optimize")) {
		tui_message(t, 1, "the optimizer is not in this build (no 'optimize' command)");
		return TUI_DRAW;
	}
	tui_message(t, 0, "optimizing (Ctrl-C stops and keeps the best so far) ...");
	screen_draw_message(t);
	return tui_command(t, "optimize");
}

static unsigned undo(struct tui *t)
{
	if (session_undo(t->s) != 0)
		tui_message(t, 1, "nothing to undo");
	return TUI_DRAW | TUI_DESIGN;
}

static unsigned redo(struct tui *t)
{
	if (session_redo(t->s) != 0)
		tui_message(t, 1, "nothing to redo");
	return TUI_DRAW | TUI_DESIGN;
}

/* ---- the view ---- */

static unsigned curve_next(struct tui *t) { t->curve = (t->curve + 1) % tui_curve_count(); return TUI_DRAW | TUI_CURVE; }

static unsigned curve_prev(struct tui *t)
{
	t->curve = (t->curve + tui_curve_count() - 1) % tui_curve_count();
	return TUI_DRAW | TUI_CURVE;
}

static unsigned axis(struct tui *t) { t->axis = (t->axis + 1) % AXIS_COUNT; return TUI_DRAW | TUI_CURVE; }

static unsigned gnuplot(struct tui *t)
{
	t->gnuplot = !t->gnuplot; /* a missing gnuplot reports at the first draw */
	tui_message(t, 0, "curve drawn by %s", t->gnuplot ? "gnuplot (dumb terminal)" : "the built-in plot");
	return TUI_DRAW | TUI_CURVE;
}

static unsigned geometry(struct tui *t)
{
	t->geo = !t->geo;
	if (t->geo)
		tui_message(t, 0, "%s of the design pose (V: the next view)", view_title((enum view_kind)t->geo_view));
	return TUI_DRAW | TUI_LAYOUT;
}

static unsigned next_view(struct tui *t)
{
	t->geo_view = (t->geo_view + 1) % VIEW_3D; /* the 2-D views */
	if (!t->geo)
		t->geo = 1;
	tui_message(t, 0, "%s", view_title((enum view_kind)t->geo_view));
	return TUI_DRAW | TUI_LAYOUT;
}

static unsigned sensitivities(struct tui *t)
{
	t->sens = !t->sens;
	return TUI_DRAW;
}

static unsigned messages(struct tui *t)
{
	if (t->log.n == 0)
		tui_message(t, 0, "no command output yet");
	else
		tui_pager(t, "command output", sb_str(&t->log));
	return TUI_DRAW;
}

static unsigned command_line(struct tui *t)
{
	char line[CMD_MAX_LINE + 1];
	if (!tui_ask(t, ":", "", line, sizeof line, 1))
		return TUI_DRAW;
	return tui_command(t, line);
}

static unsigned help(struct tui *t)
{
	struct strbuf b;
	sb_init(&b);
	tui_key_help(&b);
	tui_pager(t, "keys of the full-screen view", sb_str(&b));
	sb_free(&b);
	return TUI_DRAW;
}

static unsigned save(struct tui *t)
{
	char name[1024];
	struct strbuf b;

	if (t->s->file)
		return tui_command(t, "save");
	if (!tui_ask(t, "save as: ", "", name, sizeof name, 0) || !*name)
		return TUI_DRAW;
	sb_init(&b);
	sb_add(&b, "save ");
	quote(&b, name);
	return run_buf(t, &b);
}

static unsigned quit(struct tui *t)
{
	if (!t->standalone)
		return TUI_LEAVE;
	return tui_command(t, "quit") | (t->s->quit ? TUI_LEAVE : 0u);
}

static unsigned repaint(struct tui *t) { (void)t; return TUI_LAYOUT | TUI_DRAW; }

static const struct tui_key keys[] = {
	{ 0, NULL, "Moving", NULL },
	{ TK_UP, "Up", "select the point above", up },
	{ TK_DOWN, "Down", "select the point below", down },
	{ TK_LEFT, "Left", "select the coordinate to the left (x y z)", left },
	{ TK_RIGHT, "Right", "select the coordinate to the right", right },
	{ 0, NULL, "Editing (each edit is one undo step)", NULL },
	{ '+', "+", "nudge the selected coordinate up by the step", plus },
	{ '=', "=", "the same as + (no shift key)", plus },
	{ '-', "-", "nudge the selected coordinate down by the step", minus },
	{ '[', "[", "smaller step (0.1, 1, 10 mm)", step_down },
	{ ']', "]", "larger step", step_up },
	{ TK_ENTER, "Enter", "type a value for the selected coordinate", enter_value },
	{ 'x', "x", "remove the selected optional point (F or G)", remove_point },
	{ 't', "t", "switch topology: kept or equivalent, both shown", toggle_type },
	{ 'a', "a", "next steering target (ackermann anti parallel perfect)", next_target },
	{ 'f', "f", "free the selected coordinate by +-5 steps (optimizer), or fix it", toggle_free },
	{ 'w', "w", "set a cost weight (the weight command)", weight },
	{ 'o', "o", "run the optimizer (Ctrl-C stops it)", optimize },
	{ 'u', "u", "undo the last change", undo },
	{ 'r', "r", "redo what undo undid", redo },
	{ 0, NULL, "View", NULL },
	{ 'c', "c", "next characteristic in the curve panel", curve_next },
	{ 'C', "C", "previous characteristic in the curve panel", curve_prev },
	{ 'v', "v", "curve over wheel travel or over rack travel", axis },
	{ 'g', "g", "curve from gnuplot's dumb terminal or the built-in plot", gnuplot },
	{ 'S', "S", "info panel: the selected coordinate's sensitivities, or the statics", sensitivities },
	{ 'G', "G", "the geometry panel in the info panel's place, or the info panel", geometry },
	{ 'V', "V", "the geometry panel's view: front, side, top", next_view },
	{ 'm', "m", "show the output of the commands run so far", messages },
	{ TK_CTRL('l'), "Ctrl-L", "repaint the screen", repaint },
	{ TK_RESIZE, NULL, NULL, repaint },
	{ 0, NULL, "Commands and files", NULL },
	{ ':', ":", "type any command (output in the message line or a pager)", command_line },
	{ 's', "s", "save the design (asks for a file name if it has none)", save },
	{ '?', "?", "this help", help },
	{ 'q', "q", "leave the view (with --tui: quit, asking if unsaved)", quit },
};

const struct tui_key *tui_keys(size_t *n)
{
	*n = sizeof keys / sizeof keys[0];
	return keys;
}

static void key_name(int key, char *buf, size_t size)
{
	if (key >= 0x20 && key < 0x7f)
		snprintf(buf, size, "'%c'", key);
	else if (key >= 0 && key < 0x20)
		snprintf(buf, size, "Ctrl-%c", key + '@');
	else if (key == TK_ESC)
		snprintf(buf, size, "Esc");
	else
		snprintf(buf, size, "that key");
}

unsigned tui_key_dispatch(struct tui *t, int key)
{
	size_t n;
	const struct tui_key *k = tui_keys(&n);
	char name[16];

	if (key == TK_NONE)
		return 0;
	t->msg[0] = '\0';
	for (size_t i = 0; i < n; i++)
		if (k[i].run && k[i].key == key)
			return k[i].run(t);
	key_name(key, name, sizeof name);
	tui_message(t, 1, "%s does nothing here (? lists the keys)", name);
	return TUI_DRAW;
}

void tui_key_help(struct strbuf *b)
{
	size_t n;
	const struct tui_key *k = tui_keys(&n);

	sb_add(b, "Keys of the full-screen view (q or Esc closes this help)\n");
	for (size_t i = 0; i < n; i++) {
		if (!k[i].help)
			continue;
		if (!k[i].run)
			sb_printf(b, "\n%s:\n", k[i].help);
		else
			sb_printf(b, "  %-8s %s\n", k[i].name, k[i].help);
	}
	sb_add(b, "\nCtrl-C interrupts a running command.  Type 'help COMMAND' after ':'\n"
	          "for a command of the language.\n");
}
