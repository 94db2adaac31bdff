/* param-dynamics.c - the settings of the steering-column dynamics
 * (column.h, `help dynamics`): the model and every parameter of thesis
 * eqs. 4-1..4-14, with the simulated time and output rate.  Registered in
 * param-registry.c. */
#include "param.h"

#define C(f) offsetof(struct design, column.f)

static const struct choice assists[] = { { "none", 0 }, { "hydraulic", 1 }, { NULL, 0 } };

static const struct param dynamics[] = {
	{ "dyn-assist", P_CHOICE, "", 0, 0, C(hydraulic), "dynamics model: none (eqs. 4-1..4-6) or hydraulic (eqs. 4-7..4-14)", assists },
	{ "dyn-column-k", P_NUMBER, "N.m/deg", 0.01, 10000, C(k_sc), "steering-column torsional stiffness k_sc", NULL },
	{ "dyn-column-c", P_NUMBER, "N.m.s/deg", 0, 100, C(c_sc), "steering-column torsional damping c_sc", NULL },
	{ "dyn-wheel-inertia", P_NUMBER, "kg.m^2", 0, 10, C(i_sw), "steering-wheel moment of inertia I_sw (driver torque, eq. 4-6)", NULL },
	{ "dyn-pinion-inertia", P_NUMBER, "kg.m^2", 1e-06, 10, C(i_p), "pinion moment of inertia I_p", NULL },
	{ "dyn-tyre-k", P_NUMBER, "N/mm", 0, 100000, C(k_t), "tyre resistance stiffness at the rack per wheel, K_t = K_eq", NULL },
	{ "dyn-tyre-c", P_NUMBER, "N.s/mm", 0, 10000, C(c_t), "tyre resistance damping at the rack per wheel, C_t = C_eq", NULL },
	{ "dyn-rack-mass", P_NUMBER, "kg", 0, 1000, C(m_r), "rack mass m_r (hydraulic model)", NULL },
	{ "dyn-bar-k", P_NUMBER, "N.m/deg", 0.01, 10000, C(k_v), "rotary valve torsion-bar stiffness k_v", NULL },
	{ "dyn-bar-c", P_NUMBER, "N.m.s/deg", 0, 100, C(c_v), "rotary valve torsion-bar damping c_v", NULL },
	{ "dyn-valve-inertia", P_NUMBER, "kg.m^2", 1e-06, 10, C(i_v), "valve moment of inertia I_v", NULL },
	{ "dyn-piston-area", P_NUMBER, "mm^2", 0, 100000, C(area), "power cylinder piston area A", NULL },
	{ "dyn-fluid-density", P_NUMBER, "kg/m^3", 100, 5000, C(rho), "hydraulic fluid density rho", NULL },
	{ "dyn-valve-k1", P_NUMBER, "kg/(s.deg)", 0, 1000, C(k1), "valve flow gain k1 (mass flow per valve twist)", NULL },
	{ "dyn-valve-k2", P_NUMBER, "kg/(s.MPa)", 1e-06, 1000, C(k2), "valve flow-pressure coefficient k2", NULL },
	{ "dyn-time", P_TRACK, "s", 0.001, 3600, C(time), "dynamics: simulated time, or auto (the slowest mode's decay)", NULL },
	{ "dyn-rate", P_NUMBER, "Hz", 1, 100000, C(rate), "dynamics: output samples per second", NULL },
};
PARAM_GROUP(dynamics_params, "dynamics", dynamics);
