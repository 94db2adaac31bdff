/* preset.c - lookup in the compiled-in preset table. */
#include "preset.h"

#include <string.h>
#include <strings.h>

const struct preset *preset_find(const char *name)
{
	size_t n, len = strlen(name), k = 0;
	const struct preset *t = preset_table(&n), *hit = NULL;

	for (size_t i = 0; i < n; i++)
		if (strcasecmp(t[i].name, name) == 0)
			return &t[i];
	for (size_t i = 0; i < n && len; i++)
		if (strncasecmp(t[i].name, name, len) == 0) {
			hit = &t[i];
			k++;
		}
	return k == 1 ? hit : NULL;
}
