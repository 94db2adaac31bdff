/* design-name.h - naming the designs that commands set side by side
 * (compare, plot ... with): the live design by its file or the preset it
 * was loaded as, and designs built from a preset or a file. */
#ifndef HP_DESIGN_NAME_H
#define HP_DESIGN_NAME_H

#include <stddef.h>

#include "preset.h"
#include "session.h"

/* Run preset p's text (or the file path, p NULL) into a fresh design in a
 * child session of s.  0, or -1 after the script reported why. */
int design_build(struct session *s, const struct preset *p, const char *path,
                 struct design *out);

/* A file's name without its directories: what a title or legend shows. */
const char *design_file_base(const char *path);

/* The design as loaded: its file's base name, the preset it equals, or
 * "design"; with " (modified)" after it when modified is set and the
 * live design differs from it. */
void design_base_name(struct session *s, int modified, char *buf, size_t size);

#endif
