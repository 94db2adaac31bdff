/* report-roll.c - the body-roll table of `sweep roll`. */
#include "report.h"

#include <math.h>

#include "engine.h"

static void roll_header(struct strbuf *b, double width)
{
	sb_printf(b, "body roll about the ground contacts, no heave: travel (W/2) sin(roll), "
	          "W = %.1f mm\n", width);
	sb_add(b, "roll + right side down; camber to the ground, toe to the body\n");
	sb_add(b, "    roll  travelL  travelR  camberL  camberR     toeL     toeR    track"
	          "  rc_height rc_lateral  status\n");
	sb_add(b, "     deg       mm       mm      deg      deg      deg      deg       mm"
	          "         mm         mm\n");
}

static void roll_row(struct strbuf *b, const struct roll_pose *p)
{
	const struct charac *L = &p->wheel[WHEEL_LEFT], *R = &p->wheel[WHEEL_RIGHT];
	int ok = p->status == SOLVE_OK;

	report_num(b, p->roll, 8, 2);
	report_num(b, p->travel[WHEEL_LEFT], 9, 3);
	report_num(b, p->travel[WHEEL_RIGHT], 9, 3);
	report_num(b, ok ? p->camber[WHEEL_LEFT] : NAN, 9, 4);
	report_num(b, ok ? p->camber[WHEEL_RIGHT] : NAN, 9, 4);
	report_num(b, ok ? L->v[CH_TOE] : NAN, 9, 4);
	report_num(b, ok ? R->v[CH_TOE] : NAN, 9, 4);
	report_num(b, ok ? p->track : NAN, 9, 3);
	report_num(b, ok ? p->rc_height : NAN, 11, 3);
	report_num(b, ok ? p->rc_lateral : NAN, 11, 3);
	sb_printf(b, "  %s\n", solve_code(p->status));
}

/* The anti-roll bar over the roll, when the design has its attachment:
 * each side's vertical movement, the twist and ratio by eqs. 3-28/3-29
 * and by the exact lever and drop link (help arb). */
static void arb_table(struct strbuf *b, const struct rig *r, const struct roll_pose *rows, size_t n)
{
	const struct geom *g = &r->g;
	double l = arb_lever_length(g);

	if (!geom_has(g, PT_L))
		return;
	sb_add(b, "anti-roll bar: twist + right lever up relative to the left; ");
	if (isnan(l))
		sb_add(b, "l_effective not defined (arb-lever, or L0 and K)\n");
	else
		sb_printf(b, "l_effective %.3f mm\n", l);
	sb_printf(b, "eq. 3-28 (_eq) and the exact lever and drop link; roll_k = arb-rate %g N.m/deg "
	          "x ratio^2\n", r->veh.arb_rate);
	sb_add(b, "    roll    arbzL    arbzR  twist_eq  ratio_eq     twist     ratio  roll_k_eq"
	          "     roll_k  status\n");
	sb_add(b, "     deg       mm       mm       deg   deg/deg       deg   deg/deg    N.m/deg"
	          "    N.m/deg\n");
	for (size_t i = 0; i < n; i++) {
		const struct roll_pose *p = &rows[i];
		int ok = p->status == SOLVE_OK;
		report_num(b, p->roll, 8, 2);
		report_num(b, ok ? p->wheel[WHEEL_LEFT].v[CH_ARB_DZ] : NAN, 9, 3);
		report_num(b, ok ? p->wheel[WHEEL_RIGHT].v[CH_ARB_DZ] : NAN, 9, 3);
		report_num(b, ok ? p->arb.twist_eq : NAN, 10, 4);
		report_num(b, ok ? p->arb.ratio_eq : NAN, 10, 4);
		report_num(b, ok ? p->arb.twist : NAN, 10, 4);
		report_num(b, ok ? p->arb.ratio : NAN, 10, 4);
		report_num(b, ok ? p->arb.roll_k_eq : NAN, 11, 1);
		report_num(b, ok ? p->arb.roll_k : NAN, 11, 1);
		sb_printf(b, "  %s\n", solve_code(p->status));
	}
}

void report_roll_csv(const struct roll_pose *rows, size_t n, struct strbuf *b)
{
	sb_add(b, "roll_deg,rack_mm,travel_left_mm,travel_right_mm,camber_left_deg,camber_right_deg,"
	          "toe_left_deg,toe_right_deg,track_mm,rc_height_mm,rc_lateral_mm,"
	          "arb_dz_left_mm,arb_dz_right_mm,arb_twist_eq_deg,arb_ratio_eq,arb_twist_deg,arb_ratio,arb_roll_k_eq_nm_per_deg,"
	          "arb_roll_k_nm_per_deg,status\n");
	for (size_t i = 0; i < n; i++) {
		const struct roll_pose *p = &rows[i];
		int ok = p->status == SOLVE_OK;
		const double v[] = {
			p->roll, p->rack, p->travel[WHEEL_LEFT], p->travel[WHEEL_RIGHT],
			ok ? p->camber[WHEEL_LEFT] : NAN, ok ? p->camber[WHEEL_RIGHT] : NAN,
			ok ? p->wheel[WHEEL_LEFT].v[CH_TOE] : NAN, ok ? p->wheel[WHEEL_RIGHT].v[CH_TOE] : NAN,
			ok ? p->track : NAN, ok ? p->rc_height : NAN, ok ? p->rc_lateral : NAN,
			ok ? p->wheel[WHEEL_LEFT].v[CH_ARB_DZ] : NAN, ok ? p->wheel[WHEEL_RIGHT].v[CH_ARB_DZ] : NAN,
			ok ? p->arb.twist_eq : NAN, ok ? p->arb.ratio_eq : NAN, ok ? p->arb.twist : NAN,
			ok ? p->arb.ratio : NAN, ok ? p->arb.roll_k_eq : NAN, ok ? p->arb.roll_k : NAN,
		};
		for (size_t j = 0; j < sizeof v / sizeof v[0]; j++)
			report_csv_num(b, v[j]);
		sb_printf(b, "%s\n", solve_code(p->status));
	}
}

void report_roll(struct session *s, const struct steer_rig *sr, const struct roll_pose *rows,
                 size_t n)
{
	struct strbuf b;
	double cam[2], st[2];
	size_t bad = 0;

	sb_init(&b);
	roll_header(&b, roll_width(sr));
	for (size_t i = 0; i < n; i++) {
		roll_row(&b, &rows[i]);
		bad += rows[i].status != SOLVE_OK;
	}
	if (bad)
		sb_printf(&b, "%zu of %zu roll angles could not be solved (see the status column)\n", bad, n);
	if (n > 0 && roll_coefficients(sr, rows[0].rack, cam, st) == SOLVE_OK)
		sb_printf(&b, "at 0 deg, rack %g mm: roll camber %.4f (left) %.4f (right), roll steer %.4f (left) "
		          "%.4f (right) deg/deg: %s\n", rows[0].rack, cam[WHEEL_LEFT], cam[WHEEL_RIGHT],
		          st[WHEEL_LEFT], st[WHEEL_RIGHT], ride_roll_steer_words(ride_axle_roll_steer(st)));
	arb_table(&b, &sr->axle.wheel[sr->axle.mod], rows, n);
	session_out(s, "%s", sb_str(&b));
	sb_free(&b);
}
