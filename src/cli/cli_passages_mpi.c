/*
 * cli_passages_mpi.c — `ttbi passages ... --mpi` under Open MPI (README "Monitoring: the
 * passage runner"): rank 0 locks DIR, opens the campaign and fits itself, in turn, the
 * passages whose fits depend on one another (the reference period; each fit's runs -j at
 * once); it then saves the state and tells the other ranks, which restore the campaign from
 * DIR/campaign.state (a file system shared by the ranks, as for the sweep) and fit the rest, a
 * passage at a time as each asks for one; rank 0 commits the fits in the index's order as they
 * come back.  Alone (-np 1), rank 0 runs the campaign as without --mpi.  A fit travels as bytes
 * (the ranks run the same binary).  The ranks that wait sleep between polls rather than spin.
 * Only the command line links MPI; the library does not.
 */
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli/cli_passages.h"

enum { TAG_READY = 1, TAG_ROW = 2, POLL_PAUSE_NS = 5 * 1000 * 1000 };

/* A worker's report: the position (in rank 0's list of passages to fit) of the fit it
 * carries, −1 for none (its first request). */
typedef struct {
    long position;
    passage_fit fit;
} fit_message;

static void wait_for(MPI_Request *request, MPI_Status *status)
{
    struct timespec pause = {0, POLL_PAUSE_NS};
    for (int done = 0;;) {
        MPI_Test(request, &done, status);
        if (done) return;
        nanosleep(&pause, NULL);
    }
}

/* Whether the workers have passages to fit (rank 0 says, the others hear). */
static long broadcast_go(long go)
{
    MPI_Request request;
    MPI_Ibcast(&go, 1, MPI_LONG, 0, MPI_COMM_WORLD, &request);
    wait_for(&request, MPI_STATUS_IGNORE);
    return go;
}

/* A worker rank: the campaign restored from the state rank 0 saved, then ask, fit, report until
 * told there is nothing left.  A state it cannot restore fails each passage it is given. */
