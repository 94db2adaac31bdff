/* cmd-steer.c - the steering target and the two-wheel steering reports:
 * target, steer [table|lock|bump|inner]. */
#include <math.h>
#include <string.h>
#include <strings.h>

#include "cmd.h"
#include "handlers.h"
#include "param.h"
#include "report.h"
#include "engine.h"

#define DEG (180.0 / M_PI)
#define STEER_MAX_ROWS 100000

int cmd_target(struct session *s, int argc, char **argv)
{
	struct steer_spec *sp = &s->d.steer;
	const struct choice *words = param_find("target", NULL)->words; /* the setting's words */
	char list[200];
	struct lookup l;
	int t, rc;

	if (argc == 1) {
		session_out(s, "target %s", steer_target_name(sp->target));
		if (sp->target == TARGET_PERFECT)
			session_out(s, " (anti-Ackermann up to %g deg, Ackermann from %g deg)",
			            sp->blend_lo, sp->blend_hi);
		session_out(s, "\n");
		return 0;
	}
	if ((rc = choice_lookup(words, argv[1], &t, &l)) == LOOKUP_AMBIGUOUS)
		return lookup_error(s, "target", rc, &l, argv[1], NULL);
	choice_join(words, ", ", " or ", list, sizeof list);
	if (rc < 0)
		return session_err(s, "unknown target '%.40s'; expected %s", argv[1], list);
	if (argc == 3 || (argc == 4 && t != TARGET_PERFECT))
		return session_err(s, "only 'perfect' takes the blend bounds LO HI");
	if (argc == 4) {
		double lo, hi;
		if (arg_number(s, "LO", argv[2], &lo) || arg_number(s, "HI", argv[3], &hi))
			return -1;
		if (!(lo >= 0 && lo < hi && hi <= 60))
			return session_err(s, "blend bounds must satisfy 0 <= LO < HI <= 60 (deg)");
		sp->blend_lo = lo;
		sp->blend_hi = hi;
	}
	sp->target = (enum steer_target)t;
	return 0;
}

static int steer_rig(struct session *s, struct steer_rig *sr)
{
	const char *why = NULL;
	enum solve_status st = steer_setup(sr, &s->d.g, &s->d.veh, &s->d.steer, &why);
	if (st != SOLVE_OK)
		return session_err(s, "the design cannot be solved: %s", why ? why : solve_reason(st));
	return 0;
}

/* The steering tables' characteristics: angles, toe, track, camber. */
#define STEER_TABLE_MASK CM(CG_WHEEL)

static struct steer_pose *steer_reserve(struct session *s, size_t n)
{
	if (n > s->steer_cap) {
		s->steer_rows = xrealloc(s->steer_rows, n * sizeof *s->steer_rows);
		s->steer_cap = n;
	}
	s->nsteer = n;
	s->last = LAST_STEER;
	return s->steer_rows;
}

/* Steering table over rack travel. */
static int steer_table(struct session *s, const struct steer_rig *sr, struct range r, double travel)
{
	size_t n = sweep_count(&r);
	struct steer_pose *rows;
	struct solve_warm w[2] = { { 0 }, { 0 } };

	if (n > s->limits.rows)
		return session_err(s, "%zu rows is more than this session's limit of %zu", n, s->limits.rows);
	rows = steer_reserve(s, n);
	for (size_t i = 0; i < n; i++) {
		steer_solve(sr, travel, sweep_at(&r, i), STEER_TABLE_MASK, w, &rows[i]);
		steer_ratio(sr, &rows[i]);
	}
	report_steer_table(s, rows, n, 0);
	return 0;
}

struct lock { double d_in, d_out, rack[2]; struct steer_pose pose[2]; enum solve_status st[2]; };

static int find_lock(struct session *s, const struct steer_rig *sr, struct lock *k)
{
	if (steer_lock_angles(sr, &k->d_in, &k->d_out) != 0)
		return session_err(s, "turn-radius is too small for this track, wheelbase and rear-cg");
	for (int i = 0; i < 2; i++) {
		k->st[i] = steer_rack_for_inner(sr, 0, i == 0 ? 1 : -1, k->d_in, &k->rack[i]);
		if (k->st[i] == SOLVE_OK) {
			steer_solve(sr, 0, k->rack[i], STEER_TABLE_MASK, NULL, &k->pose[i]);
			steer_ratio(sr, &k->pose[i]);
		}
	}
	return 0;
}

