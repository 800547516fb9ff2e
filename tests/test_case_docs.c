/*
 * test_case_docs.c — cases/README.md's key tables agree with the schemas the reader reads:
 * those of "## Keys" with the case file's (src/case/case_schema.c), those of "## Study files"
 * with the study file's (src/case/study_file.c).  Every key of a schema is documented in its
 * section (in a table row, in the paragraph that introduces a mapping, "`train.consist[i]`:
 * `type` ...", or as the items `{a, b}` of a list's row), every key of a table is in the schema,
 * under the same kind, and where the table has the columns, with the same unit, presence (req.,
 * one of, optional) and default.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "case/case_schema.h"
#include "case/study.h"

enum { MAX_KEYS = 400, PATH_MAX_LEN = 160, CELL_MAX = 1024, MAX_CELLS = 8, LINE_MAX_LEN = 4096 };

/* A key of the schema. */
typedef struct {
    char path[PATH_MAX_LEN];     /* "bridge.sections[i].x_m" */
    const char *kind;            /* the kind it belongs to, NULL if common */
    const field_spec *field;
    const char *const *kinds;    /* a "kind" field: its words */
} schema_key;

/* A key of a README table, or one named in its prose. */
typedef struct {
    char path[PATH_MAX_LEN];
    char kind[64];               /* "" if the table has no kind column */
    char unit[64], req[64], def[128];
    int has_unit, has_req, has_def;
    int in_table;                /* 0: named in prose only */
    int line;
} doc_key;

static schema_key schema[MAX_KEYS];
static int n_schema;
static doc_key docs[MAX_KEYS];
static int n_docs;
static char failures[8192];

static void failure(const char *fmt, ...)
{
    size_t used = strlen(failures);
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(failures + used, sizeof failures - used, fmt, ap);
    va_end(ap);
    used = strlen(failures);
    snprintf(failures + used, sizeof failures - used, "\n");
}

/* ---- the schema, key by key ---------------------------------------------------------------- */

static void walk(const map_spec *spec, const char *prefix);

static void add_field(const field_spec *f, const char *prefix, const char *kind)
{
    assert_true(n_schema < MAX_KEYS);
    schema_key *k = &schema[n_schema++];
    snprintf(k->path, sizeof k->path, "%s%s%s", prefix, prefix[0] ? "." : "", f->key);
    k->kind = kind;
    k->field = f;
    k->kinds = strcmp(f->key, "kind") == 0 ? f->choices : NULL;
    char sub[PATH_MAX_LEN];
    if (f->type == V_MAP) walk(f->sub, k->path);
    if (f->or_map != NULL) walk(f->or_map, k->path); /* a list that may be a mapping instead */
    if (f->type == V_LIST && f->sub != NULL) {
        snprintf(sub, sizeof sub, "%s[i]", k->path);
        walk(f->sub, sub);
    }
}

static void walk(const map_spec *spec, const char *prefix)
{
    for (size_t i = 0; i < spec->n_fields; i++) add_field(&spec->fields[i], prefix, NULL);
    const field_spec *kind = schema_find(spec, "kind");
    for (int k = 0; k < schema_kind_count(spec); k++)
        for (size_t i = 0; i < spec->kinds[k].n_fields; i++)
            add_field(&spec->kinds[k].fields[i], prefix, kind->choices[k]);
}

/* ---- the README ---------------------------------------------------------------------------- */

/* Replace every `from` in s by `to` (not longer). */
static void replace_all(char *s, const char *from, const char *to)
{
    size_t nf = strlen(from), nt = strlen(to);
    for (char *p = strstr(s, from); p != NULL; p = strstr(p + nt, from))
        memmove(p + nt, p + nf, strlen(p + nf) + 1), memcpy(p, to, nt);
}

