/* steer.c - two wheels, one rack: angles, targets, Ackermann measures and
 * the inverse (rack for an inner angle). */
#include "steer.h"

#include <string.h>
#include <strings.h>

#define DEG (180.0 / M_PI)
#define RAD (M_PI / 180.0)

static const char *const target_names[TARGET_COUNT] = {
	[TARGET_ACKERMANN] = "ackermann", [TARGET_ANTI] = "anti",
	[TARGET_PARALLEL] = "parallel", [TARGET_PERFECT] = "perfect",
};

const char *steer_target_name(enum steer_target t)
{
	return t < TARGET_COUNT ? target_names[t] : "?";
}

int steer_target_find(const char *name)
{
	for (int i = 0; i < TARGET_COUNT; i++)
		if (strcasecmp(name, target_names[i]) == 0)
			return i;
	if (strcasecmp(name, "anti-ackermann") == 0 || strcasecmp(name, "reverse") == 0)
		return TARGET_ANTI;
	return -1;
}

/* Outer angle whose cotangent is cot(d_in) + k (k = +-w/l), in (0, 180). */
static double outer_cot(double d_in, double k)
{
	if (d_in <= 0)
		return 0;
	return atan2(1.0, 1.0 / tan(d_in * RAD) + k) * DEG;
}

double steer_target_outer(const struct steer_spec *spec, double w, double l, double d_in)
{
	double ack = outer_cot(d_in, w / l), anti = outer_cot(d_in, -w / l), t;

	switch (spec->target) {
	case TARGET_ACKERMANN: return ack;
	case TARGET_ANTI: return anti;
	case TARGET_PARALLEL: return d_in;
	default: break;
	}
	if (d_in <= spec->blend_lo)
		return anti;
	if (d_in >= spec->blend_hi)
		return ack;
	t = (d_in - spec->blend_lo) / (spec->blend_hi - spec->blend_lo);
	t = t * t * (3 - 2 * t);
	return (1 - t) * anti + t * ack;
}

/* Whether d_in is far enough from straight ahead for a percentage:
 * Ackermann's angle difference there at least ACK_MIN_DIFF. */
static int ack_defined(double w, double l, double d_in)
{
	return d_in > 1e-6 && d_in - outer_cot(d_in, w / l) >= ACK_MIN_DIFF;
}

double steer_ack_angle(double w, double l, double d_in, double d_out)
{
	double ack = outer_cot(d_in, w / l);
	if (!ack_defined(w, l, d_in))
		return NAN;
	return 100.0 * (d_in - d_out) / (d_in - ack);
}

double steer_ack_cot(double w, double l, double d_in, double d_out)
{
	if (!ack_defined(w, l, d_in) || !(d_out > 1e-9))
		return NAN;
	return 100.0 * (1.0 / tan(d_out * RAD) - 1.0 / tan(d_in * RAD)) * l / w;
}

int steer_lock_angles(const struct steer_rig *s, double *d_in, double *d_out)
{
	double r2 = s->turn_radius * s->turn_radius - s->rear_to_cg * s->rear_to_cg, r1, h;

	if (!(r2 > 0))
		return -1;
	r1 = sqrt(r2);
	h = s->spec.target == TARGET_ANTI ? -s->w / 2 : s->w / 2;
	if (!(r1 - fabs(h) > 0))
		return -1;
	*d_in = atan2(s->l, r1 - h) * DEG;
	*d_out = atan2(s->l, r1 + h) * DEG;
	return 0;
}

