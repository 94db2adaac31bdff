/* tui-screen.c - all curses of the full-screen view: start and stop the
 * terminal, read keys, draw the panels from the model.
 *
 * The only file of hardpoint that includes curses.  It decides nothing:
 * what to show is in the model (tui-model.c) and the view's state (struct
 * tui); this turns them into characters and attributes.  Colours only
 * when the terminal has them and NO_COLOR is not set (any value); else
 * bold, reverse and underline.  A window below the minimum size gets a
 * message saying so instead of panels. */
#include <curses.h>
#include <langinfo.h>
#include <locale.h>
#include <math.h>
#include <poll.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>

#include "engine.h"
#include "tui-int.h"

volatile sig_atomic_t tui_sig_int, tui_sig_winch;
const double tui_steps[TUI_NSTEPS] = { 0.1, 1, 10 };

#define KEY_WAIT_MS 200   /* how often a wait for a key looks at the signals */

static SCREEN *scr;
static int in_fd = -1, out_fd = -1;

enum { PAIR_TITLE = 1, PAIR_ERR, PAIR_CURVE, PAIR_FAIL, PAIR_HEAD, PAIR_ZERO, PAIR_STRUT, PAIR_ARB };

/* Attributes by role, set once colours are known; geo[] by the geometry
 * panel's cell (enum tui_geo_cell). */
static struct {
	attr_t title, err, curve, fail, head, zero, sel, dim, label;
	attr_t geo[GEO_WARN + 1];
} at;

static void geo_attributes(int colour)
{
	for (int i = 0; i <= GEO_WARN; i++)
		at.geo[i] = A_NORMAL;
	at.geo[GEO_TYRE] = at.geo[GEO_REF] = A_DIM;
	at.geo[GEO_LABEL] = at.geo[GEO_POINT] = A_BOLD;
	at.geo[GEO_SELECTED] = A_REVERSE | A_BOLD;
	at.geo[GEO_WARN] = at.err;
	if (!colour)
		return;
	at.geo[GEO_LOWER] = COLOR_PAIR(PAIR_ZERO) | A_BOLD;
	at.geo[GEO_UPPER] = COLOR_PAIR(PAIR_HEAD);
	at.geo[GEO_STRUT] = COLOR_PAIR(PAIR_STRUT);
	at.geo[GEO_TIE] = COLOR_PAIR(PAIR_CURVE);
	at.geo[GEO_ARB] = COLOR_PAIR(PAIR_ARB);
}

static void attributes(int colour)
{
	if (colour) {
		at.title = COLOR_PAIR(PAIR_TITLE);
		at.err = COLOR_PAIR(PAIR_ERR) | A_BOLD;
		at.curve = COLOR_PAIR(PAIR_CURVE) | A_BOLD;
		at.fail = COLOR_PAIR(PAIR_FAIL) | A_BOLD;
		at.head = COLOR_PAIR(PAIR_HEAD) | A_BOLD;
		at.zero = COLOR_PAIR(PAIR_ZERO);
	} else {
		at.title = A_REVERSE;
		at.err = A_BOLD;
		at.curve = A_BOLD;
		at.fail = A_BOLD | A_UNDERLINE;
		at.head = A_BOLD;
		at.zero = A_DIM;
	}
	at.sel = A_REVERSE;
	at.dim = A_DIM;
	at.label = A_NORMAL;
	geo_attributes(colour);
}

static void colours(struct tui *t)
{
	t->colour = has_colors() && getenv("NO_COLOR") == NULL;
	if (t->colour && start_color() == OK) {
		short bg = use_default_colors() == OK ? -1 : COLOR_BLACK;
		init_pair(PAIR_TITLE, COLOR_BLACK, COLOR_CYAN);
		init_pair(PAIR_ERR, COLOR_RED, bg);
		init_pair(PAIR_CURVE, COLOR_GREEN, bg);
		init_pair(PAIR_FAIL, COLOR_YELLOW, bg);
		init_pair(PAIR_HEAD, COLOR_CYAN, bg);
		init_pair(PAIR_ZERO, COLOR_BLUE, bg);
		init_pair(PAIR_STRUT, COLOR_RED, bg);
		init_pair(PAIR_ARB, COLOR_MAGENTA, bg);
	} else {
		t->colour = 0;
	}
	attributes(t->colour);
}

