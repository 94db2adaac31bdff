/* cmd-analysis.c - solve one pose, sweep, and export the last sweep. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <stdio.h>

#include "cmd.h"
#include "cmd-study.h"
#include "handlers.h"
#include "dyn-state.h"
#include "report.h"
#include "engine.h"
#include "save.h"
#include "import.h"
#include "append.h"


int cmd_solve(struct session *s, int argc, char **argv)
{
	const struct rig *r;
	double travel = 0, rack = 0;
	struct pose p;
	struct charac c;

	if ((argc > 1 && arg_number(s, "travel", argv[1], &travel)) ||
	    (argc > 2 && arg_number(s, "rack", argv[2], &rack)))
		return -1;
	if (!(r = session_rig(s)))
		return -1;
	charac_solve(r, travel, rack, CM_ALL, NULL, &p, &c);
	report_charac(s, &c);
	if (p.status == SOLVE_OK)
		report_points(s, r, &p);
	return 0;
}

enum { SWEEP_ROLL = 100 }; /* a sweep of both wheels, not a table of one (roll.h) */

static const struct choice sweep_kinds[] = {
	{ "travel", SWEEP_TRAVEL }, { "rack", SWEEP_RACK }, { "grid", SWEEP_GRID },
	{ "roll", SWEEP_ROLL }, { NULL, 0 },
};

/* [FROM TO STEP] [OTHER VALUE] after the sweep kind: other is the
 * option allowed ("rack" for a travel sweep). */
static const struct optdef sweep_opts[] = { { "rack", 1 }, { "travel", 1 }, { NULL, 0 } };

static int parse_1d(struct session *s, int argc, char **argv, struct range *main,
                    int other, double *fixed)
{
	struct optargs a;
	char what[80];

	snprintf(what, sizeof what, "expected [FROM TO STEP] [%s VALUE]", sweep_opts[other].name);
	if (opts_parse(s, sweep_opts, argc, argv, &a) < 0)
		return -1;
	if ((a.npos != 0 && a.npos != 3) || a.given[!other])
		return session_err(s, "%s", what);
	if (a.npos == 3 && arg_range(s, a.pos, SWEEP_MAX_ROWS, main) < 0)
		return -1;
	return a.given[other] ? arg_number(s, sweep_opts[other].name, a.val[other][0], fixed) : 0;
}

static int parse_spec(struct session *s, int argc, char **argv, struct sweep_spec *sp)
{
	int kind;

	if (arg_choice(s, "kind", sweep_kinds, argv[1], &kind) < 0)
		return -1;
	if (kind == SWEEP_ROLL)
		return SWEEP_ROLL;
	sp->kind = (enum sweep_kind)kind;
	sp->travel = s->d.travel;
	sp->rack = s->d.rack;
	argc -= 2;
	argv += 2;
	if (sp->kind == SWEEP_TRAVEL) {
		sp->rack.from = 0;
		return parse_1d(s, argc, argv, &sp->travel, 0, &sp->rack.from);
	}
	if (sp->kind == SWEEP_RACK) {
		sp->travel.from = 0;
		return parse_1d(s, argc, argv, &sp->rack, 1, &sp->travel.from);
	}
	if (argc != 0 && argc != 3 && argc != 6)
		return session_err(s, "expected [TFROM TTO TSTEP [RFROM RTO RSTEP]]");
	if (argc >= 3 && arg_range(s, argv, SWEEP_MAX_ROWS, &sp->travel) < 0)
		return -1;
	if (argc == 6 && arg_range(s, argv + 3, SWEEP_MAX_ROWS, &sp->rack) < 0)
		return -1;
	return 0;
}

/* sweep roll [FROM TO STEP] [rack R]: both wheels, body roll by eq. 3-27,
 * over the roll setting by default. */
static int sweep_roll(struct session *s, int argc, char **argv)
{
	struct range rg = s->d.roll;
	double rack = 0;
	struct roll_pose *rows;
	struct steer_rig sr;
	struct solve_warm w[2] = { { 0 }, { 0 } };
	const char *why = NULL;
	size_t n;

	if (parse_1d(s, argc, argv, &rg, 0, &rack) < 0)
		return -1;
	if (!((n = sweep_count(&rg)) > 0 && n <= 10001) || fabs(rg.from) > 45 || fabs(rg.to) > 45)
		return session_err(s, "the roll range must be within -45 to 45 deg, at most 10001 angles");
	if (rack != 0 && session_need_rack(s, "a roll sweep at a rack travel") < 0)
		return -1;
	if (steer_setup(&sr, &s->d.g, &s->d.veh, &s->d.steer, &why) != SOLVE_OK)
		return session_err(s, "the design cannot be solved: %s", why ? why : "?");
	rows = xmalloc(n * sizeof *rows);
	for (size_t i = 0; i < n; i++)
		roll_solve(&sr, sweep_at(&rg, i), rack, CM_ALL, w, &rows[i]);
	report_roll(s, &sr, rows, n);
	free(s->roll_rows);
	s->roll_rows = rows;  /* for export csv */
	s->nroll = n;
	s->last = LAST_ROLL;
	return 0;
}

