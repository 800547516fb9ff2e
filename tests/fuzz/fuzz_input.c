/*
 * fuzz_input.c — the fuzz input as a file or a string (fuzz_input.h).
 */
#include "fuzz_input.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

const char *fuzz_input_file(const uint8_t *data, size_t size, const char *suffix)
{
    static char path[128]; /* one per process: the fuzzer runs one input at a time */
    const char *dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    snprintf(path, sizeof path, "%s/ttbi_fuzz_%ld%s", dir, (long)getpid(), suffix);
    FILE *f = fopen(path, "wb");
    if (f == NULL) return NULL;
    size_t written = fwrite(data, 1, size, f);
    if (fclose(f) != 0 || written != size) return NULL;
    return path;
}

char *fuzz_input_string(const uint8_t *data, size_t size)
{
    char *s = malloc(size + 1);
    if (s == NULL) return NULL;
    memcpy(s, data, size);
    s[size] = '\0';
    return s;
}