enum solve_status steer_setup(struct steer_rig *s, const struct geom *g, const struct vehicle *v,
                              const struct steer_spec *spec, const char **why)
{
	enum solve_status st;
	struct steer_pose p;

	memset(s, 0, sizeof *s);
	if ((st = axle_setup(&s->axle, g, v, why)) != SOLVE_OK)
		return st;
	s->w = s->axle.veh.track;
	s->l = s->axle.veh.wheelbase;
	s->turn_radius = s->axle.veh.turn_radius;
	s->rear_to_cg = s->axle.veh.rear_to_cg;
	s->spec = *spec;
	s->left_dir = 1;
	if (steer_solve(s, 0, 1.0, CM(CG_WHEEL), NULL, &p) == SOLVE_OK)
		s->left_dir = p.wheel[WHEEL_LEFT].v[CH_STEER] + p.wheel[WHEEL_RIGHT].v[CH_STEER] > 0 ? 1 : -1;
	return SOLVE_OK;
}

static void classify(const struct steer_rig *s, struct steer_pose *p)
{
	double L = p->wheel[WHEEL_LEFT].v[CH_STEER], R = p->wheel[WHEEL_RIGHT].v[CH_STEER];

	p->inner = L + R > 1e-12 ? WHEEL_LEFT : L + R < -1e-12 ? WHEEL_RIGHT : -1;
	p->d_in = p->inner == WHEEL_LEFT ? L : p->inner == WHEEL_RIGHT ? -R : 0;
	p->d_out = p->inner == WHEEL_LEFT ? R : p->inner == WHEEL_RIGHT ? -L : 0;
	p->target_out = steer_target_outer(&s->spec, s->w, s->l, p->d_in);
	/* straight ahead with the wheels not parallel (toe at this travel)
	 * neither is inner: the error is not defined (plot leaves it out) */
	p->error = p->inner < 0 && fabs(L - R) > 1e-9 ? NAN : p->d_out - p->target_out;
	p->ack_angle = steer_ack_angle(s->w, s->l, p->d_in, p->d_out);
	p->ack_cot = steer_ack_cot(s->w, s->l, p->d_in, p->d_out);
	p->ratio_secant = steer_overall_ratio(p->sw, L, R);
	p->ratio = NAN;
}

double steer_wheel_angle(const struct steer_rig *s, double rack)
{
	if (!(s->spec.pinion_radius > 0))
		return NAN;
	return s->left_dir * rack / s->spec.pinion_radius * DEG;
}

double steer_overall_ratio(double sw, double left_steer, double right_steer)
{
	double mean = 0.5 * (left_steer + right_steer);
	return fabs(mean) > 1e-9 ? sw / mean : NAN;
}

/* The mean road-wheel steer angle at (travel, rack), NaN on failure. */
static double mean_steer(const struct steer_rig *s, double travel, double rack)
{
	struct charac c[2];
	if (axle_solve(&s->axle, travel, travel, rack, charac_mask_of(CH_STEER), NULL, c) != SOLVE_OK)
		return NAN;
	return 0.5 * (c[WHEEL_LEFT].v[CH_STEER] + c[WHEEL_RIGHT].v[CH_STEER]);
}

double steer_ratio(const struct steer_rig *s, struct steer_pose *p)
{
	double h = STEER_RATIO_H, a, b;

	p->ratio = NAN;
	if (p->status != SOLVE_OK)
		return p->ratio;
	a = mean_steer(s, p->travel, p->rack - h);
	b = mean_steer(s, p->travel, p->rack + h);
	if (!isnan(a) && !isnan(b) && fabs(b - a) > 1e-12)
		p->ratio = (steer_wheel_angle(s, p->rack + h) - steer_wheel_angle(s, p->rack - h)) / (b - a);
	return p->ratio;
}

double steer_turns(const struct steer_rig *s, double rack_a, double rack_b)
{
	if (!(s->spec.pinion_radius > 0))
		return NAN;
	return fabs(rack_a - rack_b) / (2 * M_PI * s->spec.pinion_radius);
}

enum solve_status steer_solve(const struct steer_rig *s, double travel, double rack, charac_mask want,
                              struct solve_warm *warm, struct steer_pose *out)
{
	memset(out, 0, sizeof *out);
	out->travel = travel;
	out->rack = rack;
	out->sw = steer_wheel_angle(s, rack);
	out->status = axle_solve(&s->axle, travel, travel, rack, want | CM(CG_WHEEL), warm, out->wheel);
	if (out->status != SOLVE_OK) {
		out->inner = -1;
		out->d_in = out->d_out = out->target_out = out->error = NAN;
		out->ack_angle = out->ack_cot = out->ratio = out->ratio_secant = NAN;
		return out->status;
	}
	classify(s, out);
	return SOLVE_OK;
}

