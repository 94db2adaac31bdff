/* lookup.c - exact name, alias, then unique prefix. */
#include "lookup.h"

#include <ctype.h>
#include <string.h>
#include <strings.h>

void lookup_init(struct lookup *l, const char *word)
{
	l->word = word;
	l->len = strlen(word);
	l->exact = l->alias = -1;
	l->nids = 0;
	l->could[0] = '\0';
	l->nnames = 0;
}

static void offered(struct lookup *l, const char *name)
{
	if (name && l->nnames < LOOKUP_MAX_NAMES)
		l->names[l->nnames++] = name;
}

/* The letters of s without separators, lower case, into buf (size 64);
 * its length, or 99 if too long. */
static size_t letters(const char *s, char *buf)
{
	size_t n = 0;
	for (; *s; s++) {
		if (*s == '-' || *s == '_' || *s == ' ')
			continue;
		if (n == 63)
			return 99;
		buf[n++] = (char)tolower((unsigned char)*s);
	}
	buf[n] = '\0';
	return n;
}

/* Optimal string alignment distance: changes, insertions, deletions and
 * swaps of neighbours. */
size_t lookup_distance(const char *a0, const char *b0)
{
	char a[64], b[64];
	size_t la = letters(a0, a), lb = letters(b0, b), d[64][64];

	if (la > 63 || lb > 63)
		return 99;
	for (size_t i = 0; i <= la; i++)
		d[i][0] = i;
	for (size_t j = 0; j <= lb; j++)
		d[0][j] = j;
	for (size_t i = 1; i <= la; i++)
		for (size_t j = 1; j <= lb; j++) {
			size_t c = a[i - 1] != b[j - 1], best = d[i - 1][j - 1] + c;
			if (d[i - 1][j] + 1 < best)
				best = d[i - 1][j] + 1;
			if (d[i][j - 1] + 1 < best)
				best = d[i][j - 1] + 1;
			if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] && d[i - 2][j - 2] + 1 < best)
				best = d[i - 2][j - 2] + 1;
			d[i][j] = best;
		}
	return d[la][lb];
}

const char *lookup_suggest(const struct lookup *l)
{
	size_t n = strlen(l->word), most = n <= 4 ? 1 : n <= 8 ? 2 : 3, best = most + 1;
	const char *near = NULL;

	for (int i = 0; i < l->nnames; i++) {
		char head[64];
		size_t d = lookup_distance(l->word, l->names[i]), k = strlen(l->names[i]);
		if (n < k && n < sizeof head) { /* or a slip in the start of a longer name */
			memcpy(head, l->names[i], n);
			head[n] = '\0';
			if (lookup_distance(l->word, head) < d)
				d = lookup_distance(l->word, head);
		}
		if (d < best && d < n) {
			best = d;
			near = l->names[i];
		}
	}
	return near;
}

static int seen(const struct lookup *l, int id)
{
	for (int i = 0; i < l->nids; i++)
		if (l->ids[i] == id)
			return 1;
	return 0;
}

static void add_could(struct lookup *l, const char *name)
{
	size_t have = strlen(l->could), n = strlen(name);

	if (have + n + 3 >= sizeof l->could)
		return;
	if (have)
		memcpy(l->could + have, ", ", 2), have += 2;
	memcpy(l->could + have, name, n + 1);
}

void lookup_name(struct lookup *l, const char *name, int id)
{
	/* an exact match and a prefix both start with the word's first letter:
	 * most names are skipped without a call (this runs for every command
	 * and setting name at every command of a file) */
	offered(l, name);
	if (!l->len || !name || tolower((unsigned char)name[0]) != tolower((unsigned char)l->word[0]))
		return;
	if (l->exact < 0 && strcasecmp(name, l->word) == 0)
		l->exact = id;
	if (strncasecmp(name, l->word, l->len) != 0 || seen(l, id))
		return;
	if (l->nids < LOOKUP_MAX_IDS)
		l->ids[l->nids++] = id;
	add_could(l, name);
}

void lookup_alias(struct lookup *l, const char *alias, int id)
{
	offered(l, alias);
	if (l->len && alias && l->alias < 0 && tolower((unsigned char)alias[0]) == tolower((unsigned char)l->word[0]) &&
	    strcasecmp(alias, l->word) == 0)
		l->alias = id;
}

int lookup_result(const struct lookup *l)
{
	if (l->exact >= 0)
		return l->exact;
	if (l->alias >= 0)
		return l->alias;
	if (l->nids == 0)
		return LOOKUP_NONE;
	return l->nids == 1 ? l->ids[0] : LOOKUP_AMBIGUOUS;
}

int lookup_names(const char *const *names, const char *word)
{
	struct lookup l;

	lookup_init(&l, word);
	for (int i = 0; names[i]; i++)
		lookup_name(&l, names[i], i);
	return lookup_result(&l);
}

/* The row that first has c[i]'s value: one id per value. */
static int canonical(const struct choice *c, int i)
{
	for (int j = 0; j < i; j++)
		if (c[j].value == c[i].value)
			return j;
	return i;
}

int choice_lookup(const struct choice *c, const char *word, int *value, struct lookup *l)
{
	struct lookup mine;
	int id;

	if (!l)
		l = &mine;
	lookup_init(l, word);
	for (int i = 0; c[i].name; i++)
		lookup_name(l, c[i].name, canonical(c, i));
	if ((id = lookup_result(l)) < 0)
		return id;
	*value = c[id].value;
	return 0;
}

int choice_exact(const struct choice *c, const char *word, int *value)
{
	struct lookup l;
	int id;

	lookup_init(&l, word);
	for (int i = 0; c[i].name; i++)
		lookup_alias(&l, c[i].name, i);
	if ((id = lookup_result(&l)) < 0)
		return id;
	*value = c[id].value;
	return 0;
}

const char *choice_name(const struct choice *c, int value)
{
	for (; c->name; c++)
		if (c->value == value)
			return c->name;
	return NULL;
}

static void append(char *buf, size_t size, const char *a, const char *b)
{
	size_t have = strlen(buf), na = strlen(a), nb = strlen(b);

	if (have + na + nb + 1 > size)
		return;
	memcpy(buf + have, a, na);
	memcpy(buf + have + na, b, nb + 1);
}

void choice_join(const struct choice *c, const char *sep, const char *last, char *buf, size_t size)
{
	int n = 0, k = 0;

	if (size)
		buf[0] = '\0';
	for (int i = 0; c[i].name; i++)
		n += canonical(c, i) == i;
	for (int i = 0; c[i].name; i++) {
		if (canonical(c, i) != i)
			continue;
		append(buf, size, k == 0 ? "" : (last && k == n - 1) ? last : sep, c[i].name);
		k++;
	}
}
