/*
 * matrix_market.h — writing a CSC matrix and a dense vector in the Matrix Market exchange format
 * (internal; NIST, "The Matrix Market Exchange Formats: Initial Design", 1996), so that the
 * matrices of a run can be read by Octave/MATLAB (the benchmarks), SciPy or any MM reader.
 *
 *   matrix: "%%MatrixMarket matrix coordinate real general", then "n n nnz", then one
 *           "row col value" line per stored entry, 1-based, column by column;
 *   vector: "%%MatrixMarket matrix array real general", then "n 1", then one value a line.
 *
 * Values are written with 17 significant digits, so a reader gets back the same doubles.
 * Each file is a safe_file (base/safe_file.h): written as DIR/.NAME.XXXXXX and renamed to PATH
 * when complete.  Nothing is printed; a failure to open or write fills err and returns
 * TTBI_ERR_IO, removes the temporary file and leaves PATH as it was.
 */
#ifndef TTBI_MATRIX_MARKET_H
#define TTBI_MATRIX_MARKET_H

#include "assemble/sparse.h"

/* The n×n matrix of pattern p with values Ax (size p->nnz), every stored entry (also explicit
 * zeros, so the file keeps the pattern that was factored). */
ttbi_status matrix_market_write_csc(const char *path, const csc_pattern *p, const double *Ax,
                                    ttbi_error *err);
/* The column vector x of size n. */
ttbi_status matrix_market_write_vector(const char *path, idx_t n, const double *x, ttbi_error *err);

#endif
