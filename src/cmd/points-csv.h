/* points-csv.h - hardpoint's own table of hard points (import-table.c). */
#ifndef HP_POINTS_CSV_H
#define HP_POINTS_CSV_H

#define POINTS_CSV_HEADER "name,x,y,z"

#endif
