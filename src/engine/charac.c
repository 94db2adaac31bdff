/* charac.c - characteristics of a solved pose.
 *
 * Angles in degrees, lengths in mm.  Caster and kingpin inclination are
 * measured in the vehicle's side and front views; scrub radius and trail in
 * the ground plane across and along the wheel's own heading, so they stay
 * true when the wheel is steered.  No I/O. */
#include "charac.h"

#include "joint.h"
#include "kind.h"
#include "lookup.h"
#include "spring.h"

#include <ctype.h>
#include <string.h>

#define DEG (180.0 / M_PI)

static const struct charac_info info[CH_COUNT] = {
	[CH_TRAVEL] = { "travel", "mm", "travel_mm", "wheel travel: contact patch rise relative to the body, + bump",
		CG_POSE, CF_TABLE },
	[CH_RACK] = { "rack", "mm", "rack_mm", "rack travel: B0 displacement along +y of the hard-point frame",
		CG_POSE, CF_TABLE },
	[CH_CAMBER] = { "camber", "deg", "camber_deg", "camber angle, + top of the wheel outward",
		CG_WHEEL, CF_TABLE | CF_TUI | CF_PLOT | CF_COST | CF_CMP_ALL | CF_EQUIV },
	[CH_TOE] = { "toe", "deg", "toe_deg", "toe angle, + toe-in (front of the wheel towards the centreline)",
		CG_WHEEL, CF_TABLE | CF_TUI | CF_PLOT | CF_COST | CF_CMP_DESIGN | CF_CMP_TRAVEL | CF_EQUIV },
	[CH_STEER] = { "steer", "deg", "steer_deg", "road-wheel steer angle from design, + turning left",
		CG_WHEEL, CF_TABLE | CF_TUI | CF_PLOT | CF_CMP_RACK },
	[CH_TRACK] = { "track", "mm", "track_mm", "half-track change: contact patch movement, + outward",
		CG_WHEEL, CF_TABLE | CF_TUI | CF_PLOT | CF_COST | CF_CMP_TRAVEL },
	[CH_CASTER] = { "caster", "deg", "caster_deg", "caster angle (side view), + top of the steering axis rearward",
		CG_AXIS, CF_TABLE | CF_TUI | CF_PLOT | CF_COST | CF_CONSTRAIN | CF_CMP_ALL | CF_EQUIV },
	[CH_KPI] = { "kpi", "deg", "kpi_deg", "kingpin inclination (front view), + top of the steering axis inward",
		CG_AXIS, CF_TABLE | CF_TUI | CF_PLOT | CF_COST | CF_CONSTRAIN | CF_CMP_ALL | CF_EQUIV },
	[CH_SCRUB] = { "scrub", "mm", "scrub_mm", "scrub radius, + steering axis meets the ground inboard of the contact patch",
		CG_AXIS, CF_TABLE | CF_TUI | CF_PLOT | CF_CONSTRAIN | CF_CMP_ALL | CF_EQUIV },
	[CH_TRAIL] = { "trail", "mm", "trail_mm", "mechanical trail, + steering axis meets the ground ahead of the contact patch",
		CG_AXIS, CF_TABLE | CF_TUI | CF_PLOT | CF_CONSTRAIN | CF_CMP_ALL | CF_EQUIV },
	[CH_HUB_TRAIL] = { "hub_trail", "mm", "hub_trail_mm", "castor trail at the hub: the steering axis at the wheel centre's height, + ahead of the wheel centre",
		CG_OFFSETS, CF_PLOT | CF_CMP_DESIGN | CF_EQUIV },
	[CH_SPINDLE_OFFSET] = { "kp_offset", "mm", "kp_offset_mm", "kingpin offset at the wheel centre (spindle offset), + the wheel centre outboard of the steering axis",
		CG_OFFSETS, CF_PLOT | CF_CMP_DESIGN | CF_EQUIV },
	[CH_NORMAL_TRAIL] = { "normal_trail", "mm", "normal_trail_mm", "mechanical trail perpendicular to the steering axis (side view), + axis ahead of the contact patch",
		CG_OFFSETS, CF_PLOT | CF_EQUIV },
	[CH_WC_X] = { "wc_x", "mm", "wc_x_mm", "wheel-centre displacement along x of the hard-point frame",
		CG_WHEEL, CF_TUI | CF_PLOT },
	[CH_WC_Y] = { "wc_y", "mm", "wc_y_mm", "wheel-centre displacement along y of the hard-point frame",
		CG_WHEEL, CF_TUI | CF_PLOT },
	[CH_WC_Z] = { "wc_z", "mm", "wc_z_mm", "wheel-centre displacement along z (up)",
		CG_WHEEL, CF_TUI | CF_PLOT },
	[CH_STRUT] = { "strut", "mm", "strut_mm", "strut length C to C0 along the strut axis (MacPherson)",
		CG_WHEEL, CF_TABLE | CF_TUI | CF_PLOT | CF_CMP_DESIGN, "a MacPherson strut" },
	[CH_STRUT_RATIO] = { "strut_ratio", "", "strut_ratio", "strut motion ratio d(strut length)/d(travel) (MacPherson)",
		CG_WHEEL, CF_TUI | CF_PLOT | CF_CMP_DESIGN | CF_CMP_TRAVEL, "a MacPherson strut" },
	[CH_WHEELBASE] = { "wheelbase", "mm", "wheelbase_mm", "wheelbase change: wheel-centre movement, + forward",
		CG_WHEEL, CF_TUI | CF_PLOT | CF_CMP_TRAVEL },
	[CH_THETA] = { "arm", "deg", "arm_deg", "lower-arm rotation about D-E from design",
		CG_WHEEL, CF_TUI | CF_PLOT },
	[CH_FVIC_Y] = { "fvic_y", "mm", "fvic_y_mm", "front-view instant centre: y in the hard-point frame (infinite for parallel links)",
		CG_VELOCITY, CF_PLOT | CF_EQUIV },
	[CH_FVIC_Z] = { "fvic_z", "mm", "fvic_z_mm", "front-view instant centre: z in the hard-point frame",
		CG_VELOCITY, CF_PLOT | CF_EQUIV },
	[CH_FVSA] = { "fvsa", "mm", "fvsa_mm", "front-view swing-arm length: contact patch to the FVIC",
		CG_VELOCITY, CF_TUI | CF_PLOT },
	[CH_SVIC_X] = { "svic_x", "mm", "svic_x_mm", "side-view instant centre: x in the hard-point frame (infinite for parallel links)",
		CG_VELOCITY, CF_PLOT | CF_EQUIV },
	[CH_SVIC_Z] = { "svic_z", "mm", "svic_z_mm", "side-view instant centre: z in the hard-point frame",
		CG_VELOCITY, CF_PLOT | CF_EQUIV },
	[CH_SVSA] = { "svsa", "mm", "svsa_mm", "side-view swing-arm length: contact patch to the SVIC",
		CG_VELOCITY, CF_TUI | CF_PLOT },
	[CH_RC_HEIGHT] = { "rc_height", "mm", "rc_height_mm", "roll centre above the ground, both wheels at this travel and rack",
		CG_PAIR, CF_TUI | CF_PLOT | CF_COST | CF_CONSTRAIN | CF_EQUIV },
	[CH_RC_LATERAL] = { "rc_lateral", "mm", "rc_lateral_mm", "roll centre offset from the vehicle centre plane, + left",
		CG_PAIR, CF_PLOT },
	[CH_ANTI_DIVE] = { "anti_dive", "%", "anti_dive_pct", "anti-dive under braking, + resists dive (cg-height, brake-front, brakes)",
		CG_VELOCITY, CF_TUI | CF_PLOT | CF_CONSTRAIN | CF_EQUIV },
	[CH_ANTI_LIFT] = { "anti_lift", "%", "anti_lift_pct", "anti-lift under drive, + resists lift (front-driven on)",
		CG_VELOCITY, CF_TUI | CF_PLOT | CF_CONSTRAIN, "front-driven on (help roll-centre)" },
	[CH_ARM_FVIC_Y] = { "arm_fvic_y", "mm", "arm_fvic_y_mm", "FVIC by the arm planes (wishbone, classical): y",
		CG_VELOCITY, CF_PLOT, "a double wishbone" },
	[CH_ARM_FVIC_Z] = { "arm_fvic_z", "mm", "arm_fvic_z_mm", "FVIC by the arm planes (wishbone, classical): z",
		CG_VELOCITY, CF_PLOT, "a double wishbone" },
	[CH_ARM_RC_HEIGHT] = { "arm_rc_height", "mm", "arm_rc_height_mm", "roll-centre height by the arm planes (wishbone, classical)",
		CG_PAIR, CF_PLOT, "a double wishbone" },
	[CH_ARB_DZ] = { "arb_dz", "mm", "arb_dz_mm", "anti-roll bar attachment L: vertical movement relative to the body (help arb)",
		CG_ACCESSORY, CF_PLOT, "the anti-roll bar's point L (help arb)" },
	[CH_ARB_DZ_RATIO] = { "arb_dz_ratio", "", "arb_dz_ratio", "d(arb_dz)/d(travel), exact: the attachment's vertical motion ratio",
		CG_ACCESSORY, CF_PLOT | CF_CONSTRAIN, "the anti-roll bar's point L (help arb)" },
	[CH_ARB_TWIST_EQ] = { "arb_twist_eq", "deg", "arb_twist_eq_deg", "bar twist by eq. 3-28, asin(arb_dz / arb-lever), this wheel alone moving",
		CG_ACCESSORY, CF_PLOT, "the anti-roll bar's L, and L0 and K or arb-lever (help arb)" },
	[CH_ARB_TWIST] = { "arb_twist", "deg", "arb_twist_deg", "bar twist by the drop link L-L0 and the lever about K, this wheel alone moving",
		CG_ACCESSORY, CF_PLOT, "the anti-roll bar's L, L0 and K (help arb)" },
	[CH_ARB_TWIST_RATE] = { "arb_dtwist", "deg/mm", "arb_dtwist_deg_per_mm", "d(arb_twist)/d(travel), exact",
		CG_ACCESSORY, CF_PLOT | CF_CONSTRAIN, "the anti-roll bar's L, L0 and K (help arb)" },
	[CH_ARB_LINK] = { "arb_link", "deg", "arb_link_deg", "drop link L-L0: lean from the vertical",
		CG_ACCESSORY, CF_PLOT, "the anti-roll bar's L, L0 and K (help arb)" },
	[CH_SPRING] = { "spring", "mm", "spring_mm", "spring/damper length S to S0 (help spring)",
		CG_ACCESSORY, CF_PLOT, "the spring's points S and S0 (help spring)" },
	[CH_SPRING_RATIO] = { "spring_ratio", "", "spring_ratio", "spring/damper motion ratio d(spring length)/d(travel), exact",
		CG_ACCESSORY, CF_PLOT | CF_CONSTRAIN, "the spring's points S and S0 (help spring)" },
	[CH_WHEEL_RATE] = { "wheel_rate", "N/mm", "wheel_rate_n_per_mm", "the spring's rate at the wheel: spring-rate x spring_ratio^2",
		CG_ACCESSORY, CF_PLOT | CF_CONSTRAIN, "the spring's points S and S0 (help spring)" },
};

