/*
 * failing_allocator.c — the process's malloc, calloc, realloc and free, failing the chosen
 * allocation and tracking the live blocks (failing_allocator.h).  The live blocks are an open
 * addressing table (deletion by backward shift), far larger than a test allocates.
 */
#define _GNU_SOURCE /* dladdr */
#include "failing_allocator.h"

#include <dlfcn.h>
#include <errno.h>
#include <stdint.h>
#include <stdlib.h>

#include "assert_close.h"

void *__libc_malloc(size_t size);
void *__libc_calloc(size_t n, size_t size);
void *__libc_realloc(void *p, size_t size);
void __libc_free(void *p);

enum { TABLE_SIZE = 1 << 16 };

typedef struct {
    void *p;
    const void *caller; /* the return address of the allocation */
} block;

static int armed;
static long n_calls, fail_at, n_live;
static const void *fail_caller; /* who asked for the allocation that failed */
static block live[TABLE_SIZE];

void failing_allocator_arm(long k)
{
    n_calls = 0;
    fail_at = k;
    armed = 1;
}

void failing_allocator_disarm(void)
{
    armed = 0;
}

long failing_allocator_calls(void)
{
    return n_calls;
}

long failing_allocator_live(void)
{
    return n_live;
}

static size_t slot_of(const void *p)
{
    return (size_t)(((uintptr_t)p >> 4) * 2654435761u) & (TABLE_SIZE - 1);
}

static void remember(void *p, const void *caller)
{
    if (!armed || p == NULL) return;
    if (n_live == TABLE_SIZE - 1) abort(); /* the test's table is too small */
    size_t i = slot_of(p);
    while (live[i].p != NULL) i = (i + 1) & (TABLE_SIZE - 1);
    live[i] = (block){p, caller};
    n_live++;
}

/* Forget p if it was handed out while armed. */
static void forget(const void *p)
{
    size_t i = slot_of(p);
    while (live[i].p != NULL && live[i].p != p) i = (i + 1) & (TABLE_SIZE - 1);
    if (live[i].p == NULL) return;
    n_live--;
    for (size_t j = (i + 1) & (TABLE_SIZE - 1); live[j].p != NULL; j = (j + 1) & (TABLE_SIZE - 1)) {
        size_t home = slot_of(live[j].p);
        if (((j - home) & (TABLE_SIZE - 1)) >= ((j - i) & (TABLE_SIZE - 1))) {
            live[i] = live[j];
            i = j;
        }
    }
    live[i].p = NULL;
}

static int in_object_of(const void *address, const void *of)
{
    Dl_info mine, theirs;
    return dladdr(address, &mine) != 0 && dladdr(of, &theirs) != 0 &&
           mine.dli_fbase == theirs.dli_fbase;
}

static int only_lost_in(const void *address)
{
    if (!in_object_of(fail_caller, address)) return 0;
    for (size_t i = 0; i < TABLE_SIZE; i++)
        if (live[i].p != NULL && !in_object_of(live[i].caller, address)) return 0;
    return 1;
}

static void release(void)
{
    /* Round the table until it is empty: forgetting a block may shift a later one back into a
     * slot already passed.  (Not through free: the compiler may assume free leaves n_live.) */
    for (size_t i = 0; n_live > 0; i = (i + 1) & (TABLE_SIZE - 1))
        if (live[i].p != NULL) {
            void *p = live[i].p;
            forget(p);
            __libc_free(p);
        }
}

int failing_allocator_library_lost(const void *address, long round, long n_rounds)
{
    if (n_live == 0) return 0;
    if (!only_lost_in(address))
        fail_msg("allocation %ld of %ld: %ld blocks leaked", round, n_rounds, n_live);
    release();
    return 1;
}

/* Is this the allocation to fail?  It fails as the C library's would, with ENOMEM. */
static int fails_now(const void *caller)
{
    if (!(armed && ++n_calls == fail_at)) return 0;
    fail_caller = caller;
    errno = ENOMEM;
    return 1;
}

#define CALLER __builtin_return_address(0)

void *malloc(size_t size)
{
    void *p = fails_now(CALLER) ? NULL : __libc_malloc(size);
    remember(p, CALLER);
    return p;
}

void *calloc(size_t n, size_t size)
{
    void *p = fails_now(CALLER) ? NULL : __libc_calloc(n, size);
    remember(p, CALLER);
    return p;
}

void *realloc(void *p, size_t size)
{
    if (p != NULL && size == 0) {
        free(p);
        return NULL;
    }
    if (fails_now(CALLER)) return NULL;
    void *q = __libc_realloc(p, size);
    if (q != NULL && p != NULL) forget(p);
    remember(q, CALLER);
    return q;
}

void free(void *p)
{
    if (p != NULL && n_live > 0) forget(p);
    __libc_free(p);
}
