/* recover.c - recovery files of hung-up sessions (recover.h). */
#include "recover.h"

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

#include "serial.h"
#include "statefile.h"

#define PREFIX "recovered-"
#define HOME_PREFIX ".hardpoint-recovered-" /* in the home directory */

/* Where recovery files go: the directory, open and checked (fd), its
 * name and the prefix of its files; when the state directory was there
 * but not safe, which and why (the home directory is used instead). */
struct place {
	int fd;
	char dir[PATH_MAX];
	const char *prefix;
	char skipped[PATH_MAX];
	const char *skipped_why;
};

/* p->fd, or -1 with *why. */
static int place(struct place *p, const char **why)
{
	const char *env = getenv("HARDPOINT_RECOVERY"), *home;

	p->prefix = PREFIX;
	p->skipped[0] = '\0';
	p->skipped_why = NULL;
	if (env && *env) {
		if (snprintf(p->dir, sizeof p->dir, "%s", env) >= (int)sizeof p->dir)
			return *why = "its name is too long", p->fd = -1;
		mkdir(p->dir, 0700);
		return p->fd = state_dir_open(p->dir, why);
	}
	if (state_dir(p->dir, sizeof p->dir, why) == 0) {
		if ((p->fd = state_dir_open(p->dir, why)) >= 0)
			return p->fd;
		snprintf(p->skipped, sizeof p->skipped, "%s", p->dir);
		p->skipped_why = *why;
	}
	if (!(home = state_home()) || snprintf(p->dir, sizeof p->dir, "%s", home) >= (int)sizeof p->dir)
		return p->fd = -1; /* *why: the state directory's */
	p->prefix = HOME_PREFIX;
	return p->fd = state_dir_open(p->dir, why);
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

/* Write text to a new file named name in dfd: under name.tmp first (a
 * new file, no symlink followed), then linked to name, which must not
 * exist.  0, -1 with errno (EEXIST: name is taken). */
static int write_new(int dfd, const char *name, const char *text, size_t len)
{
	char tmp[NAME_MAX + 1];
	int fd, err = 0;

	if (snprintf(tmp, sizeof tmp, "%s.tmp", name) >= (int)sizeof tmp)
		return errno = ENAMETOOLONG, -1;
	fd = openat(dfd, tmp, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
	if (fd < 0)
		return -1;
	if (write_all(fd, text, len) != 0 || fsync(fd) != 0)
		err = errno ? errno : EIO;
	if (close(fd) != 0 && !err)
		err = errno;
	if (!err && linkat(dfd, tmp, dfd, name, 0) != 0)
		err = errno;
	unlinkat(dfd, tmp, 0);
	if (err)
		return errno = err, -1;
	fsync(dfd);
	return 0;
}

/* A name of its own for this session's file: PREFIX DATE-TIME-PID[-K].hp. */
static int save_text(int dfd, const char *prefix, const char *text, size_t len, char *name, size_t size)
{
	char stamp[32];
	time_t now = time(NULL);
	struct tm tm;

	strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", localtime_r(&now, &tm));
	for (int k = 0; k < 100; k++) {
		if (k == 0)
			snprintf(name, size, "%s%s-%ld.hp", prefix, stamp, (long)getpid());
		else
			snprintf(name, size, "%s%s-%ld-%d.hp", prefix, stamp, (long)getpid(), k);
		if (write_new(dfd, name, text, len) == 0)
			return 0;
		if (errno != EEXIST)
			return -1;
	}
	return -1;
}

int recover_save(struct session *s, char *buf, size_t size, const char **why)
{
	char name[NAME_MAX + 1];
	struct place p;
	struct strbuf b;
	int rc;

	if (!session_dirty(s))
		return 0;
	if (place(&p, why) < 0)
		return -1;
	sb_init(&b);
	sb_add(&b, "# hardpoint design (unsaved work of a session that hung up)\n");
	design_write(&s->d, &b);
	rc = save_text(p.fd, p.prefix, sb_str(&b), b.n, name, sizeof name);
	if (rc != 0)
		*why = strerror(errno);
	sb_free(&b);
	close(p.fd);
	snprintf(buf, size, "%s/%s", p.dir, name);
	return rc == 0 ? 1 : -1;
}

void recover_hung_up(struct session *s, int sig)
{
	char path[PATH_MAX + NAME_MAX + 2];
	const char *why = "";
	int r = recover_save(s, path, sizeof path, &why);

	s->hung_up = sig;
	if (r > 0)
		fprintf(stderr, "hardpoint: hung up; the unsaved design is in %s\n", path);
	else if (r < 0)
		fprintf(stderr, "hardpoint: hung up; could not keep the unsaved design: %s\n", why);
}

/* One of ours: PREFIX...hp, a regular file of this user. */
static int is_recovery(int dfd, const char *name, const char *prefix, time_t *mtime)
{
	size_t n = strlen(name), k = strlen(prefix);
	struct stat st;

	if (n <= k + 3 || strncmp(name, prefix, k) != 0 || strcmp(name + n - 3, ".hp") != 0)
		return 0;
	if (fstatat(dfd, name, &st, AT_SYMLINK_NOFOLLOW) != 0 || !S_ISREG(st.st_mode) || st.st_uid != geteuid())
		return 0;
	*mtime = st.st_mtime;
	return 1;
}

int recover_notice(struct strbuf *b)
{
	char newest[NAME_MAX + 1] = "";
	const char *why = "";
	time_t latest = 0, t;
	struct dirent *e;
	struct place p;
	int n = 0;
	DIR *d;

	place(&p, &why);
	if (p.skipped_why)
		sb_printf(b, "the state directory %s is not used: %s%s", p.skipped, p.skipped_why,
		          p.fd >= 0 ? "; " : "");
	if (p.fd < 0) {
		if (!p.skipped_why && p.dir[0])
			sb_printf(b, "the recovery directory %s is not used: %s", p.dir, why);
		return 0;
	}
	if (!(d = fdopendir(p.fd))) {
		close(p.fd);
		return 0;
	}
	while ((e = readdir(d)) != NULL)
		if (is_recovery(dirfd(d), e->d_name, p.prefix, &t) && (n++ == 0 || t >= latest)) {
			latest = t;
			snprintf(newest, sizeof newest, "%s", e->d_name);
		}
	closedir(d);
	if (n == 1)
		sb_printf(b, "1 session that hung up left its unsaved design in %s/%s ('load %s/%s' to get it "
		          "back; remove the file when done)", p.dir, newest, p.dir, newest);
	else if (n > 1)
		sb_printf(b, "%d sessions that hung up left their unsaved designs in %s (the newest: %s; "
		          "'load FILE' to get one back; remove each when done)", n, p.dir, newest);
	else if (b->n >= 2 && strcmp(b->p + b->n - 2, "; ") == 0)
		b->p[b->n -= 2] = '\0';
	return n;
}
