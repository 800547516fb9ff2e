/*
 * failing_allocator.h — malloc, calloc, realloc and free replaced for the whole process (glibc's
 * documented way: the real allocator is __libc_malloc & co.), so that the calls of every library
 * (libyaml, GSL, the C library's fopen and newlocale) bind to them too.  While armed they count
 * the allocations, fail the chosen one (NULL with ENOMEM, as the C library does) and remember
 * every block handed out and who asked for it (the return address of the call).  Linked only into
 * test_out_of_memory_anywhere and test_gsl_errors (Makefile): never into a program under ASan,
 * whose allocator owns malloc.
 */
#ifndef TTBI_TEST_FAILING_ALLOCATOR_H
#define TTBI_TEST_FAILING_ALLOCATOR_H

/* Count from 0 and fail allocation fail_at (1-based; 0: none) from now on. */
void failing_allocator_arm(long fail_at);
/* Stop counting and failing; blocks handed out while armed are still forgotten when freed. */
void failing_allocator_disarm(void);
/* The allocations counted since armed. */
long failing_allocator_calls(void);
/* The blocks handed out while armed and not yet freed. */
long failing_allocator_live(void);
/* After round `round` of n_rounds (the allocation failed): 0 if no block is left; 1 if the
 * failed allocation and every block left came from the shared object that holds `address` (a
 * function of a library: the library's own loss after its own failure), those blocks then freed
 * so that the next round starts from nothing; otherwise a cmocka failure (a leak). */
int failing_allocator_library_lost(const void *address, long round, long n_rounds);

#endif