int cmd_sweep(struct session *s, int argc, char **argv)
{
	struct sweep_spec sp;
	const struct rig *r;
	const char *why;

	int k = parse_spec(s, argc, argv, &sp);

	if (k == SWEEP_ROLL)
		return sweep_roll(s, argc - 2, argv + 2);
	if (k < 0 || !(r = session_rig(s)))
		return -1;
	if (sp.kind != SWEEP_TRAVEL && session_need_rack(s, sp.kind == SWEEP_RACK ? "sweep rack" : "sweep grid") < 0)
		return -1;
	if ((sp.kind == SWEEP_RACK ? 1 : sweep_count(&sp.travel)) *
	    (sp.kind == SWEEP_TRAVEL ? 1 : sweep_count(&sp.rack)) > s->limits.rows)
		return session_err(s, "more poses than this session's limit of %zu", s->limits.rows);
	if (sweep_run(r, &sp, CM_ALL, &s->table, &why) < 0) /* export csv writes every column */
		return session_err(s, "%s", why);
	s->have_table = 1;
	s->last = LAST_SWEEP;
	if (sp.kind != SWEEP_GRID) {
		report_table(s, &s->table);
		return 0;
	}
	session_out(s, "grid sweep: %zu poses (%zu travel x %zu rack), %zu not solved; "
	            "'show sweep' prints them, 'export csv' writes them\n",
	            s->table.n, s->table.ntravel, s->table.nrack, table_failures(&s->table));
	return 0;
}

/* One CSV field: quoted when it holds a comma, a quote or a space. */
static void csv_field(struct strbuf *b, const char *v)
{
	if (!v[strcspn(v, ",\" ")]) {
		sb_add(b, v);
		return;
	}
	sb_add(b, "\"");
	for (const char *p = v; *p; p++)
		sb_printf(b, "%s%c", *p == '"' ? "\"" : "", *p);
	sb_add(b, "\"");
}

static void loop_fields(struct strbuf *b, const struct loop_frame *l, int header)
{
	if (!l)
		return;
	loop_fields(b, l->up, header);
	csv_field(b, header ? l->name : l->value);
	sb_add(b, ",");
}

/* The CSV of the last table, with a column per running loop variable
 * (outermost first) in front of each row. */
static void export_text(struct session *s, struct strbuf *out)
{
	struct strbuf b;

	sb_init(&b);
	if (s->last == LAST_STEER)
		report_steer_csv(s->steer_rows, s->nsteer, &b);
	else if (s->last == LAST_ROLL)
		report_roll_csv(s->roll_rows, s->nroll, &b);
	else if (s->last == LAST_STUDY)
		sb_add(&b, sb_str(&s->study->csv));
	else if (s->last == LAST_DYN)
		dyn_csv(&s->dyn->last, &b);
	else
		report_csv(&s->table, &b);
	for (const char *p = sb_str(&b); *p; ) {
		size_t l = strcspn(p, "\n");
		loop_fields(out, s->loop, p == b.p);
		sb_printf(out, "%.*s\n", (int)l, p);
		p += l + (p[l] == '\n');
	}
	sb_free(&b);
}

/* The rows of CSV text (all but its header line). */
static const char *csv_rows(const char *text, size_t *hlen)
{
	*hlen = strcspn(text, "\n");
	return text + *hlen + (text[*hlen] == '\n');
}

/* Write CSV text whole to standard output, its header the one appends
 * continue (export csv - then export csv - append: the header once). */
static void whole_stdout(struct session *s, const char *text)
{
	size_t hl;

	csv_rows(text, &hl);
	free(s->data_header);
	s->data_header = xmalloc(hl + 1);
	memcpy(s->data_header, text, hl);
	s->data_header[hl] = '\0';
	session_data(s, text);
}

/* Append to standard output: the header only the first time. */
static int append_stdout(struct session *s, const char *text)
{
	size_t hl;
	const char *rows = csv_rows(text, &hl);

	if (!s->data_header) {
		whole_stdout(s, text);
	} else if (strlen(s->data_header) == hl && strncmp(s->data_header, text, hl) == 0) {
		session_data(s, rows);
	} else {
		return session_err(s, "these columns differ from those of the CSV already written; not appended");
	}
	return 0;
}

int cmd_export(struct session *s, int argc, char **argv)
{
	struct strbuf b;
	const char *why;
	int kind, rc = 0, append = argc > 3;

	if ((kind = imp_export_kind(s, argv[1])) < 0)
		return -1;
	if (kind != IMP_EXPORT_CSV)
		return cmd_export_format(s, argc, argv);
	if (argc > 4)
		return session_err(s, "usage: export csv FILE|- [append]");
	if (append && strcmp(argv[3], "append") != 0)
		return session_err(s, "expected 'append' after the file name, got '%.40s'", argv[3]);
	if (s->last == LAST_NONE)
		return session_err(s, "nothing to export: run a sweep, a steer table, a study or dynamics first");
	sb_init(&b);
	export_text(s, &b);
	if (strcmp(argv[2], "-") == 0)
		rc = append ? append_stdout(s, sb_str(&b)) : (whole_stdout(s, sb_str(&b)), 0);
	else if (session_check_path(s, argv[2]) < 0)
		rc = -1;
	else if (append)
		rc = csv_append(s, argv[2], sb_str(&b));
	else if (save_atomic(argv[2], sb_str(&b), b.n, &why) != 0)
		rc = session_err(s, "cannot write '%s': %s", argv[2], why);
	sb_free(&b);
	return rc;
}
