/* test-study.c - sensitivity, tolerance and parametric studies (engine
 * only), against computations of the test's own.
 *
 * Sensitivities: against central differences computed here by moving the
 * point and calling metric_eval, at two other step sizes (the pair brackets
 * the truncation and the rounding error); a point of the other topology,
 * and P.x on the KPI, give zero.  Tolerance: zero tolerance gives zero
 * spread; a uniform study of small tolerances has the spread of the
 * linearised prediction sqrt(sum (dm/dx_j t_j)^2 / 3), to the stated 3 %
 * (the sampling error of a standard deviation from 20 000 samples is
 * about 0.5 %, the nonlinearity at 0.02 mm far less); the seed reproduces
 * every number and another seed does not.  Parametric: a study at one
 * value equals metric_eval of the design with the point moved there.  The
 * generator: xoshiro256**'s reference outputs from the state 1 2 3 4. */
#include <math.h>
#include <string.h>

#include "engine.h"
#include "preset-load.h"
#include "tap.h"

/* d metric / d coordinate by the test's own central difference. */
static void own_diff(const struct design *d, struct coord c, double h, double out[MT_COUNT])
{
	struct design w = *d;
	double hi[MT_COUNT], lo[MT_COUNT], *x = v3_at(&w.g.pt[c.pt], c.axis), x0 = *x;

	*x = x0 + h;
	metric_eval(&w, METRIC_ALL, hi, NULL);
	*x = x0 - h;
	metric_eval(&w, METRIC_ALL, lo, NULL);
	for (int k = 0; k < MT_COUNT; k++)
		out[k] = (hi[k] - lo[k]) / (2 * h);
}

static void test_sensitivity(const char *name)
{
	struct design d;
	struct coord c[STUDY_MAX_COORDS];
	static double s[STUDY_MAX_COORDS * MT_COUNT];
	double base[MT_COUNT], worst = 0;
	size_t n, bad;
	int nok = 0, ntot = 0;

	preset_load_wheel(&d, name);
	n = study_all_coords(&d, c);
	bad = sens_eval(&d, c, n, METRIC_ALL, SENS_STEP, s, base);
	tap_ok(n == 24 && bad == 0, "%s: %zu coordinates, every derivative computed (%zu bad)", name, n, bad);
	for (size_t i = 0; i < n; i++) {
		double a[MT_COUNT], b[MT_COUNT];
		own_diff(&d, c[i], 0.005, a);
		own_diff(&d, c[i], 0.02, b);
		for (int k = 0; k < MT_COUNT; k++) {
			if (!(METRIC_ALL & METRIC_BIT(k)))
				continue; /* the accessories' are asked for by name */
			double v = s[i * MT_COUNT + (size_t)k], scale = fabs(a[k] - b[k]) + 1e-9 * (1 + fabs(v));
			double err = fmax(fabs(v - a[k]), fabs(v - b[k])) / scale;
			worst = fmax(worst, fabs(v - a[k]) / (1e-4 + fabs(v))); /* 1e-4: the smallest of interest */
			/* within the spread of the two other steps, or 1e-9 of the value */
			nok += err <= 1.0 + 1e-9;
			ntot++;
		}
	}
	tap_ok(nok == ntot, "%s: %d of %d sensitivities within the difference of steps 0.005 and 0.02 mm",
	       name, nok, ntot);
	tap_ok(worst < 1e-5, "%s: largest difference from step 0.005 mm, relative to |d| + 1e-4: %.2g (< 1e-5)",
	       name, worst);
}

static void test_zeros(void)
{
	struct design d;
	struct coord c[2] = { { PT_F, 0 }, { PT_P, 0 } };
	double s[2 * MT_COUNT], base[MT_COUNT];
	int all_zero = 1;

	preset_load_wheel(&d, "peugeot405");
	geom_set_point(&d.g, PT_F, v3(500, 500, 500)); /* a wishbone's point on a strut */
	sens_eval(&d, c, 2, METRIC_ALL, SENS_STEP, s, base);
	for (int k = 0; k < MT_COUNT; k++)
		all_zero &= !(METRIC_ALL & METRIC_BIT(k)) || s[k] == 0;
	tap_ok(all_zero, "F.x (upper-arm point of the other topology) gives exactly zero on every metric");
	tap_ok(s[MT_COUNT + MT_KPI] == 0 && s[MT_COUNT + MT_CASTER] == 0,
	       "P.x gives zero on the KPI (%.2g) and caster (%.2g): the axis does not pass through P",
	       s[MT_COUNT + MT_KPI], s[MT_COUNT + MT_CASTER]);
	tap_near(s[MT_COUNT + MT_TRAIL], 1, 1e-6, "but the contact patch moves with P: d trail / d P.x = 1 (x rearward)");
}

