/* loop.c - programs of commands with blocks, loops and $variables. */
#include "loop.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cmd.h"
#include "handlers.h"
#include "strbuf.h"
#include "engine.h"

void prog_init(struct prog *p)
{
	memset(p, 0, sizeof *p);
}

void prog_clear(struct prog *p)
{
	for (size_t i = 0; i < p->n; i++)
		free(p->it[i].argv);
	p->n = 0;
	p->depth = 0;
}

void prog_free(struct prog *p)
{
	prog_clear(p);
	free(p->it);
	prog_init(p);
}

static struct item *push(struct prog *p, enum item_kind k, long line)
{
	struct item *it;
	if (p->n == p->cap) {
		p->cap = p->cap ? 2 * p->cap : 16;
		p->it = xrealloc(p->it, p->cap * sizeof *p->it);
	}
	it = &p->it[p->n++];
	memset(it, 0, sizeof *it);
	it->kind = k;
	it->line = line;
	return it;
}

/* A command of words w[0..n): argv and the strings in one allocation. */
static void push_cmd(struct prog *p, char **w, int n, long line)
{
	size_t len = 0;
	struct item *it;
	char *q;

	for (int i = 0; i < n; i++)
		len += strlen(w[i]) + 1;
	it = push(p, ITEM_CMD, line);
	it->argc = n;
	it->argv = xmalloc((size_t)(n + 1) * sizeof *it->argv + len);
	q = (char *)(it->argv + n + 1);
	for (int i = 0; i < n; i++) {
		size_t l = strlen(w[i]) + 1;
		memcpy(q, w[i], l);
		it->argv[i] = q;
		q += l;
	}
	it->argv[n] = NULL;
}

static int is_for(const struct item *it)
{
	return it->kind == ITEM_CMD && it->argc > 0 && strcasecmp(it->argv[0], "for") == 0;
}

static int add_brace(struct prog *p, int opening, long line, const char **why)
{
	if (opening) {
		if (p->n == 0 || !is_for(&p->it[p->n - 1])) {
			*why = "'{' must follow 'for VAR in WORD...' or 'for VAR = FROM TO STEP'";
			return -1;
		}
		if (p->depth >= LOOP_MAX_DEPTH) {
			static char msg[64];
			snprintf(msg, sizeof msg, "loops nested more than %d deep", LOOP_MAX_DEPTH);
			*why = msg;
			return -1;
		}
		p->unclosed[p->depth++] = p->n;
		push(p, ITEM_OPEN, line);
		return 0;
	}
	if (p->depth == 0) {
		*why = "'}' without a 'for ... {' to close";
		return -1;
	}
	p->it[p->unclosed[--p->depth]].match = p->n;
	push(p, ITEM_CLOSE, line);
	return 0;
}

/* Cut the words of one ';'-piece at the words '{' and '}'. */
static int add_words(struct prog *p, char **w, int n, long line, const char **why)
{
	int start = 0;
	for (int i = 0; i <= n; i++) {
		int brace = i < n && (strcmp(w[i], "{") == 0 || strcmp(w[i], "}") == 0);
		if (i < n && !brace)
			continue;
		if (i > start)
			push_cmd(p, w + start, i - start, line);
		if (brace && add_brace(p, w[i][0] == '{', line, why) < 0)
			return -1;
		start = i + 1;
	}
	return 0;
}

int prog_add_line(struct prog *p, const char *line, long lineno, const char **why)
{
	char buf[CMD_MAX_LINE + 2], *argv[CMD_MAX_ARGS];
	const char *rest;
	size_t len = strlen(line);
	int depth = p->depth; /* the loops open before this line */

	if (len > CMD_MAX_LINE) {
		static char msg[64];
		snprintf(msg, sizeof msg, "line longer than %d bytes", CMD_MAX_LINE);
		*why = msg;
		goto fail;
	}
	if ((*why = cmd_check_bytes(line)) != NULL)
		goto fail;
	memcpy(buf, line, len + 1);
	for (char *q = buf; q; q = (char *)rest) {
		int argc = cmd_split(q, argv, CMD_MAX_ARGS, &rest, why);
		if (argc < 0 || add_words(p, argv, argc, lineno, why) < 0)
			goto fail;
	}
	if (p->n > LOOP_MAX_ITEMS) {
		static char msg[64];
		snprintf(msg, sizeof msg, "a loop of more than %d commands", LOOP_MAX_ITEMS);
		*why = msg;
		goto fail;
	}
	return 0;
fail:
	prog_free(p);
	p->skip = depth;
	prog_skip_line(p, line); /* what the line itself closes */
	return -1;
}