int screen_open(struct tui *t, FILE *out, FILE *in, const char *term, char *why, size_t size)
{
	const char *name = term ? term : getenv("TERM");

	if (!name || !*name) {
		snprintf(why, size, "TERM is not set");
		return -1;
	}
	use_tioctl(TRUE); /* the size from the terminal, not stale LINES/COLUMNS */
	/* The character set only (numbers keep their C form): braille cells
	 * on a UTF-8 terminal, before curses starts, so that it sends them. */
	setlocale(LC_CTYPE, "");
	t->utf8 = strcmp(nl_langinfo(CODESET), "UTF-8") == 0;
	scr = newterm(name, out, in);
	if (!scr) {
		setlocale(LC_CTYPE, "C");
		snprintf(why, size, "unknown terminal type '%.60s'", name);
		return -1;
	}
	set_term(scr);
	in_fd = fileno(in);
	out_fd = fileno(out);
	cbreak();
	noecho();
	nonl();
	keypad(stdscr, TRUE);
	wtimeout(stdscr, KEY_WAIT_MS);
	set_escdelay(25);
	curs_set(0);
	colours(t);
	return 0;
}

void screen_close(void)
{
	if (!scr)
		return;
	endwin();
	delscreen(scr);
	scr = NULL;
	setlocale(LC_CTYPE, "C");
	fflush(stdout);
}

void screen_size(int *w, int *h)
{
	*w = COLS;
	*h = LINES;
}

void screen_set_size(int w, int h)
{
	resizeterm(h, w);
}

void screen_relayout(void)
{
	clearok(curscr, TRUE);
}

void screen_flush(void)
{
	doupdate();
}

/* The terminal's size after a SIGWINCH (the view's handler is not curses'
 * own, so curses is told here). */
static void resize_from_tty(void)
{
	struct winsize ws;
	if (ioctl(out_fd, TIOCGWINSZ, &ws) == 0 && ws.ws_row > 0 && ws.ws_col > 0)
		resizeterm(ws.ws_row, ws.ws_col);
}

/* After a wait without a key: the terminal hung up (a key arriving just
 * now shows as POLLIN only, and is read by the next wait). */
static int input_gone(void)
{
	struct pollfd p = { in_fd, POLLIN, 0 };
	return poll(&p, 1, 0) > 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL));
}

static int translate(int c)
{
	switch (c) {
	case KEY_UP: return TK_UP;
	case KEY_DOWN: return TK_DOWN;
	case KEY_LEFT: return TK_LEFT;
	case KEY_RIGHT: return TK_RIGHT;
	case KEY_HOME: return TK_HOME;
	case KEY_END: return TK_END;
	case KEY_PPAGE: return TK_PGUP;
	case KEY_NPAGE: return TK_PGDN;
	case KEY_ENTER: case '\n': case '\r': return TK_ENTER;
	case KEY_BACKSPACE: case 127: case 8: return TK_BACKSPACE;
	case KEY_DC: return TK_DELETE;
	case 27: return TK_ESC;
	case KEY_RESIZE: return TK_RESIZE;
	default: return c >= 0 && c < 256 ? c : TK_NONE;
	}
}

int screen_key(void)
{
	for (;;) {
		int c;
		if (tui_sig_winch) {
			tui_sig_winch = 0;
			resize_from_tty();
			return TK_RESIZE;
		}
		if (tui_sig_int)
			return TK_NONE;
		c = getch();
		if (c != ERR)
			return translate(c);
		if (!tui_sig_int && !tui_sig_winch && input_gone())
			return TK_EOF;
	}
}

/* ---- drawing helpers ---- */

static void use(attr_t a)
{
	attrset((int)a); /* curses takes the attributes as an int */
}

/* Text at (y, x), clipped to w columns. */
static void put(int y, int x, int w, attr_t a, const char *fmt, ...)
	__attribute__((format(printf, 5, 6)));
static void put(int y, int x, int w, attr_t a, const char *fmt, ...)
{
	char buf[1024];
	va_list ap;

	if (w <= 0 || y < 0 || y >= LINES || x >= COLS)
		return;
	if (x + w > COLS)
		w = COLS - x;
	va_start(ap, fmt);
	vsnprintf(buf, sizeof buf, fmt, ap);
	va_end(ap);
	use(a);
	mvaddnstr(y, x, buf, w);
	use(A_NORMAL);
}

static void fill(int y, int x, int w, attr_t a)
{
	use(a);
	mvhline(y, x, ' ', w);
	use(A_NORMAL);
}

/* A number as the panels show it: fixed decimals, "-" when not known. */
static void num(char *buf, size_t size, double v, int dec)
{
	if (isnan(v))
		snprintf(buf, size, "-");
	else
		snprintf(buf, size, "%.*f", dec, fabs(v) < 0.5 * pow(10, -dec) ? 0.0 : v);
}

