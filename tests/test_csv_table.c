/*
 * test_csv_table.c — the one CSV reader (src/base/csv_table.c) of the measured profile and the
 * measured record: names and their columns, rows of numbers with their lines and columns;
 * comments, blank lines, CRLF and a byte-order mark skipped; each error at its FILE:LINE:COLUMN
 * with what was expected; numbers read in the C locale while the calling thread's is another one
 * (de_DE.UTF-8, generated if missing: host_locale.c), which is restored after every row, also
 * a failed one.
 */
#include <locale.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "assert_close.h"
#include "base/csv_table.h"
#include "host_locale.h"

static FILE *text_file(const char *text)
{
    FILE *f = tmpfile();
    assert_non_null(f);
    fputs(text, f);
    rewind(f);
    return f;
}

static void test_header_rows_and_skipped_lines(void **state)
{
    (void)state;
    FILE *f = text_file("\xEF\xBB\xBF# a comment\r\n\r\n t_s ,\tdisp_m\r\n0.5, -1.25e-3\r\n"
                        "  # another\n\n1,2\n\n");
    csv_table t;
    ttbi_error err;
    int got;
    assert_int_equal(csv_table_open(&t, f, "rec.csv", &err), TTBI_OK);
    assert_int_equal(t.n_columns, 2);
    assert_string_equal(t.names[0], "t_s");
    assert_string_equal(t.names[1], "disp_m");
    assert_int_equal(t.line, 3);
    assert_int_equal(t.name_column[0], 2);
    assert_int_equal(t.name_column[1], 8);
    assert_int_equal(csv_table_next_row(&t, &got, &err), TTBI_OK);
    assert_true(got);
    assert_int_equal(t.line, 4);
    assert_close(t.row[0], 0.5, 0.0, 0.0);
    assert_close(t.row[1], -1.25e-3, 0.0, 0.0);
    assert_int_equal(t.row_column[1], 6);
    assert_int_equal(csv_table_next_row(&t, &got, &err), TTBI_OK);
    assert_true(got);
    assert_int_equal(t.line, 7);
    assert_close(t.row[1], 2.0, 0.0, 0.0);
    assert_int_equal(csv_table_next_row(&t, &got, &err), TTBI_OK);
    assert_false(got);
    assert_int_equal(t.line, 7); /* the last line with content */
    csv_table_close(&t);
    fclose(f);
}

static void test_empty_file(void **state)
{
    (void)state;
    FILE *f = text_file("# only a comment\n\n");
    csv_table t;
    ttbi_error err;
    assert_int_equal(csv_table_open(&t, f, "empty.csv", &err), TTBI_OK);
    assert_int_equal(t.n_columns, 0);
    csv_table_close(&t);
    fclose(f);
}

typedef struct {
    const char *text, *message;
    long line, column;
} bad_table;

static void test_errors_at_their_place(void **state)
{
    (void)state;
    static const bad_table cases[] = {
        {"a,b\n1,2\n1,2,3\n", "expected 2 fields \"a,b\" as in the header, got 3", 3, 5},
        {"a,b\n1\n", "expected 2 fields \"a,b\" as in the header, got 1", 2, 1},
        {"a,b\n1, 2x\n", "expected a number for b, got \"2x\"", 2, 4},
        {"a,b\n,1\n", "expected a number for a, got \"\"", 2, 1},
        {"a,b\n1,1,5\n", "expected 2 fields \"a,b\" as in the header, got 3", 2, 5},
        {"a,b\n1, inf\n", "b = inf is not a finite number", 2, 4},
        {"a,b\n1e999,0\n", "a = 1e999 is not a finite number", 2, 1},
    };
    for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
        FILE *f = text_file(cases[i].text);
        csv_table t;
        ttbi_error err;
        int got = 1;
        assert_int_equal(csv_table_open(&t, f, "bad.csv", &err), TTBI_OK);
        ttbi_status st;
        while ((st = csv_table_next_row(&t, &got, &err)) == TTBI_OK && got) continue;
        assert_int_equal(st, TTBI_ERR_INPUT);
        assert_string_equal(err.file, "bad.csv");
        assert_string_equal(err.message, cases[i].message);
        assert_int_equal(err.line, cases[i].line);
        assert_int_equal(err.column, cases[i].column);
        csv_table_close(&t);
        fclose(f);
    }
}

/* The calling thread in a comma-decimal locale: "1.5" is still 1.5, "1,5" two fields; the
 * thread's locale is the same after each row, read or refused. */
static void test_numbers_in_the_c_locale(void **state)
{
    (void)state;
    host_locale_prepare();
    locale_t comma = newlocale(LC_ALL_MASK, HOST_LOCALE, (locale_t)0);
    assert_true(comma != (locale_t)0);
    locale_t previous = uselocale(comma);
    assert_string_equal(localeconv()->decimal_point, ",");
    FILE *f = text_file("x,y\n1.5,-0.25\n2.5,x\n");
    csv_table t;
    ttbi_error err;
    int got;
    assert_int_equal(csv_table_open(&t, f, "c.csv", &err), TTBI_OK);
    assert_int_equal(csv_table_next_row(&t, &got, &err), TTBI_OK);
    assert_string_equal(localeconv()->decimal_point, ",");
    assert_close(t.row[0], 1.5, 0.0, 0.0);
    assert_close(t.row[1], -0.25, 0.0, 0.0);
    assert_int_equal(csv_table_next_row(&t, &got, &err), TTBI_ERR_INPUT);
    assert_string_equal(localeconv()->decimal_point, ",");
    csv_table_close(&t);
    fclose(f);
    uselocale(previous);
    freelocale(comma);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_header_rows_and_skipped_lines),
        cmocka_unit_test(test_empty_file),
        cmocka_unit_test(test_errors_at_their_place),
        cmocka_unit_test(test_numbers_in_the_c_locale),
    };
    return cmocka_run_group_tests_name("csv_table", tests, NULL, NULL);
}
