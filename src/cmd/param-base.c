/* param-base.c - the settings tables of the base design: geometry,
 * vehicle, sweeps, steering target, cost and problem.
 *
 * Each table is one module's settings (param.h); a later module defines
 * its own beside its code and registers it in param-registry.c. */
#include "param.h"

#define G(f) offsetof(struct design, g.f)
#define V(f) offsetof(struct design, veh.f)
#define D(f) offsetof(struct design, f)

/* P_CHOICE fields are int-sized: enums here are ints. */
_Static_assert(sizeof(enum geom_side) == sizeof(int), "enum geom_side is int-sized");
_Static_assert(sizeof(enum steer_target) == sizeof(int), "enum steer_target is int-sized");
_Static_assert(sizeof(enum cost_form) == sizeof(int), "enum cost_form is int-sized");

static const struct choice xsign[] = { { "+x", 1 }, { "-x", -1 }, { NULL, 0 } };
static const struct choice ysign[] = { { "+y", 1 }, { "-y", -1 }, { NULL, 0 } };
static const struct choice sides[] = { { "left", SIDE_LEFT }, { "right", SIDE_RIGHT }, { NULL, 0 } };
static const struct choice forms[] = {
	{ "squares", FORM_SQUARES }, { "literal", FORM_LITERAL }, { NULL, 0 } };
static const struct choice on_off[] = {
	{ "on", 1 }, { "off", 0 }, { "1", 1 }, { "0", 0 }, { NULL, 0 } };
static const struct choice brakes[] = { { "outboard", 0 }, { "inboard", 1 }, { NULL, 0 } };
/* The same words as the target command (cmd-steer.c). */
static const struct choice targets[] = {
	{ "ackermann", TARGET_ACKERMANN }, { "anti", TARGET_ANTI }, { "parallel", TARGET_PARALLEL },
	{ "perfect", TARGET_PERFECT }, { "anti-ackermann", TARGET_ANTI }, { "reverse", TARGET_ANTI },
	{ NULL, 0 } };

static const struct param geometry[] = {
	{ "radius", P_NUMBER, "mm", 50, 2000, G(radius), "loaded wheel radius R", NULL },
	{ "static-camber", P_NUMBER, "deg", -15, 15, G(camber0), "camber at design, + top outward", NULL },
	{ "static-toe", P_NUMBER, "deg", -15, 15, G(toe0), "toe at design, + toe-in", NULL },
	{ "forward", P_CHOICE, "", 0, 0, G(frame.fwd), "which way the car's forward points in the hard-point frame: +x or -x", xsign },
	{ "outward", P_CHOICE, "", 0, 0, G(frame.out), "which way is outward for the modelled wheel: +y or -y", ysign },
	{ "side", P_CHOICE, "", 0, 0, G(frame.side), "which wheel the hard points describe: left or right", sides },
};
PARAM_GROUP(geometry_params, "geometry", geometry);

static const struct param vehicle[] = {
	{ "track", P_TRACK, "mm", 100, 5000, V(track), "vehicle track; auto = twice the wheel centre's distance from the centre plane", NULL },
	{ "centre", P_NUMBER, "mm", -1e5, 1e5, V(centre_y), "y of the vehicle centre plane in the hard-point frame", NULL },
	{ "wheelbase", P_NUMBER, "mm", 100, 10000, V(wheelbase), "vehicle wheelbase", NULL },
	{ "turn-radius", P_NUMBER, "mm", 1000, 100000, V(turn_radius), "minimum turning radius, measured at the centre of mass", NULL },
	{ "rear-cg", P_NUMBER, "mm", 0, 10000, V(rear_to_cg), "longitudinal distance from the rear axle to the centre of mass", NULL },
	{ "cg-height", P_NUMBER, "mm", 100, 3000, V(cg_height), "height of the centre of mass above the ground (anti-dive, anti-lift)", NULL },
	{ "brake-front", P_NUMBER, "", 0, 1, V(brake_front), "front axle's share of the braking force (anti-dive)", NULL },
	{ "brakes", P_CHOICE, "", 0, 0, V(brakes_inboard), "front brakes outboard (at the wheel) or inboard (on the body)", brakes },
	{ "front-driven", P_CHOICE, "", 0, 0, V(front_driven), "the front axle is driven (anti-lift): on or off", on_off },
};
PARAM_GROUP(vehicle_params, "vehicle", vehicle);

static const struct param sweep[] = {
	{ "travel", P_RANGE, "mm", -500, 500, D(travel), "default wheel-travel sweep: FROM TO STEP", NULL },
	{ "rack", P_RANGE, "mm", -500, 500, D(rack), "default rack-travel sweep: FROM TO STEP", NULL },
	{ "roll", P_RANGE, "deg", -45, 45, D(roll), "default body-roll sweep: FROM TO STEP, + right side down", NULL },
};
PARAM_GROUP(sweep_params, "sweep", sweep);

static const struct param steering[] = {
	{ "target", P_CHOICE, "", 0, 0, D(steer.target), "steering target: ackermann, anti, parallel or perfect", targets },
	{ "blend-lo", P_NUMBER, "deg", 0, 45, D(steer.blend_lo), "perfect target: anti-Ackermann up to this inner angle", NULL },
	{ "blend-hi", P_NUMBER, "deg", 0, 60, D(steer.blend_hi), "perfect target: Ackermann from this inner angle", NULL },
	{ "pinion-radius", P_NUMBER, "mm", 1, 100, D(steer.pinion_radius), "rack travel per radian of the pinion and steering wheel (c-factor / 2 pi)", NULL },
};
PARAM_GROUP(steering_params, "steering", steering);

static const struct param cost[] = {
	{ "cost-form", P_CHOICE, "", 0, 0, D(cost.form), "squares (each characteristic squared alone) or literal (eq. 5-2)", forms },
	{ "cost-bounds", P_BOUNDS, "mm", -500, 500, D(cost.bounds), "wheel-travel interval bounds of the cost: LOW MID1 MID2 HIGH", NULL },
	{ "cost-split", P_NUMBER, "", 0.01, 0.99, D(cost.split), "steering intervals split at this fraction of each lock (1/3)", NULL },
	{ "cost-step", P_NUMBER, "mm", 0.5, 100, D(cost.step), "wheel-travel step of the cost grid", NULL },
	{ "cost-nodes", P_INT, "", 3, COST_GRID_MAX - 1, D(cost.nodes), "rack nodes of the cost grid, from right to left full lock", NULL },
	{ "keep-tie-rod", P_CHOICE, "", 0, 0, D(prob.keep_tie_rod), "optimizer keeps the tie-rod length (eq. 5-14): on or off", on_off },
};
PARAM_GROUP(cost_params, "cost", cost);