void prog_skip_line(struct prog *p, const char *line)
{
	char buf[CMD_MAX_LINE + 2], *argv[CMD_MAX_ARGS];
	const char *rest, *why;
	size_t len = strlen(line);

	if (len > CMD_MAX_LINE)
		return;
	memcpy(buf, line, len + 1);
	for (char *q = buf; q && p->skip > 0; q = (char *)rest) {
		int argc = cmd_split(q, argv, CMD_MAX_ARGS, &rest, &why);
		if (argc < 0)
			return; /* a broken piece: its words are not read */
		for (int i = 0; i < argc && p->skip > 0; i++)
			p->skip += (strcmp(argv[i], "{") == 0) - (strcmp(argv[i], "}") == 0);
	}
}

/* ---- running ---- */

static int run_range(struct session *s, const struct prog *p, size_t from, size_t to);

/* cmd.h: a line is a program of its own, whose braces close on it. */
int cmd_run_line(struct session *s, const char *line)
{
	struct prog p;
	const char *why;
	int rc;

	prog_init(&p);
	if (prog_add_line(&p, line, s->loc ? s->loc->line : 0, &why) < 0)
		return session_err(s, "%s", why);
	if (p.depth > 0) {
		prog_free(&p);
		return session_err(s, "'{' without its '}' on this line (a loop over several lines "
		                   "belongs in a command file)");
	}
	if (s->runs++ == 0)
		s->loop_done = 0; /* a line at the prompt or of -c: a run of its own */
	rc = prog_run(s, &p);
	s->runs--;
	prog_free(&p);
	return rc;
}



static const struct loop_frame *find_var(const struct session *s, const char *name, size_t len)
{
	for (const struct loop_frame *l = s->loop; l; l = l->up)
		if (strlen(l->name) == len && strncmp(l->name, name, len) == 0)
			return l;
	return NULL;
}

static size_t name_len(const char *p)
{
	size_t k = 0;
	if (!(isalpha((unsigned char)p[0]) || p[0] == '_'))
		return 0;
	while (isalnum((unsigned char)p[k]) || p[k] == '_')
		k++;
	return k;
}

/* Word w with $NAME, ${NAME} replaced by loop values and $$ by $. */
static int expand_word(struct session *s, const char *w, struct strbuf *b)
{
	for (const char *p = w; *p; ) {
		const struct loop_frame *l;
		size_t k;
		size_t brace;
		if (*p != '$') {
			size_t run = strcspn(p, "$");
			sb_printf(b, "%.*s", (int)run, p);
			p += run;
			continue;
		}
		if (p[1] == '$') {
			sb_add(b, "$");
			p += 2;
			continue;
		}
		brace = p[1] == '{' ? 1 : 0;
		k = name_len(p + 1 + brace);
		if (k == 0 || (brace && p[2 + k] != '}'))
			return session_err(s, "'%.40s': expected a variable name after '$' (or $$ for a $)", w);
		if (!(l = find_var(s, p + 1 + brace, k)))
			return session_err(s, "unknown variable '$%.*s' (variables are the names of running 'for' loops)",
			                   (int)k, p + 1 + brace);
		sb_add(b, l->value);
		p += 1 + brace + k + brace;
	}
	return 0;
}