/* Each characteristic in words, as an axis label says it. */
static const char *const labels[CH_COUNT] = {
	[CH_TRAVEL] = "wheel travel", [CH_RACK] = "rack travel", [CH_CAMBER] = "camber angle",
	[CH_TOE] = "toe angle", [CH_STEER] = "road-wheel steer angle", [CH_TRACK] = "half-track change",
	[CH_CASTER] = "caster angle", [CH_KPI] = "kingpin inclination", [CH_SCRUB] = "scrub radius",
	[CH_TRAIL] = "mechanical trail at the ground", [CH_HUB_TRAIL] = "castor trail at the hub",
	[CH_SPINDLE_OFFSET] = "kingpin offset at the wheel centre",
	[CH_NORMAL_TRAIL] = "trail perpendicular to the steering axis",
	[CH_WC_X] = "wheel-centre movement along x", [CH_WC_Y] = "wheel-centre movement along y",
	[CH_WC_Z] = "wheel-centre movement along z", [CH_STRUT] = "strut length",
	[CH_STRUT_RATIO] = "strut motion ratio", [CH_WHEELBASE] = "wheelbase change",
	[CH_THETA] = "lower-arm angle", [CH_FVIC_Y] = "front-view instant centre, y",
	[CH_FVIC_Z] = "front-view instant centre, z", [CH_FVSA] = "front-view swing-arm length",
	[CH_SVIC_X] = "side-view instant centre, x", [CH_SVIC_Z] = "side-view instant centre, z",
	[CH_SVSA] = "side-view swing-arm length", [CH_RC_HEIGHT] = "roll-centre height",
	[CH_RC_LATERAL] = "roll-centre lateral offset", [CH_ANTI_DIVE] = "anti-dive",
	[CH_ANTI_LIFT] = "anti-lift", [CH_ARM_FVIC_Y] = "arm-plane instant centre, y",
	[CH_ARM_FVIC_Z] = "arm-plane instant centre, z", [CH_ARM_RC_HEIGHT] = "arm-plane roll-centre height",
	[CH_ARB_DZ] = "anti-roll bar link movement", [CH_ARB_DZ_RATIO] = "anti-roll bar motion ratio",
	[CH_ARB_TWIST_EQ] = "anti-roll bar twist (eq. 3-28)", [CH_ARB_TWIST] = "anti-roll bar twist",
	[CH_ARB_TWIST_RATE] = "anti-roll bar twist rate", [CH_ARB_LINK] = "drop-link lean",
	[CH_SPRING] = "spring length", [CH_SPRING_RATIO] = "spring motion ratio",
	[CH_WHEEL_RATE] = "wheel rate",
};

