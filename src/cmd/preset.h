/* preset.h - the presets compiled into the program (presets/NAME.hp, embedded
 * by presets/embed.sh).  Each is a command file. */
#ifndef HP_PRESET_H
#define HP_PRESET_H

#include <stddef.h>

struct preset {
	const char *name;
	const char *summary;
	const char *text;
};

const struct preset *preset_table(size_t *n);
/* Exact name or unique prefix, ignoring case; NULL if none. */
const struct preset *preset_find(const char *name);

#define PRESET_DEFAULT "peugeot405"

#endif