/* ---- the panels ---- */

static const char *file_name(const struct session *s)
{
	const char *f = s->file, *slash;
	if (!f)
		return "(no file)";
	slash = strrchr(f, '/');
	return slash && slash[1] ? slash + 1 : f;
}

static void draw_title(const struct tui *t)
{
	const struct tui_rect *r = &t->lay.title;
	const struct session *s = t->s;

	fill(r->y, r->x, r->w, at.title);
	put(r->y, r->x, r->w, at.title | A_BOLD, " hardpoint  %s%s | %s | target %s",
	    file_name(s), session_dirty(s) ? " [modified]" : "", kind_name(s->d.g.kind),
	    steer_target_name(s->d.steer.target));
}

/* "fixed", or the axes the optimizer may move ("z", "xyz"). */
static void free_mark(const struct tui *t, int pt, char *buf, size_t size)
{
	char axes[4] = "";
	size_t k = 0;
	for (int a = 0; a < 3; a++)
		if (tui_point_free(t->s, pt, a))
			axes[k++] = "xyz"[a];
	axes[k] = '\0';
	snprintf(buf, size, "%s", k ? axes : "fixed");
}

static int warned_point(const struct tui_model *m, int pt)
{
	for (size_t i = 0; i < m->nwarn; i++)
		if (m->warn[i].points & (1u << pt))
			return 1;
	return 0;
}

static void draw_point(const struct tui *t, int pt, int y)
{
	const struct tui_rect *r = &t->lay.points;
	const struct geom *g = &t->s->d.g;
	int has = geom_has(g, pt), used = kind_uses(g->kind, pt);
	attr_t base = used ? A_NORMAL : at.dim;
	char v[32], fr[16];

	put(y, r->x + 1, 3, base | A_BOLD, "%s", geom_point_name(pt));
	if (warned_point(&t->m, pt)) /* named by a plausibility warning */
		put(y, r->x + 1 + (int)strlen(geom_point_name(pt)), 1, at.err | A_BOLD, "!");
	for (int a = 0; a < 3; a++) {
		double x = a == 0 ? g->pt[pt].x : a == 1 ? g->pt[pt].y : g->pt[pt].z;
		int sel = pt == t->row && a == t->col;
		num(v, sizeof v, has ? x : NAN, 3);
		put(y, r->x + 4 + 10 * a, 10, sel ? at.sel : base, "%10s", v);
	}
	free_mark(t, pt, fr, sizeof fr);
	put(y, r->x + 35, r->w - 35, base, "%s", has ? fr : "-");
}

/* The first point row shown: the list scrolls to keep the cursor in its
 * n visible rows, so any number of points fits the panel. */
static int first_point(const struct tui *t, int n)
{
	return n > 0 && t->row >= n ? t->row - n + 1 : 0;
}

static void draw_points(const struct tui *t)
{
	const struct tui_rect *r = &t->lay.points;
	int y = r->y;

	put(y++, r->x + 1, r->w - 1, at.head, "Hard points (mm)    step %g mm", tui_steps[t->step]);
	put(y++, r->x + 1, r->w - 1, A_UNDERLINE, "%-3s%10s%10s%10s %-6s", "pt", "x", "y", "z", "free");
	for (int pt = first_point(t, r->h - 3); pt < PT_COUNT && y < r->y + r->h - 1; pt++)
		draw_point(t, pt, y++);
	put(r->y + r->h - 1, r->x + 1, r->w - 1, at.dim, "%s: %s", geom_point_name(t->row),
	    kind_point_summary(t->s->d.g.kind, t->row));
}

/* The info panel is a list of lines drawn while there is room; compact
 * (two statics a line, one-line Ackermann and warnings first; the cost's
 * breakdown as far as there is room) when the full form would not fit,
 * as at 80x24.  Every line of both
 * forms fits the panel of an 80-column screen (36 columns). */
struct lines { int y, x, w, end, compact, why_shown; };

