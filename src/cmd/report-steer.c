/* report-steer.c - text and CSV reports of the two-wheel steering tables. */
#include <math.h>

#include "report.h"

static const char *inner_name(const struct steer_pose *p)
{
	return p->inner == WHEEL_LEFT ? "L" : p->inner == WHEEL_RIGHT ? "R" : "-";
}

void report_steer_table(struct session *s, const struct steer_pose *rows, size_t n, int by_travel)
{
	struct strbuf b;

	sb_init(&b);
	sb_printf(&b, "%8s %8s %8s %5s %8s %8s %8s %8s %8s %8s %8s %8s %8s %6s  status\n",
	          by_travel ? "travel" : "rack", "left", "right", "inner", "d_in", "d_out",
	          "target", "error", "ack", "ack_cot", "trackL", "trackR", "wheel", "ratio");
	sb_printf(&b, "%8s %8s %8s %5s %8s %8s %8s %8s %8s %8s %8s %8s %8s %6s\n", "mm", "deg", "deg", "",
	          "deg", "deg", "deg", "deg", "%", "%", "mm", "mm", "deg", "");
	for (size_t i = 0; i < n; i++) {
		const struct steer_pose *p = &rows[i];
		report_num(&b, by_travel ? p->travel : p->rack, 8, 2);
		report_num(&b, p->wheel[WHEEL_LEFT].v[CH_STEER], 9, 3);
		report_num(&b, p->wheel[WHEEL_RIGHT].v[CH_STEER], 9, 3);
		sb_printf(&b, " %5s", inner_name(p));
		report_num(&b, p->d_in, 9, 3);
		report_num(&b, p->d_out, 9, 3);
		report_num(&b, p->target_out, 9, 3);
		report_num(&b, p->error, 9, 3);
		report_num(&b, p->ack_angle, 9, 1);
		report_num(&b, p->ack_cot, 9, 1);
		report_num(&b, p->wheel[WHEEL_LEFT].v[CH_TRACK], 9, 2);
		report_num(&b, p->wheel[WHEEL_RIGHT].v[CH_TRACK], 9, 2);
		report_num(&b, p->sw, 9, 1);
		report_num(&b, p->ratio, 7, 2);
		sb_printf(&b, "  %s\n", solve_code(p->status));
	}
	session_out(s, "%s", sb_str(&b));
	sb_free(&b);
}

void report_steer_csv(const struct steer_pose *rows, size_t n, struct strbuf *b)
{
	sb_add(b, "travel_mm,rack_mm,left_steer_deg,right_steer_deg,inner,inner_deg,outer_deg,"
	          "target_outer_deg,steer_error_deg,ackermann_angle_pct,ackermann_cot_pct,"
	          "left_toe_deg,right_toe_deg,left_track_mm,right_track_mm,"
	          "left_camber_deg,right_camber_deg,steering_wheel_deg,overall_ratio,overall_ratio_secant,status\n");
	for (size_t i = 0; i < n; i++) {
		const struct steer_pose *p = &rows[i];
		const double *L = p->wheel[WHEEL_LEFT].v, *R = p->wheel[WHEEL_RIGHT].v;
		report_csv_num(b, p->travel);
		report_csv_num(b, p->rack);
		report_csv_num(b, L[CH_STEER]);
		report_csv_num(b, R[CH_STEER]);
		sb_printf(b, "%s,", p->status == SOLVE_OK ? (p->inner == WHEEL_LEFT ? "left" : p->inner == WHEEL_RIGHT ? "right" : "none") : "");
		report_csv_num(b, p->d_in);
		report_csv_num(b, p->d_out);
		report_csv_num(b, p->target_out);
		report_csv_num(b, p->error);
		report_csv_num(b, p->ack_angle);
		report_csv_num(b, p->ack_cot);
		report_csv_num(b, L[CH_TOE]);
		report_csv_num(b, R[CH_TOE]);
		report_csv_num(b, L[CH_TRACK]);
		report_csv_num(b, R[CH_TRACK]);
		report_csv_num(b, L[CH_CAMBER]);
		report_csv_num(b, R[CH_CAMBER]);
		report_csv_num(b, p->sw);
		report_csv_num(b, p->ratio);
		report_csv_num(b, p->ratio_secant);
		sb_printf(b, "%s\n", solve_code(p->status));
	}
}
