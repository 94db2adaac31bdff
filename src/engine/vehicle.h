/* vehicle.h - the car around the axle: track, centre plane, wheelbase,
 * turning circle, mass and its centre, and the brake and drive layout.
 *
 * Held once in the design (struct design's veh), beside the geometry;
 * the solver's rig, the axle and steering take it explicitly.  Geometry
 * alone (struct geom) knows nothing of the car.  No I/O. */
#ifndef HP_VEHICLE_H
#define HP_VEHICLE_H

#include "geom.h"

struct vehicle {
	double track;        /* mm; 0 = from the geometry (vehicle_track) */
	double centre_y;     /* y of the vehicle centre plane, mm */
	double wheelbase;    /* mm */
	double turn_radius;  /* minimum turning radius at the CG, mm */
	double rear_to_cg;   /* rear axle to CG, longitudinal, mm */
	double cg_height;    /* centre of mass above the ground, mm */
	double brake_front;  /* front axle's share of the braking force, 0..1 */
	int brakes_inboard;  /* 1: front brakes on the body, torque through the shafts */
	int front_driven;    /* 1: the front axle is driven */
	double spring_rate;  /* spring/damper's spring rate, N/mm (spring.h) */
	double arb_rate;     /* anti-roll bar's torsional rate, N.m per deg of twist (arb.h) */
	double mass;         /* the car's mass, kg (the load cases, loads.h) */
	/* roll and ride (ride.h): the tyre's vertical rate, N/mm; the unsprung
	 * mass of a corner, kg; and the rear axle's roll stiffness (its tyres
	 * included), N.m/deg, and roll-centre height, mm, until hardpoint
	 * models a rear axle */
	double tyre_rate, unsprung, rear_roll_k, rear_rc_height;
};

void vehicle_init(struct vehicle *v);   /* the defaults of a new design */

/* The track the steering and statics use: the setting, or twice the wheel
 * centre's distance from the centre plane. */
double vehicle_track(const struct vehicle *v, const struct geom *g);

#endif