static void line(struct lines *l, attr_t a, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
static void line(struct lines *l, attr_t a, const char *fmt, ...)
{
	char buf[1024];
	va_list ap;

	if (l->y >= l->end)
		return;
	va_start(ap, fmt);
	vsnprintf(buf, sizeof buf, fmt, ap);
	va_end(ap);
	put(l->y++, l->x, l->w, a, "%s", buf);
}

/* "  " and text, broken at a space onto a second line if it is wider than
 * the panel (a reason must not lose its end). */
static void wrapped(struct lines *l, attr_t a, const char *text)
{
	int room = l->w - 2, len = (int)strlen(text), cut = len;

	if (len > room) {
		for (cut = room; cut > 0 && text[cut] != ' '; cut--)
			;
		if (cut == 0)
			cut = room;
	}
	line(l, a, "  %.*s", cut, text);
	if (cut < len)
		line(l, a, "  %s", text + cut + (text[cut] == ' '));
}

static void value_line(struct lines *l, const char *name, double v, const char *unit)
{
	char b[32];
	num(b, sizeof b, v, 3);
	line(l, A_NORMAL, "  %-7s%8s %s", name, b, unit);
}

/* The sweep's range of characteristic id, named and unit from the table. */
static void range_line(struct lines *l, const struct tui_model *m, int id)
{
	char lo[32], hi[32];
	num(lo, sizeof lo, m->lo[id], 3);
	num(hi, sizeof hi, m->hi[id], 3);
	line(l, A_NORMAL, "  %-7s%8s .. %s %s", charac_info(id)->name, lo, hi, charac_info(id)->unit);
}

/* The design pose's statics: tui_statics_ids (tui-model.c), which the
 * model computes. */
static void statics(struct lines *l, const struct tui *t)
{
	const struct tui_model *m = &t->m;
	const struct charac *c = &m->at_design;
	int ok = m->rig_ok && c->status == SOLVE_OK;
	char v[4][32];

	if (!m->rig_ok && !l->why_shown)
		line(l, at.err, "%s", m->why);
	line(l, at.head, "Statics at design%s%s", ok || !m->rig_ok ? "" : ": ",
	     ok || !m->rig_ok ? "" : solve_reason(c->status));
	if (!l->compact) {
		value_line(l, "caster", ok ? c->v[CH_CASTER] : NAN, "deg");
		value_line(l, "KPI", ok ? c->v[CH_KPI] : NAN, "deg");
		value_line(l, "scrub", ok ? c->v[CH_SCRUB] : NAN, "mm");
		value_line(l, "trail", ok ? c->v[CH_TRAIL] : NAN, "mm");
	} else {
		num(v[0], sizeof v[0], ok ? c->v[CH_CASTER] : NAN, 3);
		num(v[1], sizeof v[1], ok ? c->v[CH_KPI] : NAN, 3);
		num(v[2], sizeof v[2], ok ? c->v[CH_SCRUB] : NAN, 3);
		num(v[3], sizeof v[3], ok ? c->v[CH_TRAIL] : NAN, 3);
		line(l, A_NORMAL, "  caster %8s KPI   %8s deg", v[0], v[1]);
		line(l, A_NORMAL, "  scrub  %8s trail %8s mm", v[2], v[3]);
	}
	{ /* the roll centre and anti-dive share a line (help roll-centre) */
		char rc[32], ad[32];
		num(rc, sizeof rc, ok ? c->v[CH_RC_HEIGHT] : NAN, 1);
		num(ad, sizeof ad, ok ? c->v[CH_ANTI_DIVE] : NAN, 1);
		line(l, A_NORMAL, "  %-7s%7s mm anti-dive %s%%", "RC", rc, ad);
	}
}

static void sweep_ranges(struct lines *l, const struct tui *t)
{
	const struct tui_model *m = &t->m;
	const struct range *tr = &t->s->d.travel;

	line(l, at.head, "Over travel %g..%g mm, %zu poses", tr->from, tr->to, m->sweep.n);
	for (int i = 0; i < TUI_NRANGES_NARROW; i++)
		range_line(l, m, tui_range_ids[i]);
	if (m->nfail) {
		char why[200];
		snprintf(why, sizeof why, "%zu not solved, first at %g mm: %s", m->nfail, m->fail_travel,
		         solve_reason(m->fail_status));
		wrapped(l, at.fail, why);
	}
}

static void ackermann(struct lines *l, const struct tui *t)
{
	const struct tui_model *m = &t->m;
	char pct[32];

	if (m->ack_status != SOLVE_OK) {
		line(l, at.head, "Ackermann - at inner %g deg", TUI_ACK_INNER);
		if (!l->compact)
			line(l, at.fail, "  %s", m->ack_why);
		return;
	}
	num(pct, sizeof pct, m->ack_pct, 1);
	if (l->compact) {
		line(l, at.head, "Ackermann %s%% @%g deg, err %+.2f", pct, TUI_ACK_INNER, m->ack_err);
		return;
	}
	line(l, at.head, "Ackermann %s %% at inner %g deg", pct, TUI_ACK_INNER);
	line(l, A_NORMAL, "  left: outer %.3f, err %+.3f deg", m->ack_out, m->ack_err);
}

static double pct(double part, double total)
{
	return total > 0 ? 100 * part / total : 0;
}

/* The term over 90 % of the cost (as `cost` warns of it), if any: the
 * steering part or a characteristic's (squares form). */
static int cost_dominant(const struct cost_result *c, const char **name, double *share)
{
	*name = "steering";
	*share = pct(c->steer_part, c->total);
	for (int k = 0; k < CC_COUNT && *share <= 90; k++) {
		*name = cost_char_name(k);
		*share = pct(c->by_char[k], c->total);
	}
	return c->ok && *share > 90;
}

/* The cost as `cost` reports it, each term's share of it, in lines of at
 * most 36 columns. */
static void cost(struct lines *l, const struct tui *t)
{
	const struct cost_result *c = &t->m.cost;
	const char *name;
	double share;

	if (!c->ok) {
		line(l, at.head, "Cost");
		wrapped(l, at.err, c->why ? c->why : "cannot be computed");
		return;
	}
	line(l, at.head, "Cost %.6g%s", c->total, c->failed ? " with penalty" : "");
	if (cost_dominant(c, &name, &share)) /* as `cost` warns: one term over 90 % */
		line(l, at.err, "  ! %s is %.1f %% of it", name, share);
	else
		line(l, A_NORMAL, "  travel %.1f %%  steer %.1f %%", pct(c->travel_part, c->total),
		     pct(c->steer_part, c->total));
	if (c->failed)
		line(l, at.fail, "  %zu of %zu poses fail: +%.3g", c->failed, c->poses, c->penalty);
	line(l, A_NORMAL, "  toe %.1f  camber %.1f  track %.1f %%", pct(c->by_char[CC_TOE], c->total),
	     pct(c->by_char[CC_CAMBER], c->total), pct(c->by_char[CC_TRACK], c->total));
	line(l, A_NORMAL, "  caster %.1f  kpi %.1f  rc %.1f %%", pct(c->by_char[CC_CASTER], c->total),
	     pct(c->by_char[CC_KPI], c->total), pct(c->by_char[CC_RC], c->total));
}

/* The plausibility warnings (`check`): by name and points, one a line,
 * or (compact) their names on one line; the points are marked ! too. */
static void warnings(struct lines *l, const struct tui *t)
{
	const struct tui_model *m = &t->m;
	char names[160] = "";
	size_t n = 0;

	if (!m->nwarn)
		return;
	if (!l->compact) {
		line(l, at.err, "Warnings (:check)");
		for (size_t i = 0; i < m->nwarn; i++) {
			char pts[64] = "";
			size_t k = 0;
			for (int p = 0; p < PT_COUNT; p++)
				if (m->warn[i].points & (1u << p))
					k += (size_t)snprintf(pts + k, sizeof pts - k, "%s%s", k ? "," : "",
					                      geom_point_name(p));
			line(l, at.err, "  %s %s", sanity_info((int)m->warn[i].id)->name, pts);
		}
		return;
	}
	for (size_t i = 0; i < m->nwarn && n < sizeof names; i++)
		n += (size_t)snprintf(names + n, sizeof names - n, "%s%s", i ? " " : "",
		                      sanity_info((int)m->warn[i].id)->name);
	line(l, at.err, "! %s", names);
}

/* Rows of the full form of the info panel. */
static int full_rows(const struct tui *t)
{
	const struct tui_model *m = &t->m;

	return !m->rig_ok + 6 + 4 + 2 * (m->nfail > 0) + 2 + (m->cost.ok ? 4 + (m->cost.failed > 0) : 3) +
	       (m->nwarn ? 1 + (int)m->nwarn : 0);
}

/* The selected coordinate's sensitivities: the metrics the view shows
 * first (its ranges, statics, roll centre, Ackermann and cost; the
 * statics two a line), so that they fit the info panel of an 80 x 24
 * screen, then the others while there is room. */
static void sens_value(char *buf, size_t size, double d)
{
	if (isnan(d))
		snprintf(buf, size, "-");
	else
		snprintf(buf, size, "%.3g", d);
}

static void sensitivities(struct lines *l, const struct tui *t)
{
	static const int rows[][2] = {
		{ MT_TOE_RANGE, -1 }, { MT_TOE_BUMP, -1 }, { MT_CAMBER_CHANGE, -1 }, { MT_CAMBER_GAIN, -1 },
		{ MT_TRACK_RANGE, -1 }, { MT_CASTER, MT_KPI }, { MT_SCRUB, MT_TRAIL }, { MT_RC_HEIGHT, -1 },
		{ MT_ANTI_DIVE, -1 }, { MT_ACKERMANN, -1 }, { MT_COST, -1 },
		{ MT_TOE_REBOUND, -1 }, { MT_RC_MIGRATION, -1 }, { MT_ANTI_LIFT, -1 }, { MT_STEER_ERROR, -1 },
	};
	const double *d = t->m.sens_d;

	line(l, at.head, "d metric / d %s.%c per mm (S: back)", geom_point_name(t->row), "xyz"[t->col]);
	for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
		const struct metric_info *a = metric_info(rows[i][0]);
		const char *unit = *a->unit ? a->unit : "1";
		char va[32], vb[32];
		sens_value(va, sizeof va, d[rows[i][0]]);
		if (rows[i][1] < 0) {
			line(l, d[rows[i][0]] == 0 ? at.dim : A_NORMAL, "  %-14s%10s %s/mm", a->name, va, unit);
			continue;
		}
		sens_value(vb, sizeof vb, d[rows[i][1]]);
		line(l, d[rows[i][0]] == 0 && d[rows[i][1]] == 0 ? at.dim : A_NORMAL, "  %-6s %7s %-5s%7s %s/mm",
		     a->name, va, metric_info(rows[i][1])->name, vb, unit);
	}
}

