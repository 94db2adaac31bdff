/* xalloc.h - allocation that aborts on out-of-memory (a programming-error
 * class failure, DESIGN.md section 3), and a bounded string copy. */
#ifndef HP_XALLOC_H
#define HP_XALLOC_H

#include <stddef.h>

void *xmalloc(size_t n);
void *xcalloc(size_t n, size_t size);
void *xrealloc(void *p, size_t n);
char *xstrdup(const char *s);

#endif
