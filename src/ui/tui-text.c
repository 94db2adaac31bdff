/* tui-text.c - text wrapped to a width: the rows of the pager and of the
 * view's long messages.  Pure string code: no curses, no state. */
#include <string.h>

#include "tui-int.h"

/* Row by row: each line of text in pieces of at most w columns. */
static const char *next_row(const char *p, int w, int *len)
{
	int n = (int)strcspn(p, "\n");
	*len = n < w ? n : w;
	p += *len;
	if (*p == '\n' && *len == n)
		p++;
	return p;
}

int tui_text_rows(const char *text, int w)
{
	int rows = 0, len;
	if (w < 1)
		w = 1;
	for (const char *p = text; *p; rows++)
		p = next_row(p, w, &len);
	return rows;
}

const char *tui_text_row(const char *text, int w, int r, int *len)
{
	const char *p = text;
	if (w < 1)
		w = 1;
	*len = 0;
	for (int i = 0; *p; i++) {
		const char *q = next_row(p, w, len);
		if (i == r)
			return p;
		p = q;
	}
	return NULL;
}

