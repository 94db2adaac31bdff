/* words.c - the words of hardpoint's registries, one a line, for the
 * fuzzing dictionary (tests/fuzz/dict.sh adds the keywords of the choice
 * tables and the special paths).
 *
 * Walks the tables themselves, so that a new command, setting, point,
 * metric, characteristic, topology or preset is in the dictionary the day
 * it is added: every command and alias with the words of its usage and
 * its first argument's choices; every setting with the words of its
 * choices; every hard point, alone and as POINT.x/.y/.z; every metric and
 * characteristic with its CSV column; every topology and alias; every
 * preset. */
#include <ctype.h>
#include <stdio.h>
#include <string.h>

#include "cmd.h"
#include "engine.h"
#include "param.h"
#include "preset.h"

static void word(const char *w)
{
	if (w && *w)
		printf("%s\n", w);
}

/* The lower-case words and -options of a usage line: "sweep
 * travel|rack|grid|roll [FROM TO STEP]" gives sweep travel rack grid roll
 * (the upper-case placeholders are left to the fuzzer). */
static void usage_words(const char *u)
{
	char w[64];
	size_t n = 0;

	for (const char *p = u;; p++) {
		int c = (unsigned char)*p;
		if (c && (isalnum(c) || c == '-' || c == '+' || c == '.' || c == '_') && n < sizeof w - 1) {
			w[n++] = (char)c;
			continue;
		}
		w[n] = '\0';
		if (n > 0 && (islower((unsigned char)w[0]) || (w[0] == '-' && islower((unsigned char)w[1])) ||
		              strcmp(w, "+-") == 0))
			word(w);
		n = 0;
		if (!c)
			break;
	}
}

static void commands(void)
{
	size_t n;
	const struct cmd *t = cmd_table(&n);

	for (size_t i = 0; i < n; i++) {
		word(t[i].name);
		word(t[i].alias);
		usage_words(t[i].usage);
		for (const char *const *w = t[i].words; w && *w; w++)
			word(*w);
	}
}

static void settings(void)
{
	for (size_t i = 0, n = param_count(); i < n; i++) {
		const struct param *p = param_get(i);
		word(p->name);
		for (const struct choice *c = p->words; c && c->name; c++)
			word(c->name);
	}
}

static void points(void)
{
	for (int i = 0; i < PT_COUNT; i++) {
		char c[16];
		word(geom_point_name(i));
		for (int a = 0; a < 3; a++) {
			snprintf(c, sizeof c, "%s.%c", geom_point_name(i), "xyz"[a]);
			word(c);
		}
	}
}

static void quantities(void)
{
	for (int i = 0; i < MT_COUNT; i++) {
		word(metric_info(i)->name);
		word(metric_info(i)->column);
	}
	for (int i = 0; i < CH_COUNT; i++) {
		word(charac_info(i)->name);
		word(charac_info(i)->column);
	}
}

static void kinds_and_presets(void)
{
	size_t n;
	const struct preset *p = preset_table(&n);

	for (int k = 0; k < GEOM_NKINDS; k++) {
		word(kind_get((enum geom_kind)k)->name);
		for (const char *const *a = kind_get((enum geom_kind)k)->aliases; a && *a; a++)
			word(*a);
	}
	for (size_t i = 0; i < n; i++)
		word(p[i].name);
}

int main(void)
{
	commands();
	settings();
	points();
	quantities();
	kinds_and_presets();
	return ferror(stdout) ? 1 : 0;
}
