/*
 * dir_lock.h — one writer per output directory (internal; README "Commands", the exit status):
 * an advisory lock on DIR/.ttbi.lock (flock, exclusive, never waiting) held while a run, a sweep
 * or a calibration writes into DIR.  The holder writes its pid into the file so that a refused
 * process can name it.
 *
 * A process that ends in any way (even SIGKILL) releases its lock with its last descriptor, so a
 * lock file left behind is no obstacle: only a living holder refuses.  Releasing does not remove
 * the lock file (unlinking it would race with a process opening it to lock).  flock locks belong to
 * the open file: a second dir_lock_take on the same directory fails also inside one process —
 * two simulations in two threads into one directory are refused just like two processes.  Forked
 * children share the parent's lock (harmless: they end before it, or keep DIR locked while they
 * still write into it).
 */
#ifndef TTBI_DIR_LOCK_H
#define TTBI_DIR_LOCK_H

#include "ttbi.h"

typedef struct {
    int fd; /* the open lock file, −1 when no lock is held */
} dir_lock;

/* Lock dir (an existing directory) for this writer.  TTBI_ERR_BUSY when another holds it
 * ("DIR: in use by another ttbi process (pid N); ..."), TTBI_ERR_IO when the lock file cannot be
 * opened; lock->fd is −1 on failure. */
ttbi_status dir_lock_take(dir_lock *lock, const char *dir, ttbi_error *err);
/* Release the lock (one not held, fd −1, is harmless); lock->fd becomes −1. */
void dir_lock_release(dir_lock *lock);

#endif
