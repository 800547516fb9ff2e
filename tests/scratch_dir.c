/*
 * scratch_dir.c — the temporary directory of a test program and its removal (scratch_dir.h).
 */
#include "scratch_dir.h"

#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

static char path[64];

int scratch_dir_create(void **state)
{
    (void)state;
    snprintf(path, sizeof path, "/tmp/ttbi_test_XXXXXX");
    return mkdtemp(path) ? 0 : -1;
}

int scratch_dir_remove(void **state)
{
    (void)state;
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", path);
    return system(cmd) == 0 ? 0 : -1;
}

const char *scratch_dir(void)
{
    return path;
}

void scratch_path(char *out, size_t size, const char *name)
{
    snprintf(out, size, "%s/%s", scratch_dir(), name);
}