static void tol_all(const struct design *d, struct tol_spec *sp, double t, enum tol_dist dist, size_t n)
{
	memset(sp, 0, sizeof *sp);
	sp->n = n;
	sp->dist = dist;
	sp->seed = 7;
	sp->want = METRIC_ALL & ~METRIC_BIT(MT_COST);
	sp->nc = study_all_coords(d, sp->c);
	for (size_t j = 0; j < sp->nc; j++)
		sp->tol[j] = t;
}

static void test_zero_tolerance(void)
{
	struct design d;
	struct tol_spec sp;
	struct tol_result r;
	double base[MT_COUNT];
	const char *why;
	int zero = 1;

	preset_load_wheel(&d, "peugeot405");
	metric_eval(&d, METRIC_ALL, base, NULL);
	tol_all(&d, &sp, 0, TOL_NORMAL, 50);
	tol_run(&d, &sp, NULL, &r, &why);
	for (int k = 0; k < MT_COUNT; k++) {
		struct tol_stat st;
		if (!(sp.want & METRIC_BIT(k)))
			continue;
		tol_stats(&r, k, &st);
		zero &= st.n == 50 && st.sd == 0 && st.min == base[k] && st.max == base[k] && st.mean == base[k];
	}
	tap_ok(zero, "zero tolerance: every metric has zero spread and equals the design's");
	tol_free(&r);
}

static void test_linear_prediction(void)
{
	struct design d;
	struct tol_spec sp;
	struct tol_result r;
	static double s[STUDY_MAX_COORDS * MT_COUNT];
	double base[MT_COUNT], t = 0.02;
	static const int ks[] = { MT_TOE_BUMP, MT_CAMBER_GAIN, MT_KPI, MT_ACKERMANN };
	const char *why;

	preset_load_wheel(&d, "peugeot405");
	tol_all(&d, &sp, t, TOL_UNIFORM, 20000);
	sens_eval(&d, sp.c, sp.nc, METRIC_ALL, SENS_STEP, s, base);
	tol_run(&d, &sp, NULL, &r, &why);
	for (size_t q = 0; q < sizeof ks / sizeof ks[0]; q++) {
		struct tol_stat st;
		double var = 0;
		int k = ks[q];
		for (size_t j = 0; j < sp.nc; j++)
			var += s[j * MT_COUNT + (size_t)k] * s[j * MT_COUNT + (size_t)k] * t * t / 3;
		tol_stats(&r, k, &st);
		tap_ok(fabs(st.sd / sqrt(var) - 1) < 0.03 && fabs(st.mean - base[k]) < 4 * sqrt(var / 20000) + 1e-6 * sqrt(var),
		       "uniform +-%g mm: %s sd %.5g vs linearised %.5g (3 %%), mean %.6g vs %.6g", t,
		       metric_info(k)->name, st.sd, sqrt(var), st.mean, base[k]);
	}
	tol_free(&r);
}

static void test_seed(void)
{
	struct design d;
	struct tol_spec sp;
	struct tol_result a, b, c;
	const char *why;

	preset_load_wheel(&d, "peugeot405");
	tol_all(&d, &sp, 0.5, TOL_NORMAL, 200);
	tol_run(&d, &sp, NULL, &a, &why);
	tol_run(&d, &sp, NULL, &b, &why);
	sp.seed = 8;
	tol_run(&d, &sp, NULL, &c, &why);
	tap_ok(memcmp(a.dx, b.dx, 200 * sp.nc * sizeof *a.dx) == 0 &&
	       memcmp(a.m, b.m, 200 * MT_COUNT * sizeof *a.m) == 0, "the same seed gives the same samples, bit for bit");
	tap_ok(memcmp(a.dx, c.dx, 200 * sp.nc * sizeof *a.dx) != 0, "another seed gives other samples");
	sp.seed = 7;
	sp.n = 50;
	tol_free(&c);
	tol_run(&d, &sp, NULL, &c, &why);
	tap_ok(memcmp(a.dx, c.dx, 50 * sp.nc * sizeof *a.dx) == 0,
	       "sample i does not depend on the sample count (streams per sample)");
	tol_free(&a);
	tol_free(&b);
	tol_free(&c);
}

