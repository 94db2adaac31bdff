/* textfile.h - read a whole text file, bounded: regular files only, at
 * most a given size, no NUL bytes.  For the data files commands read
 * whole (CSV to append to, hard points to import); command files are read
 * line by line by script.c. */
#ifndef HP_TEXTFILE_H
#define HP_TEXTFILE_H

#include <stddef.h>

#define TEXTFILE_MAX (64u << 20) /* bytes */

/* The text of path (NUL-terminated; *len bytes), to free(); or NULL with
 * *why a static reason, and *missing set when the file does not exist. */
char *textfile_read(const char *path, size_t *len, int *missing, const char **why);

#endif