static int work(const campaign_file *c, const char *dir, int rank)
{
    if (!broadcast_go(0)) return EXIT_OK;
    char base[1600], state[1200];
    ttbi_campaign_spec spec = passages_spec(c, base, sizeof base);
    snprintf(state, sizeof state, "%s/campaign.state", dir);
    ttbi_campaign *campaign = NULL;
    ttbi_error err = {0};
    ttbi_status restored = ttbi_campaign_restore(state, &spec, &campaign, &err);
    fit_message *m = calloc(1, sizeof *m);
    if (m == NULL) MPI_Abort(MPI_COMM_WORLD, EXIT_RUN_FAILED);
    m->position = -1;
    for (;;) {
        long job[2]; /* the position and the index row; −1: no more */
        MPI_Send(m, (int)sizeof *m, MPI_BYTE, 0, TAG_READY, MPI_COMM_WORLD);
        MPI_Recv(job, 2, MPI_LONG, 0, TAG_ROW, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (job[0] < 0) break;
        m->position = job[0];
        if (restored == TTBI_OK) {
            passages_fit(c, campaign, &c->rows[job[1]], c->jobs, &m->fit);
            continue;
        }
        char why[PASSAGES_MESSAGE_MAX];
        ttbi_error_format(&err, why, sizeof why);
        memset(&m->fit, 0, sizeof m->fit);
        m->fit.status = restored;
        snprintf(m->fit.message, sizeof m->fit.message, "rank %d cannot restore the campaign "
                 "(is %s on a file system all ranks share?): %.1200s", rank, dir, why);
    }
    free(m);
    ttbi_campaign_free(campaign);
    return EXIT_OK;
}

/* Rank 0 hands out todo[0..n_todo) to n_ranks − 1 workers and commits the fits in order. */
static int dispatch(const campaign_file *c, passages_output *o, const size_t *todo,
                    size_t n_todo, int n_ranks)
{
    passage_fit **arrived = calloc(n_todo, sizeof *arrived);
    fit_message *m = malloc(sizeof *m);
    if (arrived == NULL || m == NULL) MPI_Abort(MPI_COMM_WORLD, EXIT_RUN_FAILED);
    size_t next = 0, committed = 0;
    int stopped = 0, code = EXIT_OK;
    while (stopped < n_ranks - 1) {
        MPI_Request request;
        MPI_Status status;
        MPI_Irecv(m, (int)sizeof *m, MPI_BYTE, MPI_ANY_SOURCE, TAG_READY, MPI_COMM_WORLD,
                  &request);
        wait_for(&request, &status);
        if (m->position >= 0) {
            arrived[m->position] = malloc(sizeof m->fit);
            if (arrived[m->position] == NULL) MPI_Abort(MPI_COMM_WORLD, EXIT_RUN_FAILED);
            memcpy(arrived[m->position], &m->fit, sizeof m->fit);
        }
        for (; code == EXIT_OK && committed < n_todo && arrived[committed]; committed++) {
            code = passages_commit(c, o, &c->rows[todo[committed]], arrived[committed]);
            free(arrived[committed]);
            arrived[committed] = NULL;
        }
        long job[2] = {-1, -1};
        if (code == EXIT_OK && next < n_todo) job[0] = (long)next, job[1] = (long)todo[next++];
        else stopped++;
        MPI_Send(job, 2, MPI_LONG, status.MPI_SOURCE, TAG_ROW, MPI_COMM_WORLD);
    }
    for (size_t i = 0; i < n_todo; i++) free(arrived[i]);
    free(arrived);
    free(m);
    return code;
}

/* Rank 0: the passages in turn while their fits depend on one another, then the workers'. */
static int lead(const campaign_file *c, const char *dir, int n_ranks)
{
    dir_lock lock;
    int code = cli_lock_output_dir(dir, &lock);
    if (code != EXIT_OK) return broadcast_go(0), code;
    passages_output o;
    size_t *todo = NULL, n_todo = 0, i = 0;
    code = passages_open(c, dir, &o, &todo, &n_todo);
    if (code == EXIT_OK)
        printf("campaign %s: %zu passages to fit, %d MPI rank%s\n", c->path, n_todo, n_ranks,
               n_ranks == 1 ? "" : "s");
    fflush(stdout);
    if (code == EXIT_OK && n_ranks == 1) {
        code = passages_run_local(c, &o, todo, n_todo);
        i = n_todo;
    }
    for (; code == EXIT_OK && i < n_todo && !ttbi_campaign_fits_independent(o.campaign); i++) {
        passage_fit *fit = malloc(sizeof *fit);
        if (fit == NULL) MPI_Abort(MPI_COMM_WORLD, EXIT_RUN_FAILED);
        passages_fit(c, o.campaign, &c->rows[todo[i]], c->jobs, fit);
        code = passages_commit(c, &o, &c->rows[todo[i]], fit);
        free(fit);
    }
    ttbi_error err = {0};
    if (code == EXIT_OK && i < n_todo &&
        ttbi_campaign_save(o.campaign, o.state_path, &err) != TTBI_OK) {
        fprintf(stderr, "ttbi: %s\n", err.message);
        code = EXIT_RUN_FAILED;
    }
    if (broadcast_go(code == EXIT_OK && i < n_todo))
        code = dispatch(c, &o, todo + i, n_todo - i, n_ranks);
    free(todo);
    code = passages_close(c, dir, &o, code);
    dir_lock_release(&lock);
    return code;
}

int passages_run_mpi(const campaign_file *c, const char *dir)
{
    if (MPI_Init(NULL, NULL) != MPI_SUCCESS) {
        fprintf(stderr, "ttbi: MPI_Init failed (start the campaign with mpirun)\n");
        return EXIT_RUN_FAILED;
    }
    int rank = 0, n_ranks = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &n_ranks);
    int code = rank == 0 ? lead(c, dir, n_ranks) : work(c, dir, rank);
    MPI_Finalize();
    return code;
}
