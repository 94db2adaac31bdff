/* ride.h - the front axle's ride and roll figures from its pieces: the
 * wheel rate of the spring, the tyre's rate, the anti-roll bar's roll
 * stiffness, the roll centres and the car's mass and centre of mass.
 *
 * Milliken and Milliken, Race Car Vehicle Dynamics (RCVD), ch. 16 and
 * 18: the ride rate is the wheel rate and the tyre in series; an axle's
 * roll stiffness from its springs is K_W t^2 / 2 per radian, the bar's
 * adds, and the tyres (K_T t^2 / 2) are in series with both; the sprung
 * mass rolls about the roll axis through both roll centres, so the roll
 * gradient is M_s g h1 / (K_F + K_R), h1 the sprung centre of mass above
 * the roll axis; the lateral load transfer of an axle per g is
 * (M_s g / t) (h1 K / (K_F + K_R) + z_rc m_axle / M_s).  Simplifications
 * (said in help roll-ride): the unsprung masses' own transfer is left
 * out, the sprung centre of mass is the car's (cg-height), the rear
 * corners carry the front's unsprung mass and the rear track is the
 * front's, until hardpoint models a rear axle.  No I/O. */
#ifndef HP_RIDE_H
#define HP_RIDE_H

struct ride_spec {
	double wheel_rate;   /* N/mm at each front wheel from its spring, at design */
	double tyre_rate;    /* N/mm, each tyre's vertical rate */
	double arb_roll_k;   /* N.m/deg of body roll from the front bar (0: none) */
	double track;        /* mm, front (and, for now, rear) */
	double mass;         /* kg, the car */
	double unsprung;     /* kg, each corner */
	double wheelbase, rear_to_cg, cg_height; /* mm */
	double rc_front, rc_rear;  /* roll-centre heights above the ground, mm */
	double rear_roll_k;  /* N.m/deg, the rear axle's, its tyres included */
};

struct ride_result {
	double ride_rate;        /* N/mm, wheel rate and tyre in series */
	double corner_mass;      /* kg sprung on one front wheel */
	double ride_freq;        /* Hz, sqrt(ride rate / corner mass) / 2 pi */
	double roll_k_springs;   /* N.m/deg, the front springs alone */
	double roll_k_wheels;    /* N.m/deg, springs and bar (tyres rigid) */
	double roll_k_front;     /* N.m/deg, with the tyres in series */
	double roll_axis;        /* mm, the roll axis's height under the centre of mass */
	double roll_gradient;    /* deg of body roll per g of lateral acceleration */
	double lltd_front;       /* the front's share of the lateral load transfer, 0..1 */
	double transfer_front;   /* N of vertical load moved across the front axle per g */
};

/* The figures of s into r; NaN where an input is missing or out of its
 * domain (no sprung mass, a roll axis above the centre of mass is kept:
 * the gradient is then negative, the body leans into the turn). */
void ride_compute(const struct ride_spec *s, struct ride_result *r);

/* Roll steer of both wheels (roll_coefficients' toe rates, deg/deg) as
 * the axle's mean steer per degree of roll, + turning left; roll + is
 * right side down, as in a left turn, so a negative value steers the
 * axle out of the turn: roll understeer. */
double ride_axle_roll_steer(const double steer_toe[2]);
/* "roll understeer", "roll oversteer" or "no roll steer" (under 1e-4 deg/deg). */
const char *ride_roll_steer_words(double axle_roll_steer);

#endif
