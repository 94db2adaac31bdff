/* textfile.c - bounded reading of a whole text file. */
#include "textfile.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "engine.h"

static char *fail(int fd, char *buf, const char **why, const char *reason)
{
	if (fd >= 0)
		close(fd);
	free(buf);
	*why = reason;
	return NULL;
}

char *textfile_read(const char *path, size_t *len, int *missing, const char **why)
{
	struct stat st;
	char *buf;
	size_t n = 0;
	int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);

	*missing = fd < 0 && errno == ENOENT;
	if (fd < 0)
		return fail(-1, NULL, why, strerror(errno));
	if (fstat(fd, &st) != 0)
		return fail(fd, NULL, why, strerror(errno));
	if (!S_ISREG(st.st_mode))
		return fail(fd, NULL, why, "not a regular file");
	if ((unsigned long long)st.st_size > TEXTFILE_MAX)
		return fail(fd, NULL, why, "larger than 64 MiB");
	buf = xmalloc((size_t)st.st_size + 1);
	for (;;) {
		ssize_t k = read(fd, buf + n, (size_t)st.st_size - n);
		if (k < 0 && errno == EINTR)
			continue;
		if (k < 0)
			return fail(fd, buf, why, strerror(errno));
		if (k == 0 || (n += (size_t)k) == (size_t)st.st_size)
			break;
	}
	close(fd);
	buf[n] = '\0';
	if (strlen(buf) != n)
		return fail(-1, buf, why, "a NUL byte: not a text file");
	*len = n;
	return buf;
}