const char *charac_label(int id)
{
	return id >= 0 && id < CH_COUNT ? (labels[id] ? labels[id] : info[id].name) : NULL;
}

const struct charac_info *charac_info(int id)
{
	return id >= 0 && id < CH_COUNT ? &info[id] : NULL;
}

int charac_list(unsigned flag, int ids[CH_COUNT])
{
	int n = 0;
	for (int i = 0; i < CH_COUNT; i++)
		if ((info[i].flags & flag) == flag)
			ids[n++] = i;
	return n;
}

/* Names match ignoring case, and '-' matches '_' (rc-height, rc_height). */
static int same_name(const char *a, const char *b)
{
	for (; *a && *b; a++, b++) {
		int ca = *a == '-' ? '_' : tolower((unsigned char)*a);
		int cb = *b == '-' ? '_' : tolower((unsigned char)*b);
		if (ca != cb)
			return 0;
	}
	return *a == *b;
}

int charac_find(const char *name)
{
	for (int i = 0; i < CH_COUNT; i++)
		if (same_name(name, info[i].name) || same_name(name, info[i].column))
			return i;
	return -1;
}

void charac_offer(struct lookup *l, unsigned flag)
{
	for (int i = 0; i < CH_COUNT; i++)
		if ((info[i].flags & flag) == flag) {
			lookup_name(l, info[i].name, i);
			lookup_alias(l, info[i].column, i);
		}
}

