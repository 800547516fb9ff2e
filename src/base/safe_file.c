/*
 * safe_file.c — the temporary-name-and-rename writer of every library file (see safe_file.h).
 * The temporary name is made unique by mkstemp, which creates the file with mode 0600; before
 * anything is written it gets the mode a plain fopen would have given, 0666 less the umask.  The
 * umask is read from /proc/self/status ("Umask:"), because umask() can only be read by setting
 * it, which would race with other threads; where that line is missing, 0644 (the usual umask
 * 022).
 */
#include "base/safe_file.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "base/error.h"

ttbi_status safe_file_open(safe_file *f, const char *dir, const char *name, ttbi_error *err)
{
    char path[sizeof f->final_path];
    int k = snprintf(path, sizeof path, "%s/%s", dir, name);
    if (k < 0 || (size_t)k >= sizeof path) {
        f->file = NULL;
        error_set(err, dir, 0, 0, "cannot write %s there: the path is too long", name);
        return TTBI_ERR_IO;
    }
    return safe_file_open_path(f, path, err);
}

/* The mode fopen gives a new file: 0666 less the umask (see the top of the file). */
static mode_t new_file_mode(void)
{
    mode_t mask = 022;
    char line[128];
    FILE *status = fopen("/proc/self/status", "r");
    while (status != NULL && fgets(line, sizeof line, status) != NULL)
        if (!strncmp(line, "Umask:", 6)) {
            mask = (mode_t)strtoul(line + 6, NULL, 8);
            break;
        }
    if (status != NULL) fclose(status);
    return 0666 & ~mask;
}

/* The temporary file f->tmp_path (a mkstemp template) created and opened as f->file; 0, or the
 * errno of the failure (nothing is left then). */
static int create_temporary(safe_file *f)
{
    int fd = mkstemp(f->tmp_path);
    if (fd < 0) return errno;
    if (fchmod(fd, new_file_mode()) != 0 || (f->file = fdopen(fd, "w")) == NULL) {
        int cause = errno;
        close(fd);
        remove(f->tmp_path);
        return cause;
    }
    return 0;
}

ttbi_status safe_file_open_path(safe_file *f, const char *path, ttbi_error *err)
{
    f->file = NULL;
    const char *slash = strrchr(path, '/');
    int dir_len = slash ? (int)(slash - path) + 1 : 0;
    int k = snprintf(f->final_path, sizeof f->final_path, "%s", path);
    int t = snprintf(f->tmp_path, sizeof f->tmp_path, "%.*s.%s.XXXXXX", dir_len, path,
                     path + dir_len);
    if (k < 0 || t < 0 || (size_t)k >= sizeof f->final_path || (size_t)t >= sizeof f->tmp_path) {
        error_set(err, path, 0, 0, "cannot write: the path is too long");
        return TTBI_ERR_IO;
    }
    int cause = create_temporary(f);
    if (cause != 0) {
        error_set(err, f->final_path, 0, 0, "cannot write: %s", strerror(cause));
        return TTBI_ERR_IO;
    }
    setvbuf(f->file, NULL, _IOFBF, 1 << 16);
    return TTBI_OK;
}

/* Flush and close; 0 or the errno of the first failure (a failed write is retried by the flush,
 * which fails again with the cause: ENOSPC, EFBIG, EIO). */
static int flush_close(safe_file *f)
{
    int cause = fflush(f->file) != 0 || ferror(f->file) ? (errno ? errno : EIO) : 0;
    if (fclose(f->file) != 0 && cause == 0) cause = errno;
    f->file = NULL;
    return cause;
}

ttbi_status safe_file_commit(safe_file *f, ttbi_error *err)
{
    errno = 0;
    int cause = flush_close(f);
    if (cause == 0 && rename(f->tmp_path, f->final_path) == 0) return TTBI_OK;
    if (cause == 0) cause = errno;
    error_set(err, f->final_path, 0, 0, "cannot write: %s (nothing is left under that name)",
              strerror(cause));
    remove(f->tmp_path);
    return TTBI_ERR_IO;
}

void safe_file_abandon(safe_file *f, ttbi_error *err)
{
    errno = 0;
    int cause = flush_close(f);
    error_set(err, f->final_path, 0, 0, "cannot write: %s (nothing is left under that name)",
              strerror(cause ? cause : EIO));
    remove(f->tmp_path);
}

void safe_file_discard(safe_file *f)
{
    if (f->file == NULL) return;
    fclose(f->file);
    f->file = NULL;
    remove(f->tmp_path);
}
