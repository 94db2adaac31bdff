/* engine.h - the engine's one face: what the command layer, the numeric
 * layer, the front ends, the tests, the bench and the fuzzing harness may
 * use of src/engine/.
 *
 * The engine is plain C over plain structs: geometry and its topologies
 * (kinds), the pose solve and its velocity state, the characteristics,
 * sweeps, the axle and its steering, body roll, the equivalent topology,
 * the accessories, the static loads, the cost, the optimizer's problem and its evaluation,
 * the metrics and studies, the steering-column model and the plausibility
 * checks.  It does no I/O, never prints and links no foreign library.
 * Files inside the engine include the headers they need by name; files
 * outside it include this one (tests/cycles.sh checks both).  The kinds'
 * shared solver (arm.h, rig.h) and the registry's list (kind-list.h) are
 * the engine's own and are reached through solve.h and kind.h. */
#ifndef HP_ENGINE_H
#define HP_ENGINE_H

#include "vec3.h"
#include "xalloc.h"
#include "lookup.h"
#include "geom.h"
#include "kind.h"
#include "solve.h"
#include "velocity.h"
#include "charac.h"
#include "sweep.h"
#include "vehicle.h"
#include "axle.h"
#include "steer.h"
#include "roll.h"
#include "ride.h"
#include "equiv.h"
#include "topo.h"
#include "mount.h"
#include "arb.h"
#include "spring.h"
#include "joint.h"
#include "loads.h"
#include "design.h"
#include "cost.h"
#include "problem.h"
#include "evaluate.h"
#include "metric.h"
#include "rng.h"
#include "study.h"
#include "column.h"
#include "sanity.h"
#include "distance.h"
#include "sketch.h"
#include "view.h"

#endif
