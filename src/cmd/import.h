/* import.h - hard points in and out of other tools' files: the formats'
 * table, what a parser reads into, and the helpers every format shares.
 *
 * A format is one row of import_formats(): its name, a title, how it is
 * recognised from the content alone, its parser and its writer.  Each
 * parser lives in its own file (import-adams.c, import-lsa.c,
 * import-optimumk.c, import-table.c) with its name map as a table; the
 * command (cmd-import.c) reads the file through the checked reader,
 * recognises the format, runs the parser, checks and applies the result.
 *
 * Parsers report one error through session_err with s->loc at the bad
 * line and change nothing: they fill a struct imp_result, and the command
 * applies it to the design only once everything was read. */
#ifndef HP_IMPORT_H
#define HP_IMPORT_H

#include "engine.h"
#include "session.h"
#include "strbuf.h"

/* A length unit: its names in files and options, and mm per unit. */
struct imp_unit {
	const char *name;         /* "mm", "in" */
	const char *word;         /* as the tools spell it: "inch" */
	double num, den;          /* mm per unit, num / den: 254 / 10 for the
	                           * inch, so that whole inches are whole mm */
};
/* A length in unit u, in mm (v * num / den). */
double imp_mm(double v, const struct imp_unit *u);
/* Look a unit name up ("mm", "millimeter", "inch", "m", ...); NULL if
 * unknown.  Case and surrounding quotes do not matter. */
const struct imp_unit *imp_unit_find(const char *name);
/* "mm, cm, m, in, ft" for messages. */
const char *imp_unit_list(void);

/* Which wheel a file's row belongs to. */
enum imp_side { IMP_LEFT, IMP_RIGHT, IMP_SINGLE, IMP_BOTH };

/* One name of a tool for a hard point: kinds is a bit per enum geom_kind
 * (0: every kind).  pt -1: a name the format knows and reads as no point
 * (it is listed as ignored with its reason). */
struct imp_name {
	const char *name;
	int pt;
	unsigned kinds;
	int no;            /* the format's number for the point (LSA), or 0 */
};
/* A name that is not a point: the spin axis's inner point (with the wheel
 * centre it gives static camber and toe). */
#define IMP_PT_SPINDLE (-2)
#define IMP_KIND(k) (1u << (k))

/* The user's map words, NAME=POINT: a file's name for a hard point. */
#define IMP_MAP_MAX 32
struct imp_map {
	int n;
	const char *name[IMP_MAP_MAX];
	int pt[IMP_MAP_MAX];
};

/* What the command asks of a parser. */
struct imp_opts {
	const struct imp_unit *unit; /* NULL: the file's own (default mm) */
	int side;                    /* -1: the file's, else enum geom_side */
	enum geom_side cur_side;     /* the design's side, for files with both */
	enum geom_kind cur_kind;     /* the design's topology, for tables */
	const struct imp_map *map;
};

/* What a file gave.  Points are in mm, in the file's own frame. */
struct imp_result {
	const char *format;          /* the title of what was read */
	char detail[96];             /* "template _macpherson.tpl", "TYPE ..." */
	int kind;                    /* enum geom_kind, or -1: the design's */
	const struct imp_unit *unit; /* the unit the numbers were in */
	int replace;                 /* 1: the file is a whole suspension; points
	                              * it does not give are cleared */
	vec3 pt[PT_COUNT];
	unsigned has;
	long line[PT_COUNT];         /* where each point was read */
	char src[PT_COUNT][48];      /* the file's name for it */
	int frame_set;               /* 1: frame and side below are the file's */
	struct geom_frame frame;
	double centre;               /* y of the centre plane (frame_set) */
	double radius;               /* NaN: not in the file */
	double track;                /* NaN: not in the file; 0: auto */
	double camber0, toe0;        /* NaN: not in the file */
	struct strbuf ignored;       /* "name (line N), ..." */
	struct strbuf notes;         /* further lines for the report */
};

void imp_result_init(struct imp_result *r);
void imp_result_free(struct imp_result *r);
/* Add "what" to the ignored list. */
void imp_ignore(struct imp_result *r, const char *what, long line);

/* Record point pt read as name at line; -1 after an error if the point
 * was already given (it names both lines). */
int imp_set(struct session *s, struct imp_result *r, int pt, vec3 v, const char *name);

