/* points-csv.h - the hard points as CSV (cmd-points.c). */
#ifndef HP_POINTS_CSV_H
#define HP_POINTS_CSV_H

#include "engine.h"
#include "strbuf.h"

#define POINTS_CSV_HEADER "name,x,y,z"

/* The header, then a row name,x,y,z per defined point (exact numbers). */
void points_csv(const struct geom *g, struct strbuf *b);

#endif
