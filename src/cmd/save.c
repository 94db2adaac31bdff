/* save.c - atomic file replacement (save.h); what is written is serial.c's. */
#include "save.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "engine.h"

#define STALE_SECONDS 60
#define TMP_TAG ".tmp."   /* FILE.tmp.XXXXXX */
#define TMP_RANDOM 6

static char reason[256];

static const char *because(const char *fmt, const char *arg)
{
	snprintf(reason, sizeof reason, fmt, arg);
	return reason;
}

/* The directory part of path ("." if none) and the name part. */
static char *dir_of(const char *path)
{
	const char *slash = strrchr(path, '/');
	char *d;

	if (!slash)
		return xstrdup(".");
	if (slash == path)
		return xstrdup("/");
	d = xmalloc((size_t)(slash - path) + 1);
	memcpy(d, path, (size_t)(slash - path));
	d[slash - path] = '\0';
	return d;
}

static const char *name_of(const char *path)
{
	const char *slash = strrchr(path, '/');
	return slash ? slash + 1 : path;
}

/* Follow symlinks in the last component: the file a save really replaces.
 * NULL with errno (ELOOP after 40 links). */
static char *resolve(const char *path)
{
	char *cur = xstrdup(path);

	for (int i = 0; i < 40; i++) {
		struct stat st;
		char link[PATH_MAX], *next, *dir;
		ssize_t n;

		if (lstat(cur, &st) < 0 || !S_ISLNK(st.st_mode))
			return cur;
		if ((n = readlink(cur, link, sizeof link - 1)) < 0) {
			free(cur);
			return NULL;
		}
		link[n] = '\0';
		dir = dir_of(cur);
		next = xmalloc(strlen(dir) + (size_t)n + 2);
		if (link[0] == '/' || !strrchr(cur, '/'))
			strcpy(next, link);
		else
			sprintf(next, "%s/%s", dir, link);
		free(dir);
		free(cur);
		cur = next;
	}
	free(cur);
	errno = ELOOP;
	return NULL;
}

/* The stem of the temporary names: the file's name, cut so that stem +
 * ".tmp.XXXXXX" stays a legal name (NAME_MAX bytes). */
static size_t stem_len(const char *name)
{
	size_t n = strlen(name), room = NAME_MAX - strlen(TMP_TAG) - TMP_RANDOM;
	return n < room ? n : room;
}

