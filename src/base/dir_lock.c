/*
 * dir_lock.c — the lock of an output directory (see dir_lock.h): flock(LOCK_EX | LOCK_NB) on
 * DIR/.ttbi.lock, the holder's pid written into it.
 */
#define _DEFAULT_SOURCE /* flock */
#include "base/dir_lock.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <time.h>
#include <unistd.h>

#include "base/error.h"

/* The pid a holder wrote into the lock file; 0 if none can be read.  A holder writes it just
 * after locking, so an empty file is read again a few times (for at most about 10 ms). */
static long holder_pid(int fd)
{
    const struct timespec pause = {0, 1000000};
    for (int attempt = 0; attempt < 10; attempt++) {
        char text[32];
        ssize_t n = pread(fd, text, sizeof text - 1, 0);
        if (n > 0) {
            text[n] = '\0';
            return strtol(text, NULL, 10);
        }
        nanosleep(&pause, NULL);
    }
    return 0;
}

static ttbi_status refuse_busy(const char *dir, long pid, ttbi_error *err)
{
    char who[64];
    if (pid <= 0) snprintf(who, sizeof who, "another ttbi process (pid unknown)");
    else if (pid == (long)getpid())
        snprintf(who, sizeof who, "another simulation of this process (pid %ld)", pid);
    else snprintf(who, sizeof who, "another ttbi process (pid %ld)", pid);
    error_set(err, dir, 0, 0, "in use by %s; wait for it or choose another directory", who);
    return TTBI_ERR_BUSY;
}

/* Record this process as the holder.  Best effort: into a lock file opened read-only no pid
 * goes, the lock holds all the same and a refused process says "pid unknown". */
static void write_pid(int fd)
{
    char text[32];
    int n = snprintf(text, sizeof text, "%ld\n", (long)getpid());
    if (ftruncate(fd, 0) == 0) (void)pwrite(fd, text, (size_t)n, 0);
}

ttbi_status dir_lock_take(dir_lock *lock, const char *dir, ttbi_error *err)
{
    char path[1100];
    lock->fd = -1;
    if (snprintf(path, sizeof path, "%s/.ttbi.lock", dir) >= (int)sizeof path) {
        error_set(err, dir, 0, 0, "cannot lock the directory: the path is too long");
        return TTBI_ERR_IO;
    }
    int fd = open(path, O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0 && errno == EACCES) fd = open(path, O_RDONLY | O_CLOEXEC); /* another's file */
    if (fd < 0) {
        error_set(err, path, 0, 0, "cannot lock the directory: %s", strerror(errno));
        return TTBI_ERR_IO;
    }
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
        int cause = errno;
        long pid = cause == EWOULDBLOCK ? holder_pid(fd) : 0;
        close(fd);
        if (cause == EWOULDBLOCK) return refuse_busy(dir, pid, err);
        error_set(err, path, 0, 0, "cannot lock the directory: %s", strerror(cause));
        return TTBI_ERR_IO;
    }
    write_pid(fd);
    lock->fd = fd;
    return TTBI_OK;
}

void dir_lock_release(dir_lock *lock)
{
    if (lock->fd >= 0) close(lock->fd);
    lock->fd = -1;
}