/* A cell's text without surrounding blanks, units in the schema's spelling. */
static void normalise(char *s)
{
    replace_all(s, "\xc2\xb7", " ");   /* · */
    replace_all(s, "\xc2\xb2", "^2");  /* ² */
    replace_all(s, "\xc2\xb3", "^3");  /* ³ */
    replace_all(s, "\xe2\x81\xb4", "^4"); /* ⁴ */
    replace_all(s, "\xe2\x80\x94", ""); /* — */
    char *start = s;
    while (*start == ' ') start++;
    memmove(s, start, strlen(start) + 1);
    size_t n = strlen(s);
    while (n > 0 && s[n - 1] == ' ') s[--n] = '\0';
}

/* The cells of a table row (pipes inside backquotes do not split). */
static int split_row(const char *line, char cells[MAX_CELLS][CELL_MAX])
{
    int n = -1, quoted = 0;
    size_t used = 0;
    for (const char *p = line; *p != '\0' && *p != '\n'; p++) {
        if (*p == '`') quoted = !quoted;
        if (*p == '|' && !quoted) {
            if (n >= 0 && n < MAX_CELLS) cells[n][used] = '\0';
            n++;
            used = 0;
            continue;
        }
        if (n >= 0 && n < MAX_CELLS && used < CELL_MAX - 1) cells[n][used++] = *p;
    }
    for (int i = 0; i < n && i < MAX_CELLS; i++) normalise(cells[i]);
    return n < MAX_CELLS ? n : MAX_CELLS;
}

/* The i-th backquoted word of s made only of key characters, NULL after the last. */
static const char *quoted_word(const char *s, int i, char *word, size_t size)
{
    int found = 0;
    for (const char *p = strchr(s, '`'); p != NULL; p = strchr(p, '`')) {
        const char *end = strchr(p + 1, '`');
        if (end == NULL) return NULL;
        size_t n = (size_t)(end - p - 1);
        int is_key = n > 0 && n < size && strspn(p + 1, "abcdefghijklmnopqrstuvwxyz"
                                                 "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.") == n;
        if (is_key && found++ == i) {
            memcpy(word, p + 1, n);
            word[n] = '\0';
            return word;
        }
        p = end + 1;
    }
    return NULL;
}

static doc_key *add_doc(const char *base, const char *key, int line)
{
    assert_true(n_docs < MAX_KEYS);
    doc_key *d = &docs[n_docs++];
    memset(d, 0, sizeof *d);
    snprintf(d->path, sizeof d->path, "%s%s%s", base, base[0] ? "." : "", key);
    d->line = line;
    return d;
}

/* The keys `{a, b}` a row names as the items of its list. */
static void add_item_keys(const char *list_path, const char *meaning, int line)
{
    const char *open = strstr(meaning, "`{");
    if (open == NULL) return;
    char items[CELL_MAX], base[PATH_MAX_LEN];
    snprintf(items, sizeof items, "%s", open + 2);
    char *close = strchr(items, '}');
    if (close == NULL) return;
    *close = '\0';
    snprintf(base, sizeof base, "%.150s[i]", list_path);
    for (char *key = strtok(items, ", "); key != NULL; key = strtok(NULL, ", "))
        add_doc(base, key, line);
}

typedef struct {
    int key, kind, unit, req, def, meaning; /* column indices, -1 if absent */
} columns;

static int column(char cells[MAX_CELLS][CELL_MAX], int n, const char *name)
{
    for (int i = 0; i < n; i++)
        if (strcmp(cells[i], name) == 0) return i;
    return -1;
}

/* The kind K of a row that says "as for `K`", "" if it does not. */
static void same_as_kind(char cells[MAX_CELLS][CELL_MAX], int n, char *kind, size_t size)
{
    kind[0] = '\0';
    for (int i = 0; i < n; i++) {
        const char *as = strstr(cells[i], "as for `");
        if (as != NULL) quoted_word(as, 0, kind, size);
    }
}

/* A documented key of an earlier row of this kind. */
static const doc_key *earlier_doc(const char *path, const char *kind)
{
    for (int i = 0; i < n_docs; i++)
        if (docs[i].in_table && strcmp(docs[i].path, path) == 0 && strcmp(docs[i].kind, kind) == 0)
            return &docs[i];
    return NULL;
}

