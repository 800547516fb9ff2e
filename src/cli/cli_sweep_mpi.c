/*
 * cli_sweep_mpi.c — `ttbi sweep ... --mpi` under Open MPI: rank 0 keeps the list of incomplete
 * points and hands them out one at a time to the ranks that ask (point costs differ, so a free
 * rank takes the next one); each worker rank runs its point into the same DIR/points/NNNN as the
 * local runner (a file system shared by the ranks) and reports its exit code.  Alone (-np 1),
 * rank 0 runs the points itself.  Only the command line links MPI; the library does not.
 */
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>

#include "cli/cli_sweep.h"

enum { TAG_READY = 1, TAG_POINT = 2 };
static const long NO_MORE_POINTS = -1;

/* A worker rank: ask, run, report, until told there is nothing left. */
static int work(const ttbi_study *s, const char *dir, int (*make_dir)(const char *))
{
    long report[2] = {-1, EXIT_OK}; /* the point just run and its exit code */
    for (;;) {
        long point;
        MPI_Send(report, 2, MPI_LONG, 0, TAG_READY, MPI_COMM_WORLD);
        MPI_Recv(&point, 1, MPI_LONG, 0, TAG_POINT, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (point == NO_MORE_POINTS) return EXIT_OK;
        report[0] = point;
        report[1] = sweep_run_point(s, dir, (size_t)point, make_dir);
    }
}

static void count_result(long code, sweep_counts *counts)
{
    if (code == EXIT_OK) counts->run++;
    else if (code >= 128 && cli_signal_received()) counts->not_run++;
    else counts->failed++;
}

/* Rank 0 with n_ranks − 1 workers. */
static int dispatch(const ttbi_study *s, const char *dir, int n_ranks, sweep_counts *counts)
{
    size_t n = ttbi_study_point_count(s), next = 0, n_todo = 0;
    size_t *todo = malloc((n ? n : 1) * sizeof *todo);
    if (todo == NULL) {
        fprintf(stderr, "ttbi: out of memory for the study's %zu points\n", n);
        MPI_Abort(MPI_COMM_WORLD, EXIT_RUN_FAILED);
    }
    for (size_t p = 0; p < n; p++)
        if (sweep_point_complete(s, dir, p)) counts->skipped++;
        else todo[n_todo++] = p;
    int last_step = -1, stopped = 0;
    while (stopped < n_ranks - 1) {
        long report[2];
        MPI_Status status;
        MPI_Recv(report, 2, MPI_LONG, MPI_ANY_SOURCE, TAG_READY, MPI_COMM_WORLD, &status);
        if (report[0] >= 0) {
            count_result(report[1], counts);
            sweep_progress(counts, n_todo, &last_step);
        }
        long point = next < n_todo && !cli_signal_received() ? (long)todo[next++] : NO_MORE_POINTS;
        if (point == NO_MORE_POINTS) stopped++;
        MPI_Send(&point, 1, MPI_LONG, status.MPI_SOURCE, TAG_POINT, MPI_COMM_WORLD);
    }
    counts->not_run += n_todo - next;
    free(todo);
    return EXIT_OK;
}

/* -np 1: rank 0 alone runs every incomplete point in order. */
static int run_alone(const ttbi_study *s, const char *dir, int (*make_dir)(const char *),
                     sweep_counts *counts)
{
    size_t n = ttbi_study_point_count(s), n_todo = 0;
    for (size_t p = 0; p < n; p++) n_todo += !sweep_point_complete(s, dir, p);
    int last_step = -1;
    for (size_t p = 0; p < n; p++) {
        if (sweep_point_complete(s, dir, p)) {
            counts->skipped++;
            continue;
        }
        if (cli_signal_received()) counts->not_run++;
        else count_result(sweep_run_point(s, dir, p, make_dir), counts);
        sweep_progress(counts, n_todo, &last_step);
    }
    return EXIT_OK;
}

int sweep_run_mpi(const ttbi_study *s, const char *dir, int (*make_dir)(const char *),
                  sweep_counts *counts, int *rank, dir_lock *lock)
{
    int n_ranks = 1;
    if (MPI_Init(NULL, NULL) != MPI_SUCCESS) {
        fprintf(stderr, "ttbi: MPI_Init failed (start the sweep with mpirun)\n");
        return EXIT_RUN_FAILED;
    }
    MPI_Comm_rank(MPI_COMM_WORLD, rank);
    MPI_Comm_size(MPI_COMM_WORLD, &n_ranks);
    int code = EXIT_OK;
    if (*rank == 0 && (code = cli_lock_output_dir(dir, lock)) != EXIT_OK) {
        if (n_ranks > 1) MPI_Abort(MPI_COMM_WORLD, code); /* the other ranks wait for points */
    } else if (*rank == 0) {
        printf("study %s: %zu points, %d MPI rank%s (%d running points)\n", ttbi_study_name(s),
               ttbi_study_point_count(s), n_ranks, n_ranks == 1 ? "" : "s",
               n_ranks > 1 ? n_ranks - 1 : 1);
        fflush(stdout);
        code = n_ranks > 1 ? dispatch(s, dir, n_ranks, counts) : run_alone(s, dir, make_dir, counts);
    } else code = work(s, dir, make_dir);
    MPI_Finalize();
    return code;
}
