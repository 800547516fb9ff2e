/*
 * cli_run.h — running the CLI from a test as a script would: the exit status, stderr captured.
 */
#ifndef TTBI_CLI_RUN_H
#define TTBI_CLI_RUN_H

#include <stddef.h>

/* The CLI under test: $TTBI_CLI (make asan and make valgrind set it), else ./build/ttbi. */
const char *cli_binary(void);
/* Run `CLI ARGS` (stdout discarded), stderr into err (size n, NUL-terminated); the exit
 * status, or 128 + the signal that ended it, or -1. */
int cli_run(const char *args, char *err, size_t n);
/* The same, stdout and stderr both into out. */
int cli_run_output(const char *args, char *out, size_t n);
/* `mpirun -np n_ranks CLI ARGS` (oversubscribed, shared memory), stdout and stderr into out. */
int cli_run_mpi(int n_ranks, const char *args, char *out, size_t n);
/* The whole of a text file into buf (size n, NUL-terminated); 0, or -1 if it cannot be read. */
int cli_read_file(const char *path, char *buf, size_t n);
/* Does DIR/NAME exist? */
int cli_file_exists(const char *dir, const char *name);
/* Is a temporary file of DIR/NAME there (DIR/.NAME.XXXXXX, the library's unique temporary names:
 * a file being written, or one left behind)?  1 and its path into path (size n, may be NULL when
 * n is 0), or 0. */
int cli_temp_file(const char *dir, const char *name, char *path, size_t n);

#endif
