/*
 * cli_passages.h — `ttbi passages` (README "Monitoring: the passage runner"), shared by its
 * parts: the command, the campaign file and its index (cli_passages.c); the outputs — the
 * campaign opened or resumed, a passage recorded into DIR/passages.csv and DIR/campaign.state,
 * DIR/trend.yaml (cli_passages_output.c); a passage's fit from its files, and the passages run
 * in turn and, once their fits no longer depend on one another, on threads
 * (cli_passages_run.c); the same on Open MPI ranks (cli_passages_mpi.c).
 *
 * Whatever runs the fits, the passages are recorded in the index's order, so passages.csv,
 * trend.yaml and campaign.state are byte for byte those of one passage after the other.
 */
#ifndef TTBI_CLI_PASSAGES_H
#define TTBI_CLI_PASSAGES_H

#include <stdio.h>

#include "cli/cli.h"

enum { PASSAGES_FIELD_MAX = 512, PASSAGES_MESSAGE_MAX = 1700 };

/* A row of the index CSV. */
typedef struct {
    char id[PASSAGES_FIELD_MAX], axles_file[PASSAGES_FIELD_MAX], record_file[PASSAGES_FIELD_MAX];
    double time, temperature_C, speed_km_h; /* speed_km_h: NaN when speed_file names one */
    char speed_file[PASSAGES_FIELD_MAX];    /* the speed_km_h field naming a profile, or "" */
    char consist[PASSAGES_FIELD_MAX];       /* the axles_file field holding a consist, or "" */
    size_t line;                            /* of the index file, for messages */
} index_row;

/* The campaign file, its index and the command's options. */
typedef struct {
    char path[1024], dir[1024];
    char case_path[PASSAGES_FIELD_MAX], index_path[PASSAGES_FIELD_MAX], law[32];
    char key_names[TTBI_FIT_MAX_KEYS][128];
    ttbi_fit_key keys[TTBI_FIT_MAX_KEYS];
    size_t n_keys;
    long n_reference;
    int cold_start;
    int jobs;               /* -j: fits or runs at once (1 without -j) */
    index_row *rows;
    size_t n_rows;
    char columns[TTBI_FIT_MAX_COLUMNS][128];  /* the records' columns (the first that loads) */
    size_t n_columns;
} campaign_file;

/* One passage's fit as one block of plain data (MPI ranks send it as bytes: the ranks run the
 * same binary). */
typedef struct {
    int status;             /* a ttbi_status */
    double speed_km_h;      /* for the row: the index's, or the profile's first speed */
    char message[PASSAGES_MESSAGE_MAX];  /* when status is not TTBI_OK */
    ttbi_passage_result result;
} passage_fit;

/* A campaign being run: the handle, DIR/passages.csv open for appending, the state's path. */
typedef struct {
    ttbi_campaign *campaign;
    FILE *csv;
    char csv_path[1200], state_path[1200];
    int failed;             /* some passage failed */
} passages_output;

/* A name of the campaign file (a case, an index, a passage's file) relative to its directory
 * (cli_passages_output.c). */
void passages_relative(const campaign_file *c, const char *name, char *out, size_t size);
/* The campaign's spec; base: room for the case's path (cli_passages_output.c). */
ttbi_campaign_spec passages_spec(const campaign_file *c, char *base, size_t size);

/* The campaign of DIR opened: restored from DIR/campaign.state when DIR has it and passages.csv
 * (a resumed campaign), else created with passages.csv's header; *todo (malloc'd) the indices
 * of the rows not yet in passages.csv, *n_todo of them.  An exit code. */
int passages_open(const campaign_file *c, const char *dir, passages_output *o, size_t **todo,
                  size_t *n_todo);
/* Record row r's fit as the next passage: its row of passages.csv, the state saved, a line on
 * stderr; a failed fit (or record) is a "failed" row and o->failed.  An exit code (1 when the
 * outputs cannot be written). */
int passages_commit(const campaign_file *c, passages_output *o, const index_row *r,
                    passage_fit *fit);
/* passages.csv closed, trend.yaml written, the campaign freed: the exit code of the campaign
 * (code if not EXIT_OK; 1 when some passage failed). */
int passages_close(const campaign_file *c, const char *dir, passages_output *o, int code);

/* c->columns from the first passage whose record loads (none: 0 columns; every passage then
 * fails on its own record) (cli_passages_run.c). */
void passages_read_columns(campaign_file *c);
/* Row r's files read and fitted by ttbi_campaign_fit (jobs runs at once) into *out
 * (cli_passages_run.c). */
void passages_fit(const campaign_file *c, const ttbi_campaign *campaign, const index_row *r,
                  int jobs, passage_fit *out);
/* The rows todo[0..n_todo) run and committed in order: in turn while the fits depend on one
 * another (each fit's runs c->jobs at once), then c->jobs fits at once.  An exit code. */
int passages_run_local(const campaign_file *c, passages_output *o, const size_t *todo,
                       size_t n_todo);
/* `--mpi`: the same across the ranks of MPI_COMM_WORLD (rank 0 opens, commits and closes; the
 * others fit), DIR on a file system that all ranks share.  An exit code (cli_passages_mpi.c). */
int passages_run_mpi(const campaign_file *c, const char *dir);

#endif
