/* problem.c - the empty problem: nothing free, no constraints. */
#include "problem.h"

#include <string.h>

void problem_init(struct problem *p)
{
	memset(p, 0, sizeof *p);
}
