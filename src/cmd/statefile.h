/* statefile.h - where hardpoint keeps files between sessions: the
 * command history and the work hung-up sessions left (recover.h).
 *
 * The state directory is $XDG_STATE_HOME/hardpoint (XDG_STATE_HOME
 * defaults to ~/.local/state), created mode 0700.  It is used only when
 * it is safe: a directory, not a symlink, owned by the user and writable
 * by no one else; another user who could write in it could plant a
 * symlink where hardpoint writes, or read the designs. */
#ifndef HP_STATEFILE_H
#define HP_STATEFILE_H

#include <stddef.h>

/* The state directory in buf: 0; -1 if there is none (no home) or it
 * cannot be made, with *why. */
int state_dir(char *buf, size_t size, const char **why);
/* dir opened (O_DIRECTORY | O_NOFOLLOW) and checked safe, as above: the
 * descriptor, or -1 with *why (static text). */
int state_dir_open(const char *dir, const char **why);
/* The user's home directory, or NULL. */
const char *state_home(void);
/* state_dir()/NAME when the state directory is safe, else ~/FALLBACK:
 * 0, or -1 if there is nowhere to put it. */
int state_file(const char *name, const char *fallback, char *buf, size_t size);

#endif
