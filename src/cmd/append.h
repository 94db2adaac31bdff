/* append.h - add a table's rows to a CSV file (export csv FILE append).
 *
 * text is a CSV: its header line, then rows.  A missing or empty FILE
 * gets all of it; a FILE whose first line is this header (CR LF allowed:
 * the rows then end in CR LF too) gets the rows; any other FILE is
 * refused.  The check and the write hold an exclusive lock on the file,
 * so that processes appending at once take turns and lose no row. */
#ifndef HP_APPEND_H
#define HP_APPEND_H

#include "session.h"

/* 0, or -1 after an error (the file is as it was). */
int csv_append(struct session *s, const char *path, const char *text);

#endif