/* A format. */
struct imp_format {
	const char *name;            /* the word of `import ... format NAME` and of `export NAME` */
	const char *title;
	/* How sure the content is of this format: 0 not at all, higher wins. */
	int (*sniff)(const char *text);
	/* Read text (modified in place); 0, or -1 after one error at its line. */
	int (*parse)(struct session *s, char *text, const struct imp_opts *o, struct imp_result *r);
	/* Write the design in the format, in unit u; 0, or -1 with *why. */
	int (*write)(const struct design *d, const struct imp_unit *u, struct strbuf *b, const char **why);
	const struct imp_name *names; /* its name table, NULL-terminated */
};

/* Every format, NULL-terminated, most specific first. */
const struct imp_format *const *imp_formats(void);
extern const struct imp_format imp_adams, imp_lsa, imp_optimumk, imp_table;

/* The commands (cmd-import.c): export FORMAT FILE|- [units U] for a
 * format's word in argv[1]; and which export argv[1] asks for: a format's
 * index in imp_formats(), IMP_EXPORT_CSV, or -1 after an error. */
#define IMP_EXPORT_CSV 100
int cmd_export_format(struct session *s, int argc, char **argv);
int imp_export_kind(struct session *s, const char *word);

/* --- shared helpers (import-util.c) --- */

/* Lines of a text, cut in place; the line number goes into s->loc. */
struct imp_lines { char *p; struct session *s; };
/* The next line without its end (CR LF or LF), or NULL at the end;
 * s->loc->line counts it. */
char *imp_next_line(struct imp_lines *it);

/* The field separator of a table: tab, ';' or ',', whichever the first
 * lines that are not comments hold most of. */
char imp_separator(const char *text);
/* Cut line at sep into at most max trimmed fields (quotes removed); the
 * count (which may exceed max).  With ';', a decimal comma in a number
 * ("1,5") becomes a point. */
int imp_fields(char *line, char sep, char **f, int max);

/* Trim spaces, tabs and one pair of surrounding quotes ('x' or "x"). */
char *imp_trim(char *t);
/* Cut t at spaces and tabs into at most max words (quoted words with
 * spaces are one word); the count, or max + 1 when there were more. */
int imp_words(char *t, char **w, int max);
/* Parse a number of the file (what names it for the message) in unit u
 * into mm: finite and within +-1e6 mm.  -1 after an error. */
int imp_number(struct session *s, const char *what, const char *text, const struct imp_unit *u,
               double *mm);
/* Is t a number, whole word? */
int imp_is_number(const char *t);
/* Case-insensitive compare of names, with runs of spaces, '_' and '-'
 * equal to one space. */
int imp_same(const char *a, const char *b);
/* Find name for kind k in a table ended by a NULL name, then in the user
 * map; the row, or NULL.  *pt gets the point (-1 for a known non-point). */
const struct imp_name *imp_lookup(const struct imp_name *t, const char *name, enum geom_kind k);
int imp_map_point(const struct imp_map *m, const char *name);

/* The tools' frames.  Vehicle coordinates: f forward, l left, u up, from
 * the centre plane.  A tool's x is xs * f and its y ys * l. */
struct imp_tool_frame { int xs, ys; };
extern const struct imp_tool_frame IMP_FRAME_ADAMS;    /* x rearward, y right, z up */
extern const struct imp_tool_frame IMP_FRAME_OPTIMUMK; /* x forward, y left, z up */
/* Set r's frame for a file in tool frame tf describing wheel side. */
void imp_set_frame(struct imp_result *r, const struct imp_tool_frame *tf, enum geom_side side);
/* A design point in tool frame tf, for the wheel on side `as` (the
 * mirror image when the design models the other wheel).  Exact when the
 * design's frame is the tool's. */
vec3 imp_to_tool(const struct design *d, const struct imp_tool_frame *tf, enum geom_side as, vec3 p);
/* Print a length of mm in unit u so that reading it back in u gives x
 * exactly where a neighbour of x in u does. */
void imp_put_length(struct strbuf *b, double mm, const struct imp_unit *u);

/* The design's points as an export writes them: a wishbone without F
 * and G gets them on the axis through C0 parallel to D-E (G ahead of F,
 * half D-E either side), the same mechanism. */
void imp_export_geom(const struct design *d, struct geom *g);
/* Does text contain word, ignoring case? */
int imp_contains(const char *text, const char *word);

/* The wheel spin axis of the design at design (outward, unit), as the
 * solver builds it from static camber and toe. */
vec3 imp_spin_axis(const struct geom *g);
/* Static camber and toe (deg) of an outward spin axis s in r's frame. */
void imp_camber_toe(const struct imp_result *r, vec3 s, double *camber, double *toe);

#endif