static void read_row(char cells[MAX_CELLS][CELL_MAX], int n, const columns *c, const char *base,
                     char *kind, int line)
{
    char key[PATH_MAX_LEN], as_kind[64];
    if (c->kind >= 0 && cells[c->kind][0] != '\0') quoted_word(cells[c->kind], 0, kind, 64);
    same_as_kind(cells, n, as_kind, sizeof as_kind);
    for (int i = 0; quoted_word(cells[c->key], i, key, sizeof key) != NULL; i++) {
        doc_key *d = add_doc(base, key, line);
        const doc_key *same = as_kind[0] != '\0' ? earlier_doc(d->path, as_kind) : NULL;
        if (as_kind[0] != '\0' && same == NULL)
            failure("cases/README.md:%d: %s: no row of kind %s to be as", line, d->path, as_kind);
        if (same != NULL) *d = *same; /* its unit, presence and default */
        d->in_table = 1;
        d->line = line;
        snprintf(d->kind, sizeof d->kind, "%s", c->kind >= 0 ? kind : "");
        if (same != NULL) continue;
        d->has_unit = c->unit >= 0;
        d->has_req = c->req >= 0;
        d->has_def = c->def >= 0;
        if (d->has_unit) snprintf(d->unit, sizeof d->unit, "%s", cells[c->unit]);
        if (d->has_req) snprintf(d->req, sizeof d->req, "%s", cells[c->req]);
        if (d->has_def) snprintf(d->def, sizeof d->def, "%s", cells[c->def]);
        if (c->meaning >= 0) add_item_keys(d->path, cells[c->meaning], line);
    }
}

/* Where the reader of the README is: the path the keys that follow belong to, the table's
 * columns and the kind of its current row. */
typedef struct {
    char base[PATH_MAX_LEN], kind[64];
    columns c;
    int in_table, line;
} readme_state;

static void read_table_line(readme_state *r, const char *line)
{
    char cells[MAX_CELLS][CELL_MAX];
    int n = split_row(line, cells);
    if (!r->in_table) {
        r->c = (columns){column(cells, n, "key"), column(cells, n, "kind"),
                         column(cells, n, "unit"), column(cells, n, "req."),
                         column(cells, n, "default"), column(cells, n, "meaning")};
        assert_true(r->c.key >= 0);
        r->in_table = 1;
        r->kind[0] = '\0';
    } else if (strncmp(cells[0], "---", 3) != 0) {
        read_row(cells, n, &r->c, r->base, r->kind, r->line);
    }
}

/* A paragraph line: one opening with "`path`:" sets the path; its backquoted words are keys. */
static void read_prose_line(readme_state *r, char *line)
{
    char *colon = line[0] == '`' ? strstr(line, "`:") : NULL;
    char word[PATH_MAX_LEN];
    r->in_table = 0;
    if (colon != NULL) {
        *colon = '\0';
        snprintf(r->base, sizeof r->base, "%.150s", line + 1);
        memmove(line, colon + 2, strlen(colon + 2) + 1);
    }
    for (int i = 0; quoted_word(line, i, word, sizeof word) != NULL; i++)
        add_doc(r->base, word, r->line);
}

/* The key tables of a section of cases/README.md ("## Keys"): a "### `section`" heading or a
 * paragraph opening with "`path`:" gives the path of the keys of the tables and prose that
 * follow. */
static void read_readme(const char *path, const char *section)
{
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    char line[LINE_MAX_LEN], word[PATH_MAX_LEN];
    readme_state r = {.base = ""};
    int in_keys = 0;
    while (fgets(line, sizeof line, f) != NULL) {
        r.line++;
        if (strncmp(line, "## ", 3) == 0) in_keys = strncmp(line, section, strlen(section)) == 0;
        if (!in_keys) continue;
        if (strncmp(line, "### ", 4) == 0)
            snprintf(r.base, sizeof r.base, "%s",
                     quoted_word(line, 0, word, sizeof word) ? word : "");
        else if (line[0] == '|')
            read_table_line(&r, line);
        else
            read_prose_line(&r, line);
    }
    fclose(f);
}

