/* cmd-loads.c - the load cases (case) and the static loads at one pose
 * (loads).  The solve is the engine's (loads.h); the reports are
 * report-loads.c's. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cmd.h"
#include "handlers.h"
#include "report.h"
#include "engine.h"

#define LOADS_MAX_CASES (LOAD_STANDARD + LOAD_USER_MAX)

/* Words of the case command that cannot name a case. */
static const struct choice case_words[] = { { "delete", 1 }, { "all", 2 }, { NULL, 0 } };

static const struct choice at_words[] = {
	{ "contact", LOAD_AT_CONTACT }, { "wheel-centre", LOAD_AT_CENTRE },
	{ "wheel-center", LOAD_AT_CENTRE }, { "centre", LOAD_AT_CENTRE }, { NULL, 0 } };

static const struct optdef case_opts[] = { { "mz", 1 }, { "at", 1 }, { NULL, 0 } };

/* "static, bump, ...": every case's name, for messages. */
static const char *case_names(const struct load_spec *sp)
{
	static char buf[LOADS_MAX_CASES * (LOAD_NAME_MAX + 2)];
	size_t k = 0;

	buf[0] = '\0';
	for (int i = 0; i < loads_case_count(sp) && k < sizeof buf; i++)
		k += (size_t)snprintf(buf + k, sizeof buf - k, "%s%s", i ? ", " : "", loads_case_name(sp, i));
	return buf;
}

/* A case by exact name, else by unique prefix: its id, or -1 after
 * reporting. */
static int find_case(struct session *s, const char *word)
{
	const struct load_spec *sp = &s->d.loads;
	struct lookup l;
	int id;

	lookup_init(&l, word);
	for (int i = 0; i < loads_case_count(sp); i++)
		lookup_name(&l, loads_case_name(sp, i), i);
	if ((id = lookup_result(&l)) >= 0)
		return id;
	return lookup_error(s, "load case", id, &l, word, case_names(sp));
}

static int case_delete(struct session *s, const char *name)
{
	int id, what;

	if (choice_exact(case_words, name, &what) == 0 && what == 2) {
		s->d.loads.n = 0;
		memset(s->d.loads.user, 0, sizeof s->d.loads.user);
		return 0;
	}
	if ((id = find_case(s, name)) < 0)
		return -1;
	if (id < LOAD_STANDARD)
		return session_err(s, "%s: a standard case cannot be deleted (its settings size it)",
		                   loads_case_name(&s->d.loads, id));
	loads_case_delete(&s->d.loads, loads_case_name(&s->d.loads, id));
	return 0;
}

/* case NAME FX FY FZ [mz M] [at contact|wheel-centre] */
static int case_define(struct session *s, int argc, char **argv)
{
	struct load_wheel w = { 0, 0, 0, 0, LOAD_AT_CONTACT };
	struct optargs a;
	const char *why;
	int at, what;

	if (choice_exact(case_words, argv[1], &what) == 0)
		return session_err(s, "'%s' is a word of the command, not a case name", argv[1]);
	if (opts_parse(s, case_opts, argc - 2, argv + 2, &a) < 0)
		return -1;
	if (a.npos != 3)
		return cmd_usage_error(s, "expected NAME FX FY FZ (N)", NULL);
	if (arg_number(s, "Fx", a.pos[0], &w.fx) || arg_number(s, "Fy", a.pos[1], &w.fy) ||
	    arg_number(s, "Fz", a.pos[2], &w.fz) || (a.given[0] && arg_number(s, "mz", a.val[0][0], &w.mz)))
		return -1;
	if (a.given[1]) {
		if (arg_choice(s, "at", at_words, a.val[1][0], &at) < 0)
			return -1;
		w.at = (enum load_at)at;
	}
	if ((why = loads_case_check(argv[1], &w)) != NULL)
		return session_err(s, "%s: %s", argv[1], why);
	if (loads_case_set(&s->d.loads, argv[1], &w) < 0)
		return session_err(s, "%s: there are already %d cases of your own (case delete NAME)",
		                   argv[1], LOAD_USER_MAX);
	return 0;
}

int cmd_case(struct session *s, int argc, char **argv)
{
	int id, what;

	if (argc == 1) {
		report_cases(s, &s->d, -1);
		return 0;
	}
	if (choice_exact(case_words, argv[1], &what) == 0 && what == 1) {
		if (argc != 3)
			return cmd_usage_error(s, "delete: expected a case's name or all", NULL);
		return case_delete(s, argv[2]);
	}
	if (argc == 2) {
		if ((id = find_case(s, argv[1])) < 0)
			return -1;
		report_cases(s, &s->d, id);
		return 0;
	}
	return case_define(s, argc, argv);
}

/* loads [CASE...] [at TRAVEL [RACK]]: the cases' ids into ids (every
 * case when none is named), the pose into *travel, *rack. */
static int loads_args(struct session *s, int argc, char **argv, int *ids, int *n, double *travel,
                      double *rack)
{
	static const struct choice at_word[] = { { "at", 1 }, { NULL, 0 } };
	int k = 1, what;

	*n = 0;
	for (; k < argc && choice_exact(at_word, argv[k], &what) != 0; k++) {
		int id = find_case(s, argv[k]);
		if (id < 0)
			return -1;
		if (*n < LOADS_MAX_CASES)
			ids[(*n)++] = id;
	}
	if (k < argc && (argc - k < 2 || argc - k > 3))
		return cmd_usage_error(s, "expected at TRAVEL [RACK] after the cases", NULL);
	if (k < argc && (arg_number(s, "travel", argv[k + 1], travel) ||
	                 (argc - k == 3 && arg_number(s, "rack", argv[k + 2], rack))))
		return -1;
	for (int i = 0; *n == 0 && i < loads_case_count(&s->d.loads); i++)
		ids[i] = i;
	if (*n == 0)
		*n = loads_case_count(&s->d.loads);
	return 0;
}

int cmd_loads(struct session *s, int argc, char **argv)
{
	int ids[LOADS_MAX_CASES], n;
	double travel = 0, rack = 0;
	const struct rig *r;
	struct load_pose lp;

	if (loads_args(s, argc, argv, ids, &n, &travel, &rack) < 0 || !(r = session_rig(s)))
		return -1;
	if (loads_pose(r, travel, rack, NULL, &lp) != LOAD_OK) {
		const struct load_frame *f = lp.fm.status != LOAD_OK ? &lp.fm : &lp.fo;
		const char *why = lp.p.status != SOLVE_OK ? solve_reason(lp.p.status) : f->why;
		session_out(s, "loads at travel %g mm, rack %g mm: %s: %s\n", travel, rack, loads_code(f->status), why);
		return 0;
	}
	if (n == 1)
		report_loads_case(s, &s->d, &lp, ids[0]);
	else
		report_loads_table(s, &s->d, &lp, ids, n);
	return 0;
}
