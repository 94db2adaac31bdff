/* statefile.c - the history and recovery files' places (statefile.h). */
#include "statefile.h"

#include <errno.h>
#include <limits.h>
#include <pwd.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "save.h"
#include "serial.h"
#include "strbuf.h"

static const char *home_dir(void)
{
	const char *home = getenv("HOME");
	struct passwd *pw;

	if (home && *home)
		return home;
	pw = getpwuid(getuid());
	return pw && pw->pw_dir && *pw->pw_dir ? pw->pw_dir : NULL;
}

/* mkdir -p with mode 0700; 0 if path is then a writable directory. */
static int make_dirs(char *path)
{
	struct stat st;

	for (char *p = path + 1; *p; p++) {
		if (*p != '/')
			continue;
		*p = '\0';
		if (mkdir(path, 0700) != 0 && errno != EEXIST) {
			*p = '/';
			return -1;
		}
		*p = '/';
	}
	if (mkdir(path, 0700) != 0 && errno != EEXIST)
		return -1;
	return stat(path, &st) == 0 && S_ISDIR(st.st_mode) && access(path, W_OK | X_OK) == 0 ? 0 : -1;
}

int state_file(const char *name, const char *fallback, char *buf, size_t size)
{
	const char *xdg = getenv("XDG_STATE_HOME"), *home = home_dir();
	char dir[PATH_MAX];
	int n;

	if (xdg && xdg[0] == '/')  /* the XDG spec: relative values are ignored */
		n = snprintf(dir, sizeof dir, "%s/hardpoint", xdg);
	else if (home)
		n = snprintf(dir, sizeof dir, "%s/.local/state/hardpoint", home);
	else
		return -1;
	if (n < (int)sizeof dir - 8 && make_dirs(dir) == 0)
		return snprintf(buf, size, "%s/%s", dir, name) < (int)size ? 0 : -1;
	if (!home)
		return -1;
	return snprintf(buf, size, "%s/%s", home, fallback) < (int)size ? 0 : -1;
}

int recover_path(char *buf, size_t size)
{
	const char *env = getenv("HARDPOINT_RECOVERY");

	if (env && *env)
		return snprintf(buf, size, "%s", env) < (int)size ? 0 : -1;
	return state_file("recovered.hp", ".hardpoint-recovered.hp", buf, size);
}

int recover_save(struct session *s, char *buf, size_t size)
{
	struct strbuf b;
	const char *why;
	int rc;

	if (!session_dirty(s))
		return 0;
	if (recover_path(buf, size) != 0)
		return -1;
	sb_init(&b);
	sb_add(&b, "# hardpoint design (unsaved work of a session that hung up)\n");
	design_write(&s->d, &b);
	rc = save_atomic(buf, sb_str(&b), b.n, &why);
	sb_free(&b);
	return rc == 0 ? 1 : -1;
}

void recover_hung_up(struct session *s)
{
	char path[PATH_MAX];
	int r = recover_save(s, path, sizeof path);

	if (r > 0)
		fprintf(stderr, "hardpoint: hung up; the unsaved design is in %s\n", path);
	else if (r < 0)
		fprintf(stderr, "hardpoint: hung up; could not keep the unsaved design\n");
}
