/* design-name.c - naming and building the designs set side by side
 * (design-name.h). */
#include "design-name.h"

#include <stdio.h>
#include <string.h>

#include "script.h"

int design_build(struct session *s, const struct preset *p, const char *path,
                 struct design *out)
{
	struct session o;
	char name[96];
	int rc;

	session_init_child(&o, s);
	design_init(&o.d);
	o.depth++;
	if (p) {
		snprintf(name, sizeof name, "preset %s", p->name);
		o.design_file = name;
		rc = script_run_text(&o, p->text, name);
	} else {
		o.design_file = path;
		rc = script_run_file(&o, path);
	}
	*out = o.d;
	session_free(&o);
	return rc;
}

const char *design_file_base(const char *path)
{
	const char *slash = strrchr(path, '/');

	return slash && slash[1] ? slash + 1 : path;
}

void design_base_name(struct session *s, int modified, char *buf, size_t size)
{
	size_t n;
	const struct preset *p = preset_table(&n);
	struct sink quiet = s->sink;

	snprintf(buf, size, "%s", s->file ? design_file_base(s->file) : "design");
	if (!s->file) {
		s->sink = (struct sink){ 0 };
		for (size_t i = 0; i < n; i++) {
			struct design d;
			if (design_build(s, &p[i], NULL, &d) == 0 && design_equal(&d, &s->base)) {
				snprintf(buf, size, "%s", p[i].name);
				break;
			}
		}
		s->sink = quiet;
	}
	if (modified && session_dirty(s)) {
		size_t k = strlen(buf);
		snprintf(buf + k, size - k, " (modified)");
	}
}
