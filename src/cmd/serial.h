/* serial.h - the design file format: a design as the commands that
 * rebuild it.
 *
 * design_write is the one serialization: save, diff and the dirty check
 * all use it, so save -> load -> save is byte-identical by construction.
 * Plain text into a strbuf: no session, no files (save.c writes them). */
#ifndef HP_SERIAL_H
#define HP_SERIAL_H

#include "engine.h"
#include "strbuf.h"

void design_write(const struct design *d, struct strbuf *b);

/* One line of it, without the newline: as the desired and constrain
 * commands list them. */
void design_write_desired(int k, const struct desired *w, struct strbuf *b);
void design_write_constraint(const struct constraint *c, struct strbuf *b);
/* One operand of a constraint as typed: a number, a static, a metric, POINT.c. */
void design_write_operand(const struct operand *o, struct strbuf *b);
void design_write_case(const struct load_case *c, struct strbuf *b);

#endif
