/*
 * test_out_of_memory_anywhere.c — loading a case survives any allocation of the process failing,
 * not only the library's own (test_alloc_failure.c): failing_allocator.c replaces malloc,
 * calloc, realloc and free for the whole process, so that the calls of libyaml and of the C
 * library (fopen, newlocale) bind to them too; while armed, it counts the allocations, fails the
 * chosen one and remembers every block it handed out and who asked for it.  Each failure must
 * give out of memory with a message, or — where a library falls back (stdio without its
 * buffer) — the same case byte for byte; and nothing may be left allocated,
 * with one exception that is not ours: libyaml 0.2.5 (src/loader.c, yaml_parser_load_mapping
 * and _sequence) loses the new node's stack of pairs or items when pushing that node fails.
 * Blocks allocated and lost inside libyaml after a failure inside libyaml are counted and
 * reported (then released), not failed.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <yaml.h>

#include "assert_close.h"
#include "case/case.h"
#include "failing_allocator.h"

static const char *const path = "cases/yellow-river.yaml";
static const char *const sets[] = {"train.consist.0.count=3", "outputs.probes.4.wagon=2",
                                   "outputs.probes.5.wagon=2", "outputs.probes.6.wagon=2",
                                   "outputs.probes.7.wagon=2", "outputs.probes.8.wagon=2",
                                   "outputs.probes.9.wagon=2"};
enum { N_SETS = sizeof sets / sizeof *sets };
static char text[1 << 16];
static size_t text_length;

typedef ttbi_status (*loader)(ttbi_case **c, ttbi_error *err);

static ttbi_status from_file(ttbi_case **c, ttbi_error *err)
{
    return ttbi_case_load(path, sets, N_SETS, c, err);
}

static ttbi_status from_memory(ttbi_case **c, ttbi_error *err)
{
    return ttbi_case_load_buffer(text, text_length, path, sets, N_SETS, c, err);
}

static ttbi_case reference; /* the case loaded without a failure */

/* The status of one armed load failing at allocation k (0: none); a loaded case is compared
 * with the reference (k > 0) or becomes it (k = 0), then freed. */
static ttbi_status load_failing_at(loader load, long k, ttbi_error *err)
{
    ttbi_case *c = NULL;
    failing_allocator_arm(k);
    ttbi_status st = load(&c, err);
    failing_allocator_disarm();
    if (st == TTBI_OK && k == 0) reference = *c;
    if (st == TTBI_OK && k > 0 && memcmp(c, &reference, sizeof reference) != 0)
        fail_msg("allocation %ld failed, the case loaded differs", k);
    ttbi_case_free(c);
    return st;
}

static void fail_each_allocation(loader load)
{
    ttbi_error err;
    assert_int_equal(load_failing_at(load, 0, &err), TTBI_OK);
    long n_total = failing_allocator_calls(), n_fallbacks = 0, n_libyaml_losses = 0;
    assert_int_equal(failing_allocator_live(), 0);
    assert_true(n_total > 100); /* libyaml's tokens, nodes and strings, the locale, the FILE */
    for (long k = 1; k <= n_total; k++) {
        memset(&err, 0, sizeof err);
        ttbi_status st = load_failing_at(load, k, &err);
        n_fallbacks += st == TTBI_OK;
        if (st != TTBI_OK && st != TTBI_ERR_NOMEM)
            fail_msg("allocation %ld of %ld: status %s (%s), expected out of memory", k, n_total,
                     ttbi_status_name(st), err.message);
        if (st != TTBI_OK && err.message[0] == '\0')
            fail_msg("allocation %ld of %ld: no message", k, n_total);
        /* libyaml's own loss (the top of the file) */
        n_libyaml_losses += failing_allocator_library_lost((const void *)yaml_parser_load, k,
                                                           n_total);
    }
    print_message("%ld allocation failures tried: %ld survived by a fallback with the same case, "
                  "%ld with blocks lost inside libyaml\n", n_total, n_fallbacks, n_libyaml_losses);
}

static void test_loading_a_file(void **state)
{
    (void)state;
    fail_each_allocation(from_file);
}

static void test_loading_from_memory(void **state)
{
    (void)state;
    fail_each_allocation(from_memory);
}

static int setup(void **state)
{
    (void)state;
    FILE *f = fopen(path, "rb");
    if (f == NULL) return -1;
    text_length = fread(text, 1, sizeof text, f);
    fclose(f);
    return text_length > 0 && text_length < sizeof text ? 0 : -1;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_loading_a_file),
        cmocka_unit_test(test_loading_from_memory),
    };
    return cmocka_run_group_tests_name("out_of_memory_anywhere", tests, setup, NULL);
}
