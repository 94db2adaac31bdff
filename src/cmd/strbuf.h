/* strbuf.h - a growable string for building output and save files. */
#ifndef HP_STRBUF_H
#define HP_STRBUF_H

#include <stdarg.h>
#include <stddef.h>

struct strbuf { char *p; size_t n, cap; };

void sb_init(struct strbuf *b);
void sb_free(struct strbuf *b);
void sb_add(struct strbuf *b, const char *s);
void sb_printf(struct strbuf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void sb_vprintf(struct strbuf *b, const char *fmt, va_list ap);
/* The shortest decimal that reads back as exactly x (%.15g..%.17g). */
void sb_num(struct strbuf *b, double x);
const char *sb_str(const struct strbuf *b);

#endif