/* A wide screen's design column: the statics, more of them, and more
 * characteristics' ranges over travel. */
static void design_column(struct lines *l, const struct tui *t)
{
	const struct tui_model *m = &t->m;
	const struct charac *c = &m->at_design;
	int ok = m->rig_ok && c->status == SOLVE_OK;

	statics(l, t);
	value_line(l, "anti-lift", ok ? c->v[CH_ANTI_LIFT] : NAN, "%");
	value_line(l, "RC lat", ok ? c->v[CH_RC_LATERAL] : NAN, "mm");
	sweep_ranges(l, t);
	for (int i = TUI_NRANGES_NARROW; i < TUI_NRANGES; i++)
		range_line(l, m, tui_range_ids[i]);
}

/* Rows of the wide form's columns. */
static int design_rows(const struct tui *t)
{
	return !t->m.rig_ok + 6 + 2 + 4 + 2 * (t->m.nfail > 0) + 3;
}

static int result_rows(const struct tui *t)
{
	const struct tui_model *m = &t->m;
	return 2 + (m->cost.ok ? 4 + (m->cost.failed > 0) : 3) + (m->nwarn ? 1 + (int)m->nwarn : 0);
}

/* At 120 columns and more the info panel is two columns of the 80-column
 * panel's width: the design's figures, and the results (Ackermann, cost,
 * warnings) beside them. */
