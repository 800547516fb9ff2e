/*
 * run_dir.h — temporary run directories for the tests.
 */
#ifndef TTBI_RUN_DIR_H
#define TTBI_RUN_DIR_H

/* Remove the files a run writes into dir (its lock file too), then dir itself. */
void run_dir_remove(const char *dir);

#endif
