/*
 * model_record.h — a noiseless record made by a run of a case, for the tests that fit it back
 * (the campaign's passage tests): the first probe's history as a ttbi_record, also written as a
 * t_s,COLUMN CSV as `ttbi passages` reads one; and the fit of a case against it.
 */
#ifndef TTBI_TEST_MODEL_RECORD_H
#define TTBI_TEST_MODEL_RECORD_H

#include "ttbi.h"

typedef struct {
    ttbi_record record;  /* one column, named as given; its arrays below */
    double *t_s, *values;
    const char *column;
} model_record;

/* Run the case at case_path with bridge.stiffness_factor = stiffness; its first probe's history
 * into *out (record.name = name, the column named column), and as a CSV at csv_path.  0, or −1
 * after a message on stderr. */
int model_record_make(const char *case_path, double stiffness, const char *name,
                      const char *column, const char *csv_path, model_record *out);
void model_record_free(model_record *r);
/* ttbi_calibrate of key on the case at case_path against the record (one job): the fitted
 * value (a cmocka failure if the fit fails). */
double model_record_calibrated(const model_record *r, const char *case_path,
                               const ttbi_fit_key *key);

#endif