static void print_lock_turn(struct session *s, const struct steer_rig *sr, const struct lock *k, int i)
{
	const struct steer_pose *p = &k->pose[i];
	double circle;

	if (k->st[i] != SOLVE_OK) {
		session_out(s, "  %-5s turn: inner %.3f deg not reached: %s\n", i ? "right" : "left",
		            k->d_in, solve_reason(k->st[i]));
		return;
	}
	circle = 2 * sr->l / sin(p->d_out / DEG);
	session_out(s, "  %-5s turn: rack %+.3f mm, inner %.3f, outer %.3f deg (target %.3f, error %+.3f),"
	            " Ackermann %.1f %% (angle) / %.1f %% (cot)\n", i ? "right" : "left", k->rack[i],
	            p->d_in, p->d_out, p->target_out, p->error, p->ack_angle, p->ack_cot);
	session_out(s, "               turning circle %.2f m (outer front wheel path, 2 l / sin d_out),"
	            " steering wheel %+.1f deg, overall ratio %.2f (secant %.2f)\n", circle / 1000, p->sw, p->ratio,
	            p->ratio_secant);
}

/* Steering-wheel turns lock to lock, one line (both locks must be reached). */
static void print_turns(struct session *s, const struct steer_rig *sr, const struct lock *k)
{
	double r = sr->spec.pinion_radius;

	if (k->st[0] != SOLVE_OK || k->st[1] != SOLVE_OK) {
		session_out(s, "steering-wheel turns lock to lock: - (a lock is not reached)\n");
		return;
	}
	session_out(s, "steering wheel: %.3f turns lock to lock (rack %.3f mm; pinion radius %g mm,"
	            " %.2f mm of rack per turn)\n", steer_turns(sr, k->rack[0], k->rack[1]),
	            fabs(k->rack[0] - k->rack[1]), r, 2 * M_PI * r);
}

/* The footer of a steering table: turns lock to lock at travel 0. */
static int table_turns(struct session *s, const struct steer_rig *sr)
{
	struct lock k;

	if (steer_lock_angles(sr, &k.d_in, &k.d_out) != 0) {
		session_out(s, "turns lock to lock: - (turn-radius too small)\n");
		return 0;
	}
	if (find_lock(s, sr, &k) != 0)
		return -1;
	print_turns(s, sr, &k);
	return 0;
}

static int steer_lock(struct session *s, const struct steer_rig *sr)
{
	struct lock k;

	if (find_lock(s, sr, &k) != 0)
		return -1;
	session_out(s, "full lock from turn-radius %.0f mm and rear-cg %.0f mm (eq. %s): inner %.3f, outer %.3f deg\n",
	            sr->turn_radius, sr->rear_to_cg, sr->spec.target == TARGET_ANTI ? "4-21" : "4-19",
	            k.d_in, k.d_out);
	print_lock_turn(s, sr, &k, 0);
	print_lock_turn(s, sr, &k, 1);
	print_turns(s, sr, &k);
	return 0;
}

/* Steering error over wheel travel at full left lock (thesis Figure 36). */
static int steer_bump(struct session *s, const struct steer_rig *sr, struct range r)
{
	struct lock k;
	struct steer_pose *rows;
	struct solve_warm w[2] = { { 0 }, { 0 } };
	size_t n = sweep_count(&r);

	if (find_lock(s, sr, &k) != 0)
		return -1;
	if (k.st[0] != SOLVE_OK)
		return session_err(s, "full left lock not reached: %s", solve_reason(k.st[0]));
	if (n > s->limits.rows)
		return session_err(s, "%zu rows is more than this session's limit of %zu", n, s->limits.rows);
	rows = steer_reserve(s, n);
	for (size_t i = 0; i < n; i++) {
		steer_solve(sr, sweep_at(&r, i), k.rack[0], STEER_TABLE_MASK, w, &rows[i]);
		steer_ratio(sr, &rows[i]);
	}
	session_out(s, "left turn at full lock (rack %+.3f mm): road-wheel angles over wheel travel;"
	            " at travel 0: inner %.3f, outer %.3f deg\n", k.rack[0], k.pose[0].d_in, k.pose[0].d_out);
	report_steer_table(s, rows, n, 1);
	return 0;
}