static void test_failed_samples(void)
{
	struct design d;
	struct tol_spec sp;
	struct tol_result r;
	const char *why;
	size_t nan_in_ok = 0, nfail = 0;

	preset_load_wheel(&d, "peugeot405");
	d.travel = (struct range){ -80, 350, 10 }; /* near the lock-up in bump (near 355 mm) */
	tol_all(&d, &sp, 5, TOL_UNIFORM, 300);
	tol_run(&d, &sp, NULL, &r, &why);
	for (size_t i = 0; i < r.n; i++) {
		nfail += r.status[i] == TOL_FAILED;
		for (int k = 0; k < MT_COUNT; k++)
			nan_in_ok += r.status[i] == TOL_OK && (sp.want & METRIC_BIT(k)) && isnan(r.m[i * MT_COUNT + (size_t)k]);
	}
	tap_ok(r.failed == nfail && nfail > 0 && nfail < r.n && nan_in_ok == 0,
	       "+-5 mm into the lock-up: %zu of %zu samples cannot be assembled, counted; none averaged in",
	       r.failed, r.n);
	tol_free(&r);
}

static void test_param(void)
{
	struct design d, w;
	struct param_spec sp = { 1, { { PT_B, 2 } }, { { 280, 300, 5 } }, METRIC_ALL };
	struct param_result r;
	double m[MT_COUNT];
	const char *why;
	int same = 1;

	preset_load_wheel(&d, "peugeot405");
	param_run(&d, &sp, NULL, &r, &why);
	tap_ok(r.rows == 5 && r.failed == 0, "study B.z 280 300 5: 5 designs");
	w = d;
	w.g.pt[PT_B].z = 290;
	metric_eval(&w, METRIC_ALL, m, NULL);
	for (int k = 0; k < MT_COUNT; k++)
		same &= !(METRIC_ALL & METRIC_BIT(k)) || r.m[2 * MT_COUNT + (size_t)k] == m[k];
	tap_ok(same && r.x[4] == 290, "the study at B.z = 290 equals the design with B.z = 290");
	param_free(&r);
	sp.ndim = 2;
	sp.c[1] = (struct coord){ PT_B0, 2 };
	sp.r[1] = (struct range){ 340, 342, 1 };
	param_run(&d, &sp, NULL, &r, &why);
	w.g.pt[PT_B0].z = 342;
	metric_eval(&w, METRIC_ALL, m, NULL);
	tap_ok(r.rows == 15 && r.x[2 * 12] == 290 && r.x[2 * 12 + 1] == 342 && r.m[12 * MT_COUNT + (size_t)MT_TOE_RANGE] == m[MT_TOE_RANGE],
	       "a grid: row 12 is B.z 290, B0.z 342 and equals that design");
	param_free(&r);
}

static void test_rng(void)
{
	struct rng g = { { 1, 2, 3, 4 } };
	uint64_t a = rng_next(&g), b = rng_next(&g), c = rng_next(&g), e = rng_next(&g);
	uint64_t x = 0;

	tap_ok(a == 11520 && b == 0 && c == 1509978240 && e == UINT64_C(1215971899390074240),
	       "xoshiro256** reference outputs from the state 1 2 3 4");
	tap_ok(rng_splitmix64(&x) == UINT64_C(0xe220a8397b1dcdaf), "splitmix64 reference output from 0");
}

int main(void)
{
	test_rng();
	test_sensitivity("peugeot405");
	test_sensitivity("suv");
	test_zeros();
	test_zero_tolerance();
	test_linear_prediction();
	test_seed();
	test_failed_samples();
	test_param();
	return tap_done();
}
