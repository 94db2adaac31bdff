/* column.h - the steering column and rack dynamics of thesis section
 * 4.2.1 as linear state-space models: no assist (eqs. 4-1..4-6) and
 * hydraulic assist through the rotary valve's torsion bar (eqs. 4-7..4-14).
 *
 * The matrices are derived here from the component equations, not copied
 * from the printed eqs. 4-5 and 4-14 (docs/case-studies.md lists the
 * printed terms that differ and why).  The steering-wheel angle u(t) is
 * the input; its rate enters through the column damper, so the model is
 *     x' = A x + b0 u + b1 u'.
 * Integrating it is the command layer's (column-gsl.c, GSL); this module
 * builds the model, evaluates inputs and outputs, and the frequency-domain
 * system, in SI units inside and user units (deg, mm) at its edges.
 * No I/O, no foreign library. */
#ifndef HP_COLUMN_H
#define HP_COLUMN_H

#include <stddef.h>

/* The parameters as the settings hold them (user units). */
struct column_spec {
	int hydraulic;      /* 0: no assist, 1: hydraulic assist */
	double k_sc, c_sc;  /* steering column stiffness N m/deg, damping N m s/deg */
	double i_sw, i_p;   /* steering-wheel and pinion inertia, kg m^2 */
	double k_t, c_t;    /* tyre resistance at the rack, per wheel: N/mm, N s/mm */
	double m_r;         /* rack mass, kg (hydraulic model) */
	double k_v, c_v;    /* valve torsion bar: N m/deg, N m s/deg */
	double i_v;         /* valve (and column below k_sc) inertia, kg m^2 */
	double area;        /* cylinder piston area A, mm^2 */
	double rho;         /* fluid density, kg/m^3 */
	double k1;          /* valve flow gain, kg/(s deg) of valve twist */
	double k2;          /* valve flow-pressure coefficient, kg/(s MPa) */
	double time;        /* simulated time, s; 0: auto (column_window) */
	double rate;        /* output samples per second, Hz */
};

/* Typical passenger-car values (placeholders; help/dynamics.txt). */
void column_spec_init(struct column_spec *c);

#define COLUMN_MAX_STATES 4

/* The linear model in SI units (rad, m, s).  States: no assist
 * [theta_p, theta_p']; hydraulic [theta_p, theta_p', theta_v, theta_v']. */
struct column_model {
	int n, hydraulic;
	double a[COLUMN_MAX_STATES][COLUMN_MAX_STATES];
	double b0[COLUMN_MAX_STATES], b1[COLUMN_MAX_STATES];
	double r_p;                 /* pinion radius, m */
	double k_sc, c_sc, i_sw;    /* N m/rad, N m s/rad, kg m^2 */
	double k_t, c_t;            /* N/m, N s/m per wheel */
	double gain_h;              /* A k1 / k2: assist force per valve twist, N/rad */
	double damp_h;              /* A^2 rho / k2: hydraulic damping on the rack, N s/m */
	int top;                    /* state index of the column's lower end: theta_p or theta_v */
};

/* Build the model of spec with pinion radius r_p (mm).  Returns 0, or -1
 * with a static reason if a parameter makes it singular (a zero inertia). */
int column_model_build(const struct column_spec *c, double pinion_radius, struct column_model *m,
                       const char **why);

/* The steering-wheel input. */
enum column_input_kind { INPUT_STEP, INPUT_RAMP, INPUT_SINE, INPUT_TABLE };

struct column_input {
	enum column_input_kind kind;
	double amp;           /* deg: step height, ramp end value, sine amplitude */
	double param;         /* ramp: rise time s; sine: frequency Hz */
	const double *t, *v;  /* table: n increasing times (s) and angles (deg) */
	size_t n;
};

/* The time constant of the slowest decaying mode of eigenvalues with
 * real parts re[0..n), 1 / min(-re) over re < 0, s; NaN if none decays. */
double column_slowest_tau(const double re[], int n);

/* The default simulated window for input in: the input's own time (a
 * ramp's rise, COLUMN_SINE_PERIODS periods of a sine, a table's last
 * time; a step's 0) and then the time the slowest mode (time constant
 * tau) takes to decay to COLUMN_SETTLE of its start, tau ln(1 / SETTLE). */
#define COLUMN_SETTLE 1e-3
#define COLUMN_SINE_PERIODS 3
double column_window(const struct column_input *in, double tau);

/* The input at time t >= 0: angle (rad), rate (rad/s), acceleration
 * (rad/s^2).  Step: amp from t = 0 on (its impulse at 0 is in the model's
 * jump, not in u').  Ramp: 0 to amp over param seconds, then held.  Sine:
 * amp sin(2 pi f t).  Table: linear between samples, held after the last;
 * its acceleration is 0 (impulses at the samples are not shown). */
void column_input_at(const struct column_input *in, double t, double u[3]);

/* The right-hand side in the variable z = x - b1 u, which stays continuous
 * through a step of u: z' = A z + (A b1 + b0) u.  x(0-) = 0 and u(0-) = 0
 * give z(0) = 0.  zdot gets n values. */
void column_rhs(const struct column_model *m, const double z[], double u, double zdot[]);
/* x from z at input u (rad). */
void column_state(const struct column_model *m, const double z[], double u, double x[]);

/* Everything a sample reports, in user units. */
struct column_out {
	double t;          /* s */
	double sw;         /* steering-wheel angle, deg */
	double pinion;     /* pinion angle, deg */
	double valve;      /* valve angle, deg (NaN without assist) */
	double rack;       /* rack travel r_p theta_p, mm (+ with a positive pinion angle) */
	double torque;     /* driver's steering-wheel torque, N m (eq. 4-6) */
	double assist;     /* hydraulic force on the rack F_H, N (eq. 4-8; 0 without) */
	double tyre;       /* tyre resistance on the rack 2 (K s + C s'), N (eq. 4-4) */
};

/* The outputs at state x and input u[3] (column_input_at) at time t. */
void column_outputs(const struct column_model *m, double t, const double x[], const double u[3],
                    struct column_out *o);

/* Frequency domain at s = j w (w rad/s): the complex system M X = r with
 * M = s I - A and r = b0 + s b1 (per radian of steering-wheel angle), as
 * separate real and imaginary parts, n x n row-major. */
void column_freq_system(const struct column_model *m, double w, double mre[], double mim[],
                        double rre[], double rim[]);

/* From the complex response X (per rad of input) at w: rack travel per
 * steering-wheel angle (mm/deg) and driver torque per steering-wheel angle
 * (N m/deg), as real and imaginary parts. */
void column_freq_outputs(const struct column_model *m, double w, const double xre[],
                         const double xim[], double rack[2], double torque[2]);

#endif