const char *charac_key(const char *word, char *buf, size_t size)
{
	size_t i = 0;
	for (; word[i] && i + 1 < size; i++)
		buf[i] = word[i] == '-' ? '_' : word[i];
	buf[i] = '\0';
	return buf;
}

/* The wheel's attitude and place: camber and toe are the design's static
 * values plus the change of the spin axis from its design direction: at
 * design that change is exactly 0, so the design pose reports
 * static-camber and static-toe themselves (atan2 of their sines and
 * cosines would differ in the last digit).  Then the lower arm's angle
 * and the strut. */
static void wheel_terms(const struct rig *r, const struct pose *p, struct charac *out)
{
	const struct geom *g = &r->g;
	const struct chain *c = &p->c;
	double *v = out->v;
	vec3 s = c->spin, dp = v3_sub(c->P, g->pt[PT_P]);
	double hs = sqrt(s.x * s.x + s.y * s.y);
	double dtoe = geom_toe_of(r->fwd, r->out, s) - r->toe_s0;

	v[CH_CAMBER] = g->camber0 + (geom_camber_at(s.z, hs) - r->camber_s0);
	v[CH_TOE] = g->toe0 + dtoe;
	v[CH_STEER] = dtoe * (g->frame.side == SIDE_LEFT ? -1 : 1);
	v[CH_TRACK] = v3_dot(v3_sub(c->T, r->T0), r->out);
	v[CH_WC_X] = dp.x;
	v[CH_WC_Y] = dp.y;
	v[CH_WC_Z] = dp.z;
	v[CH_WHEELBASE] = v3_dot(dp, r->fwd);
	v[CH_THETA] = c->theta * DEG;
	v[CH_STRUT] = c->strut; /* NaN for a kind without a strut */
	v[CH_STRUT_RATIO] = c->dstrut / c->dTz;
}

