/* statefile.c - the state directory (statefile.h). */
#include "statefile.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <pwd.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

const char *state_home(void)
{
	const char *home = getenv("HOME");
	struct passwd *pw;

	if (home && *home)
		return home;
	pw = getpwuid(getuid());
	return pw && pw->pw_dir && *pw->pw_dir ? pw->pw_dir : NULL;
}

/* mkdir -p with mode 0700 for what it makes; 0, or -1 with errno. */
static int make_dirs(char *path)
{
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
	return mkdir(path, 0700) != 0 && errno != EEXIST ? -1 : 0;
}

int state_dir(char *buf, size_t size, const char **why)
{
	const char *xdg = getenv("XDG_STATE_HOME"), *home = state_home();
	int n;

	if (xdg && xdg[0] == '/')  /* the XDG spec: relative values are ignored */
		n = snprintf(buf, size, "%s/hardpoint", xdg);
	else if (home)
		n = snprintf(buf, size, "%s/.local/state/hardpoint", home);
	else
		return *why = "no home directory", -1;
	if (n < 0 || (size_t)n >= size)
		return *why = "its name is too long", -1;
	if (make_dirs(buf) != 0)
		return *why = strerror(errno), -1;
	return 0;
}

int state_dir_open(const char *dir, const char **why)
{
	struct stat st;
	int fd = open(dir, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);

	if (fd < 0) {
		*why = errno == ELOOP || errno == ENOTDIR ? "not a directory (a symlink is not followed)"
		                                          : strerror(errno);
		return -1;
	}
	if (fstat(fd, &st) != 0)
		*why = strerror(errno);
	else if (st.st_uid != geteuid())
		*why = "another user owns it";
	else if (st.st_mode & (S_IWGRP | S_IWOTH))
		*why = "others may write in it";
	else if ((st.st_mode & (S_IWUSR | S_IXUSR)) != (S_IWUSR | S_IXUSR))
		*why = "it is not writable";
	else
		return fd;
	close(fd);
	return -1;
}

int state_file(const char *name, const char *fallback, char *buf, size_t size)
{
	char dir[PATH_MAX];
	const char *why, *home = state_home();
	int fd;

	if (state_dir(dir, sizeof dir, &why) == 0 && (fd = state_dir_open(dir, &why)) >= 0) {
		close(fd);
		return snprintf(buf, size, "%s/%s", dir, name) < (int)size ? 0 : -1;
	}
	if (!home)
		return -1;
	return snprintf(buf, size, "%s/%s", home, fallback) < (int)size ? 0 : -1;
}