#define INFO_COLUMN 38
static void draw_info_wide(const struct tui *t, const struct tui_rect *r)
{
	int half = r->w / 2;
	int y = r->y + !t->m.rig_ok; /* why the design cannot be solved: across both */
	struct lines a = { y, r->x + 2, half - 2, r->y + r->h, 0, 1 };
	struct lines b = { y, r->x + half + 2, r->w - half - 2, r->y + r->h, 0, 1 };

	if (!t->m.rig_ok)
		put(r->y, r->x + 2, r->w - 2, at.err, "%s", t->m.why);
	a.compact = design_rows(t) > r->h;
	b.compact = result_rows(t) > r->h;
	design_column(&a, t);
	if (b.compact)
		warnings(&b, t);
	ackermann(&b, t);
	cost(&b, t);
	if (!b.compact)
		warnings(&b, t);
}

static void draw_info(const struct tui *t)
{
	const struct tui_rect *r = &t->lay.info;
	struct lines l = { r->y, r->x + 2, r->w - 2, r->y + r->h, full_rows(t) > r->h, 0 };

	use(at.dim);
	mvvline(r->y, r->x, ACS_VLINE, r->h);
	use(A_NORMAL);
	if (!t->sens && r->w >= 2 * INFO_COLUMN) {
		draw_info_wide(t, r);
		return;
	}
	if (t->sens) {
		sensitivities(&l, t);
		return;
	}
	if (l.compact) /* warnings first: they are what is most wrong */
		warnings(&l, t);
	statics(&l, t);
	sweep_ranges(&l, t);
	ackermann(&l, t);
	cost(&l, t);
	if (!l.compact)
		warnings(&l, t);
}

static attr_t cell_attr(int cls)
{
	switch (cls) {
	case CELL_CURVE: return at.curve;
	case CELL_FAIL: return at.fail;
	case CELL_ZERO: return at.zero;
	case CELL_AXIS: return at.dim;
	default: return A_NORMAL;
	}
}

