/* coverage.h — the line coverage and fuzz corpus replay tables of the report
 * (private to src/report/): records of make targets, tied to the code by digest. */
#ifndef VC_REPORT_COVERAGE_H
#define VC_REPORT_COVERAGE_H

#include <stddef.h>
#include <stdio.h>

#include "ventcred/report.h"
#include "ventcred/status.h"

/* The trees whose digest the coverage belongs to, in the Makefile's COV_TREES. */
extern const char *const vc_report_cov_trees[];
extern const size_t vc_report_cov_ntrees;

/* The digest of those trees under root, as `make coverage` computes it (COV_HASH). */
int vc_report_code_hash(const char *root, char hex[65], vc_error *err);

/* The coverage subsection: vdir/VC_REPORT_COVERAGE_FILE as a table, current
 * or stale against the tree's digest; "not measured" when it is missing.
 * VC_EDATA for a file without the columns or with rows of different code. */
int vc_report_coverage(FILE *md, const char *root, const char *vdir, vc_error *err);

/* The fuzz corpus replay record `make fuzz-replay` writes into the verification results. */
#define VC_REPORT_FUZZ_REPLAY_FILE "fuzz-replay.csv"

/* The fuzz corpus replay subsection: vdir/VC_REPORT_FUZZ_REPLAY_FILE as a
 * table, current or stale against the same digest as the coverage; "not
 * run" when it is missing. VC_EDATA as vc_report_coverage. */
int vc_report_fuzz_replay(FILE *md, const char *root, const char *vdir, vc_error *err);

#endif
