/* cmd-metric.c - metrics: the named scalar metrics of the design, and the
 * metric-list argument the study commands share. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "cmd.h"
#include "cmd-study.h"
#include "handlers.h"

int arg_metrics(struct session *s, int argc, char **argv, metric_set *set)
{
	*set = 0;
	for (int i = 0; i < argc; i++) {
		int id;
		if (strcasecmp(argv[i], "all") == 0) {
			*set |= METRIC_ALL;
			continue;
		}
		if ((id = metric_find(argv[i])) < 0) {
			char dym[80];
			return session_err(s, "unknown metric '%.40s' ('help metrics' lists them)%s", argv[i],
			                   did_you_mean_metric(argv[i], dym, sizeof dym));
		}
		*set |= METRIC_BIT(id);
	}
	if (!*set)
		*set = METRIC_ALL;
	return 0;
}

void metric_label(int id, char *buf, size_t size)
{
	const struct metric_info *in = metric_info(id);
	if (*in->unit)
		snprintf(buf, size, "%s [%s]", in->name, in->unit);
	else
		snprintf(buf, size, "%s", in->name);
}

int cmd_metrics(struct session *s, int argc, char **argv)
{
	metric_set want;
	double m[MT_COUNT];
	const char *why;
	int w = 14;

	if (arg_metrics(s, argc - 1, argv + 1, &want) < 0)
		return -1;
	metric_eval(&s->d, want, m, &why);
	for (int i = 0; i < MT_COUNT; i++) /* the names' column: 14, or the longest asked for */
		if ((want & METRIC_BIT(i)) && (int)strlen(metric_info(i)->name) > w)
			w = (int)strlen(metric_info(i)->name);
	for (int i = 0; i < MT_COUNT; i++) {
		const struct metric_info *in = metric_info(i);
		if (!(want & METRIC_BIT(i)))
			continue;
		if (isnan(m[i]))
			session_out(s, "  %-*s %14s %-6s %s\n", w, in->name, "-", in->unit, in->summary);
		else
			session_out(s, "  %-*s %14.6g %-6s %s\n", w, in->name, m[i], in->unit, in->summary);
	}
	if (why)
		session_out(s, "  (-: cannot be computed: %s)\n", why);
	return 0;
}