/* ---- the checks ---------------------------------------------------------------------------- */

static const schema_key *schema_key_of(const char *path, const char *kind)
{
    for (int i = 0; i < n_schema; i++)
        if (strcmp(schema[i].path, path) == 0 &&
            (kind[0] == '\0' || (schema[i].kind != NULL && strcmp(schema[i].kind, kind) == 0)))
            return &schema[i];
    return NULL;
}

/* Documented: a row or prose names the key (a row of its kind), or a row names one of the keys
 * of the mapping it is ("girder.E_Pa" documents girder). */
static int documented(const schema_key *k)
{
    size_t n = strlen(k->path);
    for (int i = 0; i < n_docs; i++) {
        const doc_key *d = &docs[i];
        if (strncmp(d->path, k->path, n) == 0 && d->path[n] == '.' && k->field->type == V_MAP)
            return 1;
        if (strcmp(d->path, k->path) != 0) continue;
        if (!d->in_table || k->kind == NULL || strcmp(d->kind, k->kind) == 0) return 1;
    }
    return 0;
}

static const char *presence_word(presence p)
{
    return p == REQUIRED ? "req." : p == ONE_OF ? "one of" : "";
}

static void check_default(const doc_key *d, const field_spec *f)
{
    char word[64];
    if (f->presence != OPTIONAL) return;
    if (f->type == V_NUMBER || f->type == V_INTEGER || f->type == V_SEED) {
        char *end;
        double v = strtod(d->def, &end);
        if (end == d->def || *end != '\0' || v != f->default_value)
            failure("cases/README.md:%d: %s: default '%s', the schema's is %g", d->line, d->path,
                    d->def, f->default_value);
    } else if (f->type == V_CHOICE) {
        const char *given = quoted_word(d->def, 0, word, sizeof word) ? word : d->def;
        if (strcmp(given, f->choices[0]) != 0)
            failure("cases/README.md:%d: %s: default '%s', the schema's is %s", d->line, d->path,
                    d->def, f->choices[0]);
    }
}

static void check_doc_key(const doc_key *d)
{
    const schema_key *k = schema_key_of(d->path, d->kind);
    if (k == NULL) {
        failure("cases/README.md:%d: %s%s%s is not a key of the schema", d->line, d->path,
                d->kind[0] ? " of kind " : "", d->kind);
        return;
    }
    const field_spec *f = k->field;
    if (d->has_unit && strcmp(d->unit, f->unit) != 0)
        failure("cases/README.md:%d: %s: unit '%s', the schema's is '%s'", d->line, d->path,
                d->unit, f->unit);
    if (d->has_req && strcmp(d->req, presence_word(f->presence)) != 0)
        failure("cases/README.md:%d: %s: '%s', the schema says '%s'", d->line, d->path, d->req,
                presence_word(f->presence));
    if (d->has_def) check_default(d, f);
}

/* The section of cases/README.md against the schema spec, which has at least min_keys keys. */
static void check_section(const map_spec *spec, const char *section, int min_keys)
{
    n_schema = n_docs = 0;
    failures[0] = '\0';
    walk(spec, "");
    read_readme("cases/README.md", section);
    assert_true(n_schema >= min_keys);
    for (int i = 0; i < n_docs; i++)
        if (docs[i].in_table) check_doc_key(&docs[i]);
    for (int i = 0; i < n_schema; i++)
        if (!documented(&schema[i]))
            failure("%s%s%s (%s) is not documented in cases/README.md, %s", schema[i].path,
                    schema[i].kind ? " of kind " : "", schema[i].kind ? schema[i].kind : "",
                    schema[i].field->doc, section);
    if (failures[0] != '\0') fail_msg("%s", failures);
}

static void test_readme_keys_match_schema(void **state)
{
    (void)state;
    check_section(&case_spec, "## Keys", 100);
}

static void test_readme_study_keys_match_study_schema(void **state)
{
    (void)state;
    check_section(&study_spec, "## Study files", 14);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_readme_keys_match_schema),
        cmocka_unit_test(test_readme_study_keys_match_study_schema),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