static void draw_grid(const struct tui *t, int y0)
{
	const struct tui_plot *p = &t->plot;
	for (int r = 0; r < p->h && y0 + r < LINES; r++)
		for (int c = 0; c < p->w && c < COLS; c++) {
			int k = r * p->w + c;
			if (p->ch[k] != ' ')
				mvaddch(y0 + r, c, (chtype)(unsigned char)p->ch[k] | cell_attr(p->cls[k]));
		}
}

static void draw_gnuplot(const struct tui *t, int y0, int h)
{
	const char *p = sb_str(&t->gplot);
	for (int r = 0; r < h && *p; r++) {
		size_t n = strcspn(p, "\n");
		put(y0 + r, 0, t->lay.curve.w, A_NORMAL, "%.*s", (int)n, p);
		p += n + (p[n] == '\n');
	}
}

static void draw_curve(const struct tui *t)
{
	const struct tui_rect *r = &t->lay.curve;
	const struct tui_model *m = &t->m;
	const struct charac_info *in = charac_info(tui_curve_id(t->curve));

	use(at.dim);
	mvhline(r->y, r->x, ACS_HLINE, r->w);
	use(A_NORMAL);
	put(r->y, r->x + 2, r->w - 2, at.head, " %s%s%s%s over %s (mm), %s 0 ", in->name,
	    *in->unit ? " (" : "", in->unit, *in->unit ? ")" : "", tui_axis_name(m->axis),
	    m->axis == AXIS_RACK ? "travel" : "rack");
	if (m->curve_fail) {
		char note[256];
		int n = snprintf(note, sizeof note, " %zu of %zu poses not solved: %s ", m->curve_fail,
		                 m->ncurve, m->rig_ok ? solve_reason(m->curve_status) : m->why);
		int x = r->w - n - 2 > r->w / 2 ? r->w - n - 2 : r->w / 2;
		put(r->y, x, r->w - x, at.fail, "%s", note);
	}
	if (t->gnuplot)
		draw_gnuplot(t, r->y + 1, r->h - 1);
	else
		draw_grid(t, r->y + 1);
}

/* A braille cell: U+2800 + its dots, in UTF-8. */
static void braille(int y, int x, unsigned char dots, attr_t a)
{
	char u[4] = { (char)0xE2, (char)(0xA0 | (dots >> 6)), (char)(0x80 | (dots & 0x3F)), '\0' };

	use(a);
	mvaddstr(y, x, u);
	use(A_NORMAL);
}

static void draw_geom(const struct tui *t)
{
	const struct tui_rect *r = &t->lay.geom;
	const struct tui_geo *g = &t->geo_pic;

	use(at.dim);
	mvvline(r->y, r->x, ACS_VLINE, r->h);
	use(A_NORMAL);
	put(r->y, r->x + 2, r->w - 2, at.head, " %s view at design, a cell %.0f mm (V) ",
	    view_name((enum view_kind)t->geo_view), g->mm);
	if (*g->why) {
		put(r->y + 2, r->x + 2, r->w - 2, at.err, "%s", g->why);
		return;
	}
	for (int y = 0; y < g->h && r->y + 1 + y < LINES; y++)
		for (int x = 0; x < g->w && r->x + 1 + x < COLS; x++) {
			size_t k = (size_t)y * (size_t)g->w + (size_t)x;
			attr_t a = at.geo[g->cls[k] <= GEO_WARN ? g->cls[k] : GEO_BLANK];
			if (g->ch[k] != ' ' || !g->braille)
				mvaddch(r->y + 1 + y, r->x + 1 + x, (chtype)(unsigned char)g->ch[k] | a);
			else if (g->dots[k])
				braille(r->y + 1 + y, r->x + 1 + x, g->dots[k], a);
		}
}

static void draw_prompt(const struct tui *t)
{
	const struct tui_rect *r = &t->lay.message;
	const struct tui_prompt *p = &t->prompt;
	int w = t->lay.w, lw = (int)strlen(p->label), room = w - lw - 1, first = 0;

	if (room < 1)
		room = 1;
	if ((int)p->cur >= room)
		first = (int)p->cur - room + 1;
	put(r->y, 0, w, A_BOLD, "%s", p->label);
	if (!p->yesno)
		put(r->y, lw, w - lw, A_NORMAL, "%s", p->text + first);
	move(r->y, lw + (p->yesno ? 0 : (int)p->cur - first));
	curs_set(1);
}