/* The inner angle of a turn in direction dir at rack q (NaN on failure). */
static double inner_at(const struct steer_rig *s, double travel, int dir, double q,
                       enum solve_status *st)
{
	struct steer_pose p;
	*st = steer_solve(s, travel, q, CM(CG_WHEEL), NULL, &p);
	if (*st != SOLVE_OK)
		return NAN;
	return dir > 0 ? p.wheel[WHEEL_LEFT].v[CH_STEER] : -p.wheel[WHEEL_RIGHT].v[CH_STEER];
}

/* Secant from rack 0; fast when the angle grows smoothly with the rack.
 * Returns 1 with *rack on success, 0 to fall back to bracketing. */
static int secant(const struct steer_rig *s, double travel, int dir, double sgn,
                  double d_in, double f0, double *rack)
{
	double qa = 0, fa = f0, qb = 15, fb;
	enum solve_status st;

	fb = inner_at(s, travel, dir, sgn * qb, &st) - d_in;
	for (int it = 0; it < 30 && st == SOLVE_OK; it++) {
		double q;
		if (fabs(fb) < 1e-11) {
			*rack = sgn * qb;
			return 1;
		}
		if (fb == fa)
			return 0;
		q = qb - fb * (qb - qa) / (fb - fa);
		if (!(q > 0 && q < 400))
			return 0;
		qa = qb; fa = fb; qb = q;
		fb = inner_at(s, travel, dir, sgn * qb, &st) - d_in;
	}
	return 0;
}

const char *steer_full_lock(const struct steer_rig *s, int dir, double *rack)
{
	double din, dout;

	if (steer_lock_angles(s, &din, &dout) != 0)
		return "turn-radius is too small for this track, wheelbase and rear-cg";
	if (steer_rack_for_inner(s, 0, dir, din, rack) != SOLVE_OK)
		return "the full-lock inner angle cannot be reached";
	return NULL;
}

enum solve_status steer_rack_for_inner(const struct steer_rig *s, double travel, int dir,
                                       double d_in, double *rack)
{
	double sgn = dir > 0 ? s->left_dir : -s->left_dir, lo = 0, hi, flo, fhi = 0;
	enum solve_status st;

	flo = inner_at(s, travel, dir, 0, &st) - d_in;
	if (st != SOLVE_OK)
		return st;
	if (secant(s, travel, dir, sgn, d_in, flo, rack))
		return SOLVE_OK;
	for (hi = 5; hi <= 400; hi += 5) { /* bracket the angle */
		fhi = inner_at(s, travel, dir, sgn * hi, &st) - d_in;
		if (st != SOLVE_OK)
			return st;
		if ((fhi > 0) != (flo > 0))
			break;
		lo = hi;
		flo = fhi;
	}
	if (hi > 400)
		return SOLVE_LOCKUP;
	for (int it = 0; it < 200 && hi - lo > 1e-12; it++) { /* regula falsi / bisection */
		double mid = fabs(fhi - flo) > 0 ? lo + (hi - lo) * flo / (flo - fhi) : 0.5 * (lo + hi), f;
		if (!(mid > lo && mid < hi) || it % 3 == 2)
			mid = 0.5 * (lo + hi);
		f = inner_at(s, travel, dir, sgn * mid, &st) - d_in;
		if (st != SOLVE_OK)
			return st;
		if (fabs(f) < 1e-11) {
			lo = hi = mid;
			break;
		}
		if ((f > 0) == (flo > 0)) { lo = mid; flo = f; } else { hi = mid; fhi = f; }
	}
	*rack = sgn * 0.5 * (lo + hi);
	return SOLVE_OK;
}
