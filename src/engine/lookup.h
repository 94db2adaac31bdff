/* lookup.h - find a typed word among names: the one lookup every table uses.
 *
 * Commands, sub-choices, keywords, settings and presets are all found the
 * same way (DESIGN.md section 2): an exact name first, then an exact
 * alias, then a unique prefix of a name; case does not matter.  The
 * caller offers its candidates one at a time, so any table shape works:
 *
 *     struct lookup l;
 *     lookup_init(&l, word);
 *     for (i = 0; i < n; i++)
 *             lookup_name(&l, t[i].name, (int)i);
 *     id = lookup_result(&l);
 *
 * Several names may share one id (aliases as rows of their own): a prefix
 * of two names with the same id is not ambiguous.  Plain data, no output:
 * the command layer words the messages (cmd.h: choice_error). */
#ifndef HP_LOOKUP_H
#define HP_LOOKUP_H

#include <stddef.h>

enum { LOOKUP_NONE = -1, LOOKUP_AMBIGUOUS = -2 };

#define LOOKUP_MAX_IDS 64
#define LOOKUP_MAX_NAMES 256

struct lookup {
	const char *word;
	size_t len;
	int exact, alias;         /* id of an exact name / alias match, or -1 */
	int ids[LOOKUP_MAX_IDS];  /* distinct ids matched as a prefix */
	int nids;
	char could[512];          /* "a, b, c": the names matched as a prefix */
	const char *names[LOOKUP_MAX_NAMES]; /* every name and alias offered, for lookup_suggest */
	int nnames;
};

void lookup_init(struct lookup *l, const char *word);
/* A name: matches exactly or by prefix. */
void lookup_name(struct lookup *l, const char *name, int id);
/* An alias: matches exactly only (and after every exact name). */
void lookup_alias(struct lookup *l, const char *alias, int id);
/* The id found, LOOKUP_NONE or LOOKUP_AMBIGUOUS (l->could then lists the
 * candidates).  An empty word matches nothing. */
int lookup_result(const struct lookup *l);

/* "Did you mean": the name or alias offered that is nearest the word,
 * by the edits (a letter changed, added, left out, or two swapped; case
 * and the separators - _ aside) that turn one into the other, if near
 * enough to be a slip: at most 1 edit for a word of up to 4 letters, 2
 * up to 8, 3 beyond.  NULL if none is.  The names must outlive l. */
const char *lookup_suggest(const struct lookup *l);
/* The edits between a and b as lookup_suggest counts them. */
size_t lookup_distance(const char *a, const char *b);

/* The common case: a NULL-terminated array of names; the id is the index. */
int lookup_names(const char *const *names, const char *word);

/* A choice among words, each meaning a value; rows with the value of an
 * earlier row are its aliases (accepted, not listed).  Ends with a NULL
 * name. */
struct choice { const char *name; int value; };

/* 0 with *value set, or LOOKUP_NONE / LOOKUP_AMBIGUOUS; l (may be NULL)
 * keeps the lookup for the message. */
int choice_lookup(const struct choice *c, const char *word, int *value, struct lookup *l);
/* The same for keywords that share their place on the line with free
 * names (file names, hard points): whole words only, never a prefix, so
 * a point S is not the keyword seed.  0 with *value set, or LOOKUP_NONE. */
int choice_exact(const struct choice *c, const char *word, int *value);
/* The first name of a value, or NULL. */
const char *choice_name(const struct choice *c, int value);
/* The names of the distinct values joined by sep ("a|b|c"), or, when last
 * is not NULL, with last before the final one ("a, b or c"). */
void choice_join(const struct choice *c, const char *sep, const char *last, char *buf, size_t size);

#endif