static int run_cmd(struct session *s, const struct item *it)
{
	struct strbuf b[CMD_MAX_ARGS];
	char *argv[CMD_MAX_ARGS + 1];
	char plain[CMD_MAX_LINE + 2]; /* the words without '$': a command may change its words */
	size_t used = 0;
	int rc = 0, n = 0, nb = 0;

	if (s->interrupted)
		return session_err(s, "interrupted");
	for (; n < it->argc && rc == 0; n++) {
		const char *w = it->argv[n];
		size_t len = strlen(w) + 1;
		int dollar = strchr(w, '$') != NULL;
		if (!dollar && used + len <= sizeof plain) { /* no allocation for the usual word */
			argv[n] = memcpy(plain + used, w, len);
			used += len;
			continue;
		}
		sb_init(&b[nb]);
		if (dollar)
			rc = expand_word(s, w, &b[nb]);
		else
			sb_add(&b[nb], w);
		argv[n] = b[nb].p ? b[nb].p : (char *)"";
		nb++;
	}
	argv[n] = NULL;
	if (rc == 0)
		rc = cmd_run_argv(s, n, argv);
	while (nb > 0)
		sb_free(&b[--nb]);
	return rc;
}

/* The values of a loop header "for VAR in W..." or "for VAR = F T S". */
struct values { char **words; size_t n; struct range r; int is_range, decimals; };

static int decimals_of(const char *t)
{
	const char *dot = strchr(t, '.');
	if (strpbrk(t, "eE"))
		return -1;
	return dot ? (int)strspn(dot + 1, "0123456789") : 0;
}

static int parse_header(struct session *s, char **argv, int argc, struct values *v)
{
	if (argc < 4 || name_len(argv[1]) != strlen(argv[1]) || strlen(argv[1]) > 32)
		return session_err(s, "for: usage: for VAR in WORD... { ... } | for VAR = FROM TO STEP { ... }");
	if (find_var(s, argv[1], strlen(argv[1])))
		return session_err(s, "for: '%s' is already the variable of a loop around this one", argv[1]);
	memset(v, 0, sizeof *v);
	if (strcmp(argv[2], "in") == 0) {
		v->words = argv + 3;
		v->n = (size_t)(argc - 3);
		for (size_t i = 0; i < v->n; i++)
			if (strlen(v->words[i]) >= sizeof s->loop->value)
				return session_err(s, "for: value '%.40s...' is longer than 127 bytes", v->words[i]);
		return v->n <= LOOP_MAX_ITER ? 0
		       : session_err(s, "for: %zu values; a loop takes at most %d", v->n, LOOP_MAX_ITER);
	}
	if (strcmp(argv[2], "=") != 0 || argc != 6)
		return session_err(s, "for: expected 'for %s in WORD...' or 'for %s = FROM TO STEP'", argv[1], argv[1]);
	if (arg_range(s, argv + 3, LOOP_MAX_ITER, &v->r) < 0)
		return -1;
	v->is_range = 1;
	v->n = sweep_count(&v->r);
	v->decimals = 0;
	for (int i = 3; i < 6 && v->decimals >= 0; i++) {
		int d = decimals_of(argv[i]);
		v->decimals = d < 0 ? -1 : (d > v->decimals ? d : v->decimals);
	}
	return 0;
}

/* Value i as text: a range value with the decimals its bounds were given
 * with (so -0.3 0.3 0.1 gives 0.0, not 5.6e-17), a list value as is. */
static void value_text(const struct values *v, size_t i, char *out, size_t size)
{
	struct strbuf b;
	double x;

	if (!v->is_range) {
		snprintf(out, size, "%s", v->words[i]);
		return;
	}
	x = sweep_at(&v->r, i);
	sb_init(&b);
	if (v->decimals >= 0)
		sb_printf(&b, "%.*f", v->decimals, x);
	else
		sb_num(&b, x);
	/* no "-0.0" */
	snprintf(out, size, "%s", sb_str(&b) + (b.p[0] == '-' && strspn(b.p, "-0.") == b.n));
	sb_free(&b);
}

enum { REFUSED = -2 }; /* run_loop: the iteration budget was exceeded */

static int running_loops(const struct session *s)
{
	int k = 0;
	for (const struct loop_frame *l = s->loop; l; l = l->up)
		k++;
	return k;
}

