/*
 * test_fuzz_regressions.c — the fuzz targets of tests/fuzz, built with the ordinary
 * compiler, replay their seed corpus (with the corpus grown by the issue-9 runs) and every
 * regression input of tests/fuzz/regressions (each
 * crash a fuzzer found, and hand-made edge cases).  A target aborts when an invariant fails; the
 * sanitizers of make asan catch the rest.
 */
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "assert_close.h"

int fuzz_case_load_one(const uint8_t *data, size_t size);
int fuzz_set_override_one(const uint8_t *data, size_t size);
int fuzz_profile_csv_one(const uint8_t *data, size_t size);

typedef int (*fuzz_fn)(const uint8_t *data, size_t size);

/* Every regular file of dir through fn; the number of files. */
static long replay_dir(const char *dir, fuzz_fn fn)
{
    DIR *d = opendir(dir);
    if (d == NULL) fail_msg("cannot open %s", dir);
    long n = 0;
    for (struct dirent *e; (e = readdir(d)) != NULL;) {
        char path[1024];
        struct stat st;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        if (stat(path, &st) != 0 || !S_ISREG(st.st_mode)) continue;
        FILE *f = fopen(path, "rb");
        assert_non_null(f);
        uint8_t *data = malloc((size_t)st.st_size + 1);
        assert_non_null(data);
        size_t got = fread(data, 1, (size_t)st.st_size, f);
        fclose(f);
        assert_int_equal(got, (size_t)st.st_size);
        if (fn(data, got) != 0) fail_msg("%s: the target returned nonzero", path);
        free(data);
        n++;
    }
    closedir(d);
    return n;
}

static void test_case_load(void **state)
{
    (void)state;
    long n = replay_dir("cases", fuzz_case_load_one) + replay_dir("tests/data", fuzz_case_load_one) +
             replay_dir("tests/data/bad", fuzz_case_load_one);
    assert_true(n >= 30);
    assert_true(replay_dir("tests/fuzz/corpus/case_load", fuzz_case_load_one) >= 100);
    assert_true(replay_dir("tests/fuzz/regressions/case_load", fuzz_case_load_one) >= 1);
}

static void test_set_override(void **state)
{
    (void)state;
    assert_true(replay_dir("tests/fuzz/corpus/set_override", fuzz_set_override_one) >= 100);
    assert_true(replay_dir("tests/fuzz/regressions/set_override", fuzz_set_override_one) >= 1);
}

static void test_profile_csv(void **state)
{
    (void)state;
    assert_true(replay_dir("tests/data", fuzz_profile_csv_one) >= 8);
    assert_true(replay_dir("tests/fuzz/corpus/profile_csv", fuzz_profile_csv_one) >= 100);
    assert_true(replay_dir("tests/fuzz/regressions/profile_csv", fuzz_profile_csv_one) >= 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_case_load),
        cmocka_unit_test(test_set_override),
        cmocka_unit_test(test_profile_csv),
    };
    return cmocka_run_group_tests_name("fuzz_regressions", tests, NULL, NULL);
}
