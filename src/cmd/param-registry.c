/* param-registry.c - the one list of settings tables.
 *
 * A module with settings defines its table next to its code with
 * PARAM_GROUP (param.h) and adds one line here, where it should appear in
 * `show params` and in saved files.  test-help checks that every name is
 * unique and documented in help/settings.txt and man/hardpoint.1. */
#include "param.h"

extern const struct param_group geometry_params, vehicle_params, sweep_params, steering_params,
	cost_params, dynamics_params, equiv_params, arb_params, spring_params, joint_params,
	stop_params, loads_params, ride_params, view_params;

static const struct param_group *const groups[] = {
	&geometry_params,
	&vehicle_params,
	&sweep_params,
	&steering_params,
	&cost_params,
	&dynamics_params,
	&equiv_params,
	&arb_params,
	&spring_params,
	&joint_params,
	&stop_params,
	&loads_params,
	&ride_params,
	&view_params,
};

const struct param_group *const *param_groups(size_t *n)
{
	*n = sizeof groups / sizeof groups[0];
	return groups;
}