/* Steering-axis angles and its ground offsets from the contact patch:
 * across the wheel's heading h (spin x z) and along l, the spin axis's
 * ground-plane direction; both units of (spin.x, spin.y)'s length hs. */
static void axis_terms(const struct rig *r, const struct pose *p, struct charac *out)
{
	const struct chain *c = &p->c;
	double *v = out->v;
	vec3 k = c->k, s = c->spin, h, l, g, d;
	double t, ih = 1.0 / sqrt(s.x * s.x + s.y * s.y);

	v[CH_CASTER] = geom_atan2(-v3_dot(k, r->fwd), k.z) * DEG;
	v[CH_KPI] = geom_atan2(-v3_dot(k, r->out), k.z) * DEG;
	h = v3(s.y * ih, -s.x * ih, 0);
	if (v3_dot(h, r->fwd) < 0)
		h = v3_scale(h, -1);
	l = v3(s.x * ih, s.y * ih, 0);
	t = (c->T.z - c->ax.z) / k.z;
	g = v3_axpy(c->ax, t, k);
	d = v3_sub(c->T, g);
	v[CH_SCRUB] = v3_dot(d, l);
	v[CH_TRAIL] = -v3_dot(d, h);
}

/* The axis's offsets from the wheel centre at its height, along and
 * across the heading as trail and scrub are (the castor trail at the hub
 * and the kingpin offset of Lotus and Adams), and the ground trail seen
 * perpendicular to the axis in the wheel's side view (heading and up). */
static void offset_terms(const struct rig *r, const struct pose *p, struct charac *out)
{
	const struct chain *c = &p->c;
	double *v = out->v;
	vec3 k = c->k, s = c->spin, h, l, d;
	double ih = 1.0 / sqrt(s.x * s.x + s.y * s.y), t;

	h = v3(s.y * ih, -s.x * ih, 0);
	if (v3_dot(h, r->fwd) < 0)
		h = v3_scale(h, -1);
	l = v3(s.x * ih, s.y * ih, 0);
	t = (c->P.z - c->A.z) / k.z;
	d = v3_sub(c->P, v3_axpy(c->A, t, k));
	v[CH_HUB_TRAIL] = -v3_dot(d, h);
	v[CH_SPINDLE_OFFSET] = v3_dot(d, l);
	t = v3_dot(k, h);
	v[CH_NORMAL_TRAIL] = v[CH_TRAIL] * k.z / sqrt(t * t + k.z * k.z);
}

/* Instant centres, anti-dive and anti-lift, and the roll-centre lines. */
static void velocity_terms(const struct rig *r, const struct pose *p, struct charac *out)
{
	const struct chain *c = &p->c;
	const struct geom *g = &r->g;
	const struct vehicle *veh = &r->veh;
	double *v = out->v;
	struct vstate s;
	struct vpt f, sv, arm;

	memset(&out->rc, 0, sizeof out->rc);
	memset(&out->rc_arm, 0, sizeof out->rc_arm);
	if (!vel_state(c, &s))
		return;
	f = vel_fvic(&s);
	sv = vel_svic(&s);
	v[CH_FVSA] = vpt_place(f, s.T.y, s.T.z, &v[CH_FVIC_Y], &v[CH_FVIC_Z]);
	v[CH_SVSA] = vpt_place(sv, s.T.x, s.T.z, &v[CH_SVIC_X], &v[CH_SVIC_Z]);
	v[CH_ANTI_DIVE] = vel_anti_pct(vel_anti_tan(&s, g->frame.fwd, veh->brakes_inboard),
	                               veh->brake_front, veh->wheelbase, veh->cg_height);
	if (veh->front_driven)
		v[CH_ANTI_LIFT] = vel_anti_pct(vel_anti_tan(&s, g->frame.fwd, 1), 1.0, veh->wheelbase,
		                               veh->cg_height);
	out->rc = vel_rc_line(&s);
	if (vel_arm_fvic(r, c, &arm)) {
		vpt_coords(arm, s.T.y, s.T.z, &v[CH_ARM_FVIC_Y], &v[CH_ARM_FVIC_Z]);
		out->rc_arm = vline_through(s.T.y, s.T.z, arm);
	}
}

