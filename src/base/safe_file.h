/*
 * safe_file.h — writing a file so that it is never seen half-written (internal): it is written
 * under a temporary name of its own in the same directory (DIR/.NAME.XXXXXX, unique: two writers
 * of one name, in two processes or two threads, never share a temporary file) and renamed to
 * DIR/NAME when complete (rename is atomic within a directory: the last writer to finish wins,
 * and DIR/NAME is always one writer's complete file); on any failure the temporary file is
 * removed and DIR/NAME is left as it was.  The final file gets the permissions fopen would give
 * it (0666 less the umask).  Every file the library writes goes through here.
 */
#ifndef TTBI_SAFE_FILE_H
#define TTBI_SAFE_FILE_H

#include <stdio.h>

#include "ttbi.h"

typedef struct {
    FILE *file;
    char tmp_path[1100], final_path[1100];
} safe_file;

/* Open DIR/NAME for writing under its temporary name. */
ttbi_status safe_file_open(safe_file *f, const char *dir, const char *name, ttbi_error *err);
/* The same for a whole path DIR/NAME. */
ttbi_status safe_file_open_path(safe_file *f, const char *path, ttbi_error *err);
/* Flush, close and rename to the final name; on failure (a write that failed earlier included)
 * remove the temporary file and say why in err. */
ttbi_status safe_file_commit(safe_file *f, ttbi_error *err);
/* Close and remove the temporary file (nothing to report: the run failed for another reason). */
void safe_file_discard(safe_file *f);
/* Close and remove the temporary file of a file whose writing failed: err names it and the
 * cause. */
void safe_file_abandon(safe_file *f, ttbi_error *err);

#endif