static int steer_inner(struct session *s, const struct steer_rig *sr, int argc, char **argv)
{
	double d, rack;
	int dir = 1;
	enum solve_status st;

	static const struct choice sides[] = { { "left", 1 }, { "right", -1 }, { NULL, 0 } };

	if (argc < 3 || argc > 4)
		return cmd_usage_error(s, "wrong number of arguments", "inner");
	if (arg_number(s, "DEG", argv[2], &d))
		return -1;
	if (!(d > 0 && d < 80))
		return session_err(s, "DEG must be between 0 and 80");
	if (argc == 4 && arg_choice(s, "side", sides, argv[3], &dir) < 0)
		return -1;
	if ((st = steer_rack_for_inner(sr, 0, dir, d, &rack)) != SOLVE_OK)
		return session_err(s, "inner angle %g deg not reached: %s", d, solve_reason(st));
	session_out(s, "rack %+.6f mm turns the inner (%s) wheel to %.6f deg\n", rack,
	            dir > 0 ? "left" : "right", d);
	return 0;
}

enum { SUB_TABLE, SUB_LOCK, SUB_BUMP, SUB_INNER };
static const struct choice subs[] = {
	{ "table", SUB_TABLE }, { "lock", SUB_LOCK }, { "bump", SUB_BUMP }, { "inner", SUB_INNER },
	{ NULL, 0 },
};
static const struct optdef table_opts[] = { { "travel", 1 }, { NULL, 0 } };

int cmd_steer(struct session *s, int argc, char **argv)
{
	struct steer_rig sr;
	struct range r = s->d.rack;
	struct optargs a;
	double travel = 0;
	int sub = SUB_TABLE;

	/* "steer -60 60 10" is a table: a number is no sub-command. */
	if (argc > 1 && !arg_is_number(argv[1]) && arg_choice(s, "sub-command", subs, argv[1], &sub) < 0)
		return -1;
	if (session_need_rack(s, "steer") < 0 || steer_rig(s, &sr) < 0)
		return -1;
	if (sub == SUB_LOCK)
		return argc == 2 ? steer_lock(s, &sr) : cmd_usage_error(s, "wrong number of arguments", "lock");
	if (sub == SUB_INNER)
		return steer_inner(s, &sr, argc, argv);
	if (sub == SUB_BUMP) {
		r = s->d.travel;
		if (argc != 2 && (argc != 5 || arg_range(s, argv + 2, STEER_MAX_ROWS, &r) < 0))
			return argc == 5 ? -1 : cmd_usage_error(s, "wrong number of arguments", "bump");
		return steer_bump(s, &sr, r);
	}
	if (argc > 1 && !arg_is_number(argv[1])) { /* "table" */
		argc--;
		argv++;
	}
	if (opts_parse(s, table_opts, argc - 1, argv + 1, &a) < 0)
		return -1;
	if (a.npos != 0 && a.npos != 3)
		return cmd_usage_error(s, "wrong number of arguments", NULL);
	if (a.npos == 3 && arg_range(s, a.pos, STEER_MAX_ROWS, &r) < 0)
		return -1;
	if (a.given[0] && arg_number(s, "travel", a.val[0][0], &travel) < 0)
		return -1;
	steer_table(s, &sr, r, travel);
	session_out(s, "target %s, track %.1f mm, wheelbase %.1f mm; ack = Ackermann %% by angle difference, ack_cot = by cotangents\n",
	            steer_target_name(sr.spec.target), sr.w, sr.l);
	session_out(s, "wheel = steering-wheel angle (rack / pinion radius), ratio = d wheel / d mean road-wheel angle "
	            "(SAE J670)\n");
	return table_turns(s, &sr);
}