void charac_pair(const struct rig *r, struct charac *c, const struct charac *other,
                 const struct charac *mirror_of)
{
	const struct geom *g = &r->g;
	const struct charac *o = other ? other : mirror_of;
	double left = g->frame.side == SIDE_LEFT ? g->frame.out : -g->frame.out, lat;
	struct vline b, barm;

	if (!(c->mask & CM(CG_PAIR)))
		return;
	c->v[CH_RC_HEIGHT] = c->v[CH_RC_LATERAL] = c->v[CH_ARM_RC_HEIGHT] = NAN;
	if (c->status != SOLVE_OK || !o || o->status != SOLVE_OK || !(o->mask & CM(CG_VELOCITY)))
		return;
	b = other ? other->rc : vline_mirror(mirror_of->rc, r->veh.centre_y);
	barm = other ? other->rc_arm : vline_mirror(mirror_of->rc_arm, r->veh.centre_y);
	vel_roll_centre(c->rc, b, r->veh.centre_y, left, &c->v[CH_RC_HEIGHT], &c->v[CH_RC_LATERAL]);
	if (c->rc_arm.du != 0 || c->rc_arm.dv != 0) /* the arm construction exists */
		vel_roll_centre(c->rc_arm, barm, r->veh.centre_y, left, &c->v[CH_ARM_RC_HEIGHT], &lat);
}

/* At rack 0 the other wheel is this one's mirror image; elsewhere the
 * caller pairs the pose (charac_pair). */
static void pair_terms(const struct rig *r, const struct pose *p, struct charac *out)
{
	if (p->rack == 0)
		charac_pair(r, out, NULL, out);
}

/* The anti-roll bar's and the spring's (arb.h, spring.h). */
static void accessory_terms(const struct rig *r, const struct pose *p, struct charac *out)
{
	double *v = out->v;
	struct arb_wheel w;

	arb_wheel(r, &p->c, &w);
	v[CH_ARB_DZ] = w.dz;
	v[CH_ARB_DZ_RATIO] = w.dz_ratio;
	v[CH_ARB_TWIST_EQ] = w.twist_eq;
	v[CH_ARB_TWIST] = w.twist;
	v[CH_ARB_TWIST_RATE] = w.dtwist;
	v[CH_ARB_LINK] = w.link;
	spring_at(r, &p->c, &v[CH_SPRING], &v[CH_SPRING_RATIO], &v[CH_WHEEL_RATE]);
}

/* The groups, in the order they are computed: a group needs only groups
 * above it (tests/unit/test-charac checks). */
static const struct charac_group_info groups[CG_COUNT] = {
	[CG_POSE] = { "pose", "travel and rack", 0, NULL },
	[CG_WHEEL] = { "wheel", "camber, toe, steer, track, wheel centre, lower arm, strut", 0, wheel_terms },
	[CG_AXIS] = { "axis", "the steering axis: caster, kpi, scrub, trail", 0, axis_terms },
	[CG_OFFSETS] = { "offsets", "the axis at the wheel centre: hub trail, kingpin offset; normal trail",
	                 CM(CG_AXIS), offset_terms },
	[CG_VELOCITY] = { "velocity", "instant centres, swing arms, anti-dive, anti-lift", 0, velocity_terms },
	[CG_PAIR] = { "pair", "the roll centre, from both wheels", CM(CG_VELOCITY), pair_terms },
	[CG_ACCESSORY] = { "accessory", "the anti-roll bar and the spring/damper", 0, accessory_terms },
};