/* A loop of n values inside loops of outer iterations in all: 1 (after
 * the error) if it goes past a bound, counted over every file running
 * (a loop in a sourced file nests in the loops of the file sourcing it):
 * LOOP_MAX_DEPTH loops at once, limits.loops iterations of the whole nest,
 * and limits.loops iterations in all since the run began. */
static int loop_refused(struct session *s, double outer, size_t n)
{
	double limit = (double)s->limits.loops;

	if (running_loops(s) >= LOOP_MAX_DEPTH)
		session_err(s, "loops nested more than %d deep (counting those of the files that "
		            "source this one)", LOOP_MAX_DEPTH);
	else if (outer * (double)n > limit)
		session_err(s, "for: %.0f iterations with the loops around it; at most %ld",
		            outer * (double)n, s->limits.loops);
	else if (s->loop_done + (double)n > limit)
		session_err(s, "for: %zu more iterations would pass the %ld of one run (%.0f done)", n,
		            s->limits.loops, s->loop_done);
	else
		return 0;
	s->loops_stopped = s->loop != NULL; /* the loops around it stop, wherever they run */
	return 1;
}

static int run_loop(struct session *s, const struct prog *p, size_t at)
{
	struct values v;
	struct loop_frame f = { 0 };
	char *argv[CMD_MAX_ARGS + 1];
	struct strbuf b[CMD_MAX_ARGS];
	double outer = s->loop ? s->loop_total : 1;
	int rc = 0, n;

	/* the header's own words may use the variables of outer loops */
	for (n = 0; n < p->it[at].argc && rc == 0; n++) {
		sb_init(&b[n]);
		rc = expand_word(s, p->it[at].argv[n], &b[n]);
		argv[n] = b[n].p ? b[n].p : (char *)"";
	}
	if (rc == 0 && parse_header(s, argv, n, &v) == 0) {
		if (loop_refused(s, outer, v.n)) {
			rc = REFUSED;
		} else {
			f.name = argv[1];
			f.n = v.n;
			f.up = s->loop;
			s->loop = &f;
			s->loop_total = outer * (double)v.n;
			for (size_t i = 0; i < v.n && (rc == 0 || session_keep_going(s)) && !s->quit &&
			                   !s->loops_stopped; i++) {
				f.i = i + 1;
				value_text(&v, i, f.value, sizeof f.value);
				if (s->interrupted) {
					rc = session_err(s, "interrupted");
					break;
				}
				s->loop_done++;
				int r = run_range(s, p, at + 2, p->it[at + 1].match);
				if (r == REFUSED) {
					rc = REFUSED;
					break;
				}
				if (r != 0)
					rc = -1;
			}
			s->loop = f.up;
			s->loop_total = outer;
			if (!s->loop && s->loops_stopped) { /* the outermost: the refusal is done with */
				s->loops_stopped = 0;
				rc = REFUSED;
			}
		}
	} else {
		rc = -1;
	}
	while (n > 0)
		sb_free(&b[--n]);
	return rc;
}

static int run_range(struct session *s, const struct prog *p, size_t from, size_t to)
{
	int rc = 0;

	for (size_t i = from; i < to && !s->quit; i++) {
		const struct item *it = &p->it[i];
		int r;
		if (s->loc)
			s->loc->line = it->line;
		if (is_for(it) && i + 1 < to && p->it[i + 1].kind == ITEM_OPEN) {
			r = run_loop(s, p, i);
			i = p->it[i + 1].match;
		} else {
			r = run_cmd(s, it);
		}
		if (r == REFUSED || s->loops_stopped)
			return REFUSED; /* a loop too long stops every loop, even with -k */
		if (r != 0) {
			rc = -1;
			if (!session_keep_going(s))
				break;
		}
	}
	return rc;
}

int prog_run(struct session *s, const struct prog *p)
{
	return run_range(s, p, 0, p->n) == 0 ? 0 : -1;
}

/* Reached only when no '{' follows the header (prog_run runs loops). */
int cmd_for(struct session *s, int argc, char **argv)
{
	(void)argc;
	(void)argv;
	return session_err(s, "expected '{' after the values, and the commands, then '}'");
}
