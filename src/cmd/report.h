/* report.h - text reports of poses, tables and statics for the session.
 *
 * Formatting only: numbers come from the engine, text goes to the
 * session's sink.  Fixed decimals per unit so columns line up. */
#ifndef HP_REPORT_H
#define HP_REPORT_H

#include <stdio.h>

#include "engine.h"
#include "session.h"
#include "strbuf.h"

/* One value as a report shows it ("-" for not applicable): with dec
 * decimals, or with the decimals of characteristic id. */
void report_num(struct strbuf *b, double v, int width, int dec);
void report_value(struct strbuf *b, int id, double v, int width);
/* One CSV field: the number, or empty for not applicable; then a comma. */
void report_csv_num(struct strbuf *b, double v);

/* All characteristics of one pose, one per line. */
void report_charac(struct session *s, const struct charac *c);

/* The moved points of pose p of rig r, with the accessories' L and S
 * where the design has them. */
void report_points(struct session *s, const struct rig *r, const struct pose *p);

/* A sweep table with a header of names and units. */
void report_table(struct session *s, const struct table *t);

/* The whole table as CSV text (header, then rows; failed rows keep travel
 * and rack and leave the rest empty). */
void report_csv(const struct table *t, struct strbuf *b);

/* Two-wheel steering rows: over rack travel, or over wheel travel
 * (by_travel) at a fixed rack; and as CSV. */
void report_steer_table(struct session *s, const struct steer_pose *rows, size_t n, int by_travel);
void report_steer_csv(const struct steer_pose *rows, size_t n, struct strbuf *b);

/* The body-roll table of both wheels (roll.h), with the roll-camber and
 * roll-steer coefficients at zero roll. */
struct roll_pose;
void report_roll(struct session *s, const struct steer_rig *sr, const struct roll_pose *rows,
                 size_t n);
/* Its CSV, for export csv: one row per roll angle, both wheels, the roll
 * centre and the anti-roll bar (empty where not defined or not solved). */
void report_roll_csv(const struct roll_pose *rows, size_t n, struct strbuf *b);

/* Statics of the design pose, the mechanism and its links. */
int report_statics(struct session *s);
/* The front axle's roll and ride figures at design (report-ride.c) of
 * rig r with characteristics c; and roll steer at rack in words, the
 * axle's mean steer per degree of roll into *axle. */
void report_ride(struct session *s, const struct rig *r, const struct charac *c);
const char *report_roll_steer_words(const struct steer_rig *sr, double rack, double *axle);

/* The load cases (case): every one, or case id alone (id >= 0). */
void report_cases(struct session *s, const struct design *d, int id);
/* The loads at the pose of lp (loads.h): one case in full, or a table of
 * the cases ids[0..n). */
void report_loads_case(struct session *s, const struct design *d, const struct load_pose *lp, int id);
void report_loads_table(struct session *s, const struct design *d, const struct load_pose *lp,
                        const int *ids, int n);

#endif
