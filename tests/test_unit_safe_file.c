/*
 * test_unit_safe_file.c — the atomic file writer's public behaviour (src/base/safe_file.h):
 * a committed file is there under its final name with everything written and nothing else in
 * the directory; a discarded or abandoned one leaves nothing (and an older file of that name as
 * it was); a file that cannot be opened, or whose commit fails, is an error with a message.
 * End to end every run commits its files, so a writer that left its temporary file behind, or
 * clobbered the old file on discard, would not show in any number.
 */
#include <dirent.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include <setjmp.h>
#include <cmocka.h>

#include "base/safe_file.h"
#include "scratch_dir.h"

/* The names in the scratch directory (not . and ..), each followed by a space; their count. */
static int entries(char *names, size_t size)
{
    DIR *d = opendir(scratch_dir());
    assert_non_null(d);
    int n = 0;
    names[0] = '\0';
    for (struct dirent *e; (e = readdir(d)) != NULL;) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        n++;
        strncat(names, e->d_name, size - strlen(names) - 2);
        strcat(names, " ");
    }
    closedir(d);
    return n;
}

static void contents(const char *name, char *buf, size_t size)
{
    char path[256];
    snprintf(path, sizeof path, "%s/%s", scratch_dir(), name);
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    size_t got = fread(buf, 1, size - 1, f);
    buf[got] = '\0';
    fclose(f);
}

static void test_commit_leaves_the_file(void **state)
{
    (void)state;
    safe_file f;
    ttbi_error err;
    char names[512], text[64];
    assert_int_equal(safe_file_open(&f, scratch_dir(), "a.csv", &err), TTBI_OK);
    fprintf(f.file, "t_s,x\n0,1\n");
    assert_int_equal(safe_file_commit(&f, &err), TTBI_OK);
    assert_int_equal(entries(names, sizeof names), 1);
    assert_string_equal(names, "a.csv ");
    contents("a.csv", text, sizeof text);
    assert_string_equal(text, "t_s,x\n0,1\n");
}

static void test_discard_leaves_nothing_and_the_old_file(void **state)
{
    (void)state;
    safe_file f;
    ttbi_error err;
    char names[512], text[64];
    assert_int_equal(safe_file_open(&f, scratch_dir(), "a.csv", &err), TTBI_OK);
    fprintf(f.file, "half a file");
    safe_file_discard(&f);
    assert_int_equal(entries(names, sizeof names), 1);
    contents("a.csv", text, sizeof text);
    assert_string_equal(text, "t_s,x\n0,1\n");
    char path[256];
    snprintf(path, sizeof path, "%s/b.csv", scratch_dir());
    assert_int_equal(safe_file_open_path(&f, path, &err), TTBI_OK);
    fprintf(f.file, "never complete");
    safe_file_abandon(&f, &err);
    assert_true(strlen(err.message) > 0);
    assert_int_equal(entries(names, sizeof names), 1);
    assert_string_equal(names, "a.csv ");
}

static void test_errors_have_a_message(void **state)
{
    (void)state;
    safe_file f;
    ttbi_error err;
    char dir[256], names[512];
    snprintf(dir, sizeof dir, "%s/no/such/dir", scratch_dir());
    assert_int_not_equal(safe_file_open(&f, dir, "a.csv", &err), TTBI_OK);
    assert_true(strlen(err.message) > 0);
    /* a commit after a write that failed (as on a full disk: the stream is put in error by
     * writing to it reopened read-only) is an error, and leaves no file of either name */
    assert_int_equal(safe_file_open(&f, scratch_dir(), "c.csv", &err), TTBI_OK);
    fputs("t_s\n", f.file);
    assert_non_null(freopen("/dev/null", "r", f.file));
    fputc('x', f.file);
    assert_int_not_equal(safe_file_commit(&f, &err), TTBI_OK);
    assert_true(strlen(err.message) > 0);
    assert_int_equal(entries(names, sizeof names), 1);
    assert_string_equal(names, "a.csv ");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_commit_leaves_the_file),
        cmocka_unit_test(test_discard_leaves_nothing_and_the_old_file),
        cmocka_unit_test(test_errors_have_a_message),
    };
    return cmocka_run_group_tests_name("unit_safe_file", tests, scratch_dir_create,
                                       scratch_dir_remove);
}
