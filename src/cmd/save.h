/* save.h - replacing a file atomically (save, export).  What a design file
 * holds is serial.h's.
 *
 * The text goes to a temporary file in the target's directory, is synced,
 * and is renamed over the target, so a reader sees the old file or the
 * new one, never a mix, and a failure leaves the old file as it was.
 * Where the file system allows (Linux O_TMPFILE) the temporary file has no
 * name until it is complete.  A symlink is followed: the file it names is
 * replaced and the link kept.  Anything but a regular file (directory,
 * device, FIFO, socket) is refused, as is a file with more than one hard
 * link (replacing it would split its names) and a file the user may not
 * write (a 0444 file, even for root: cp without -f refuses it too).  Temporary files of
 * hardpoint's naming, FILE.tmp.XXXXXX, left by a killed save and older
 * than a minute are removed at the next save of FILE. */
#ifndef HP_SAVE_H
#define HP_SAVE_H

#include <stddef.h>

/* Returns 0, or -1 with a one-phrase reason in *why (static storage). */
int save_atomic(const char *path, const char *text, size_t len, const char **why);
/* The same, a new file with mode new_mode (save_atomic: 0666 less the
 * umask); a file replaced keeps its mode. */
int save_atomic_mode(const char *path, const char *text, size_t len, unsigned new_mode,
                     const char **why);

#endif
