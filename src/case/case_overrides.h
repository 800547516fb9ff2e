/*
 * case_overrides.h — "path.to.key=value" overrides applied to a case document with the
 * schema's checks (internal to src/case/; case_overrides.c; cases/README.md, "Overrides").
 */
#ifndef TTBI_CASE_OVERRIDES_H
#define TTBI_CASE_OVERRIDES_H

#include "case/case_messages.h"

/* The table of the mapping that holds the override's key, NULL where the schema has none. */
const map_spec *spec_of_parent(const yaml_override *o);
/* Set the override's value; setting one key of a mutually exclusive pair removes the other. */
ttbi_status apply_override(loader *ld, const char *text);

#endif /* TTBI_CASE_OVERRIDES_H */