static void draw_message_line(const struct tui *t)
{
	const struct tui_rect *r = &t->lay.message;

	fill(r->y, 0, t->lay.w, A_NORMAL);
	curs_set(0);
	if (t->prompt.active)
		draw_prompt(t);
	else if (t->msg[0])
		put(r->y, 0, t->lay.w, t->msg_err ? at.err : A_NORMAL, "%s", t->msg);
	else
		put(r->y, 0, t->lay.w, at.dim, "arrows select, + - nudge, Enter types a value, : command, ? keys, q %s",
		    t->standalone ? "quits" : "returns to the prompt");
}

static void draw_status(const struct tui *t)
{
	const struct tui_rect *r = &t->lay.status;
	const struct geom *g = &t->s->d.g;
	char v[32];

	num(v, sizeof v, geom_has(g, t->row) ? (t->col == 0 ? g->pt[t->row].x : t->col == 1 ?
	    g->pt[t->row].y : g->pt[t->row].z) : NAN, 3);
	char f[4][64], text[256] = "";
	int room = r->w - 20;

	fill(r->y, 0, r->w, at.title);
	/* whole fields while they fit beside the keys: a number never loses
	 * its unit ("ms" cut to "m" read as metres) */
	snprintf(f[0], sizeof f[0], " %s.%c = %s mm", geom_point_name(t->row), "xyz"[t->col], v);
	snprintf(f[1], sizeof f[1], " | step %g mm", tui_steps[t->step]);
	snprintf(f[2], sizeof f[2], " | curve %s", charac_info(tui_curve_id(t->curve))->name);
	snprintf(f[3], sizeof f[3], " | frame %.2f ms", t->frame_ms);
	for (int i = 0; i < 4 && (int)(strlen(text) + strlen(f[i])) <= room; i++)
		strcat(text, f[i]);
	put(r->y, 0, r->w, at.title, "%s", text);
	put(r->y, r->w - 20, 20, at.title, "%20s", t->standalone ? "? keys  q quit " : "? keys  q leave ");
}

/* Words of text wrapped into lines of at most w columns, centred. */
static void draw_too_small(const struct tui *t)
{
	char text[160], *p = text;
	int y = LINES / 2 - 1, w = COLS > 1 ? COLS : 1;

	snprintf(text, sizeof text, "need %dx%d (now %dx%d): enlarge the window; q %s",
	         TUI_MIN_W, TUI_MIN_H, COLS, LINES, t->standalone ? "quits" : "leaves");
	if (LINES < 8)
		y = 0;
	while (*p && y < LINES) {
		int n = (int)strlen(p), cut = n;
		if (n > w) {
			for (cut = w; cut > 0 && p[cut] != ' '; cut--)
				;
			if (cut == 0)
				cut = w;
		}
		put(y < 0 ? 0 : y, (w - cut) / 2 > 0 ? (w - cut) / 2 : 0, w, A_BOLD, "%.*s", cut, p);
		y++;
		p += cut;
		while (*p == ' ')
			p++;
	}
}

static void draw_pager(const struct tui *t)
{
	const char *text = sb_str(&t->pager);
	int rows = t->lay.h - 2, w = t->lay.w, total = tui_text_rows(text, w), last;

	fill(0, 0, w, at.title);
	put(0, 0, w, at.title | A_BOLD, " %s", t->pager_title);
	int len;
	const char *p = tui_text_row(text, w, t->pager_top, &len);
	for (int r = 0; r < rows && p; r++) {
		put(1 + r, 0, w, A_NORMAL, "%.*s", len, p);
		p = tui_text_row(p, w, 1, &len); /* rows count from any row's start */
	}
	last = t->pager_top + rows < total ? t->pager_top + rows : total;
	fill(t->lay.h - 1, 0, w, at.title);
	put(t->lay.h - 1, 0, w, at.title, " lines %d-%d of %d | Up Down PgUp PgDn Home End scroll | q closes",
	    total ? t->pager_top + 1 : 0, last, total);
}

void screen_draw(struct tui *t)
{
	erase();
	curs_set(0);
	if (t->lay.too_small)
		draw_too_small(t);
	else if (t->mode == MODE_PAGER)
		draw_pager(t);
	else {
		draw_title(t);
		draw_points(t);
		if (t->geo)
			draw_geom(t);
		else
			draw_info(t);
		draw_curve(t);
		draw_status(t);
		draw_message_line(t);
	}
	if (t->lay.too_small && t->prompt.active)
		draw_message_line(t); /* a question must show even here */
	wnoutrefresh(stdscr);
}

void screen_draw_message(struct tui *t)
{
	if (t->lay.too_small || t->mode == MODE_PAGER)
		return;
	draw_message_line(t);
	wnoutrefresh(stdscr);
	doupdate();
}