static int is_our_temp(const char *entry, const char *name)
{
	size_t k = stem_len(name), t = strlen(TMP_TAG);

	if (strncmp(entry, name, k) != 0 || strncmp(entry + k, TMP_TAG, t) != 0 ||
	    strlen(entry + k + t) != TMP_RANDOM)
		return 0;
	for (const char *p = entry + k + t; *p; p++)
		if (!((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9')))
			return 0;
	return 1;
}

/* Remove stale temporary files of ours beside the target. */
static void clean_stale(const char *dir, const char *name)
{
	DIR *d = opendir(dir);
	struct dirent *e;
	time_t now = time(NULL);

	if (!d)
		return;
	while ((e = readdir(d)) != NULL) {
		struct stat st;
		if (!is_our_temp(e->d_name, name) || fstatat(dirfd(d), e->d_name, &st, AT_SYMLINK_NOFOLLOW) < 0)
			continue;
		if (S_ISREG(st.st_mode) && st.st_uid == geteuid() && now - st.st_mtime > STALE_SECONDS)
			unlinkat(dirfd(d), e->d_name, 0);
	}
	closedir(d);
}

/* May this target be replaced?  NULL if so, else why not. */
static const char *refusal(const char *target, const char *shown)
{
	struct stat st;
	size_t n = strlen(target);

	if (n == 0)
		return "the file name is empty";
	if (target[n - 1] == '/')
		return "the name ends in '/', which names a directory";
	if (stat(target, &st) < 0)
		return errno == ENOENT ? NULL : strerror(errno);
	if (S_ISDIR(st.st_mode))
		return "it is a directory";
	if (!S_ISREG(st.st_mode))
		return "not a regular file (a device, FIFO or socket): not replaced";
	if (st.st_nlink > 1)
		return because("'%.100s' has other hard links; replacing it would split them (save to a name of its own)", shown);
	if (!(st.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) || access(target, W_OK) != 0)
		return "it is read-only to you (make it writable to replace it)";
	return NULL;
}

static int write_all(int fd, const char *text, size_t len)
{
	while (len > 0) {
		ssize_t k = write(fd, text, len);
		if (k < 0 && errno == EINTR)
			continue;
		if (k <= 0)
			return -1;
		text += k;
		len -= (size_t)k;
	}
	return 0;
}

static void sync_dir(const char *dir)
{
	int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
	if (fd >= 0) {
		fsync(fd);
		close(fd);
	}
}

/* The mode of the file replaced, else fresh. */
static mode_t new_mode(const char *target, mode_t fresh)
{
	struct stat st;

	return stat(target, &st) == 0 ? (st.st_mode & 07777) : fresh;
}

/* dir/stem.tmp.XXXXXX with fresh random letters in the X's. */
static void temp_name(char *buf, size_t size, const char *dir, const char *name)
{
	static const char set[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
	static unsigned long state;
	struct timespec ts;
	int w;

	clock_gettime(CLOCK_REALTIME, &ts);
	state = state * 6364136223846793005UL + (unsigned long)ts.tv_nsec + (unsigned long)getpid();
	w = snprintf(buf, size, "%s/%.*s" TMP_TAG, dir, (int)stem_len(name), name);
	for (int i = 0; i < TMP_RANDOM && (size_t)w + (size_t)i + 1 < size; i++)
		buf[w + i] = set[(state >> (6 * i + 7)) % (sizeof set - 1)];
	buf[(size_t)w + TMP_RANDOM < size ? (size_t)w + TMP_RANDOM : size - 1] = '\0';
}

/* Write the content into fd and give it a temporary name in tmp: an
 * unnamed O_TMPFILE is linked in, a named one (named) already has it.
 * Returns 0 or an errno. */
static int fill(int fd, int named, const char *text, size_t len, char *tmp, size_t size,
                const char *dir, const char *name)
{
	char proc[64];

	if (write_all(fd, text, len) < 0 || fsync(fd) < 0)
		return errno ? errno : EIO;
	if (named)
		return 0;
	snprintf(proc, sizeof proc, "/proc/self/fd/%d", fd);
	for (int tries = 0; tries < 100; tries++) {
		temp_name(tmp, size, dir, name);
		if (linkat(AT_FDCWD, proc, AT_FDCWD, tmp, AT_SYMLINK_FOLLOW) == 0)
			return 0;
		*tmp = '\0';  /* not ours: never unlink it */
		if (errno != EEXIST)
			return errno;
	}
	return EEXIST;
}

/* Open the temporary file: unnamed if the file system can, else named
 * (the name in tmp, *named set).  -1 with errno. */
static int open_temp(const char *dir, const char *name, mode_t mode, char *tmp, size_t size, int *named)
{
	int fd;

	*named = 0;
#ifdef O_TMPFILE
	fd = open(dir, O_TMPFILE | O_WRONLY | O_CLOEXEC, mode);
	if (fd >= 0 && access("/proc/self/fd", X_OK) == 0)
		return fd;
	if (fd >= 0)
		close(fd);
#endif
	*named = 1;
	for (int tries = 0; tries < 100; tries++) {
		temp_name(tmp, size, dir, name);
		fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
		if (fd >= 0)
			return fd;
		*tmp = '\0';
		if (errno != EEXIST)
			return -1;
	}
	return -1;
}

int save_atomic(const char *path, const char *text, size_t len, const char **why)
{
	mode_t um = umask(0);

	umask(um);
	return save_atomic_mode(path, text, len, 0666 & ~um, why);
}

int save_atomic_mode(const char *path, const char *text, size_t len, unsigned fresh, const char **why)
{
	char *target = resolve(path), *dir, tmp[PATH_MAX + NAME_MAX + 2] = "";
	const char *name, *no;
	int fd, named, err = 0;
	mode_t mode;

	if (!target) {
		*why = strerror(errno);
		return -1;
	}
	if ((no = refusal(target, path)) != NULL) {
		*why = no;
		free(target);
		return -1;
	}
	dir = dir_of(target);
	name = name_of(target);
	clean_stale(dir, name);
	mode = new_mode(target, (mode_t)fresh);
	if ((fd = open_temp(dir, name, mode, tmp, sizeof tmp, &named)) < 0) {
		err = errno;
	} else {
		fchmod(fd, mode); /* the umask narrowed it at open */
		err = fill(fd, named, text, len, tmp, sizeof tmp, dir, name);
		if (close(fd) < 0 && !err)
			err = errno;
		if (!err && rename(tmp, target) < 0)
			err = errno;
		if (err && *tmp)
			unlink(tmp);
	}
	if (!err)
		sync_dir(dir);
	else
		*why = strerror(err);
	free(dir);
	free(target);
	return err ? -1 : 0;
}