const struct charac_group_info *charac_group(int g)
{
	return g >= 0 && g < CG_COUNT ? &groups[g] : NULL;
}

charac_mask charac_mask_close(charac_mask m)
{
	m |= CM(CG_POSE);
	/* needs point up the table; unrolled, the table's constants fold */
#pragma GCC unroll 16
	for (int g = CG_COUNT - 1; g > 0; g--)
		if (m & CM(g))
			m |= groups[g].needs;
	return m & CM_ALL;
}

charac_mask charac_mask_of(int id)
{
	return id >= 0 && id < CH_COUNT ? charac_mask_close(CM(info[id].group)) : CM(CG_POSE);
}

charac_mask charac_mask_flag(unsigned flag)
{
	charac_mask m = CM(CG_POSE);
	for (int i = 0; i < CH_COUNT; i++)
		if ((info[i].flags & flag) == flag)
			m |= CM(info[i].group);
	return charac_mask_close(m);
}

charac_mask charac_mask_ids(const int *ids, int n)
{
	charac_mask m = CM(CG_POSE);
	for (int i = 0; i < n; i++)
		m |= charac_mask_of(ids[i]);
	return m;
}

int charac_has(const struct charac *c, int id)
{
	return id >= 0 && id < CH_COUNT && (c->mask & CM(info[id].group)) != 0;
}

void charac_arb(const struct charac *c, struct arb_wheel *w)
{
	w->dz = c->v[CH_ARB_DZ];
	w->dz_ratio = c->v[CH_ARB_DZ_RATIO];
	w->twist_eq = c->v[CH_ARB_TWIST_EQ];
	w->twist = c->v[CH_ARB_TWIST];
	w->dtwist = c->v[CH_ARB_TWIST_RATE];
	w->link = c->v[CH_ARB_LINK];
}

/* Every value NaN: four at a time, which the compiler stores two by two
 * (one at a time, the loop was a tenth of charac_compute). */
static void charac_blank(double *v)
{
	int i = 0;
	for (; i + 4 <= CH_COUNT; i += 4)
		v[i] = v[i + 1] = v[i + 2] = v[i + 3] = NAN;
	for (; i < CH_COUNT; i++)
		v[i] = NAN;
}

void charac_compute(const struct rig *r, const struct pose *p, charac_mask want, struct charac *out)
{
	charac_mask m = charac_mask_close(want | r->charac_also);

	charac_blank(out->v);
	out->v[CH_TRAVEL] = p->travel;
	out->v[CH_RACK] = p->rack;
	out->status = p->status;
	out->hit = p->status == SOLVE_STROKE || p->status == SOLVE_JOINT
	           ? p->hit : (struct limit_hit){ -1, NAN, NAN };
	out->mask = m;
	if (p->status != SOLVE_OK)
		return;
	/* unrolled, each compute is a direct call the compiler may inline */
#pragma GCC unroll 16
	for (int g = CG_POSE + 1; g < CG_COUNT; g++)
		if (m & CM(g))
			groups[g].compute(r, p, out);
}

const char *charac_reason(const struct charac *c, char *buf, size_t size)
{
	if ((c->status != SOLVE_STROKE && c->status != SOLVE_JOINT) || c->hit.id < 0)
		return solve_reason(c->status);
	limit_text(&c->hit, buf, size);
	return buf;
}

enum solve_status charac_solve(const struct rig *r, double travel, double rack, charac_mask want,
                               struct solve_warm *warm, struct pose *p, struct charac *out)
{
	solve_pose(r, travel, rack, warm, p);
	charac_compute(r, p, want, out);
	if (p->status == SOLVE_OK && rack != 0 && (out->mask & CM(CG_PAIR))) {
		struct pose q;
		struct charac o;
		solve_pose(r, travel, -rack, NULL, &q);
		charac_compute(r, &q, CM(CG_VELOCITY), &o);
		charac_pair(r, out, NULL, &o);
	}
	return p->status;
}
