/*
 * scratch_dir.h — one temporary directory per test program, as cmocka group fixtures:
 * cmocka_run_group_tests_name(name, tests, scratch_dir_create, scratch_dir_remove), and
 * scratch_dir() for its path (/tmp/ttbi_test_XXXXXX) in the tests.
 */
#ifndef TTBI_SCRATCH_DIR_H
#define TTBI_SCRATCH_DIR_H

#include <stddef.h>

int scratch_dir_create(void **state);
int scratch_dir_remove(void **state);
const char *scratch_dir(void);
/* scratch_dir()/name into out (size bytes). */
void scratch_path(char *out, size_t size, const char *name);

#endif
