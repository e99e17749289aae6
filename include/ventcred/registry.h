/* ventcred/registry.h — the registry of measurement kinds and the runner of
 * validation test definitions (ventcred/vtest.h).
 *
 * Owns: the kinds a definition may name (steady_va, steady_shunt,
 * centre_steps, ps_sweep, cohort_asynchrony, passive_mechanics,
 * emergent_behaviours, uq_directions; vc_vkind_names), the QoIs each
 * measures, the run of one definition (its points, metrics, verdicts under
 * each rule set, and the ranges of parameters, settings and states it
 * exercised), the files a run writes (<out>/<ID>.csv, <ID>-points.csv,
 * <ID>-domain.csv, for a test on a cohort spec <ID>-members.csv and
 * <ID>-cohort-spec.csv, and the kind's own detail tables) and the summaries
 * of a set of runs (summary.csv, summary.json, junit.xml).
 *
 * Cohorts: a test whose population names a cohort spec (vc_vtest.cohort_spec)
 * has its cohort drawn and screened (vc_cohort_create); its cohort QoIs are
 * measured by running the kind once per member the screen keeps (the first
 * 10 also at rtol/10 for the numerical error), its other QoIs on the nominal
 * patient. A point's model value is the members' mean, every member's value
 * kept; members screened out or whose run fails (VC_ESOLVER, VC_EDATA) are
 * counted in the series (vc_vseries.excluded) and listed; any other error of
 * a member stops the test.
 *
 * Paths: a definition's scenarios are relative to the tree root; comparators
 * are read from <root>/comparators.
 */
#ifndef VENTCRED_REGISTRY_H
#define VENTCRED_REGISTRY_H

#include "ventcred/api.h"

#include <stddef.h>
#include "ventcred/comparator.h"
#include "ventcred/status.h"
#include "ventcred/vtest.h"

#define VC_VDOMAIN_MAX 32

/* A range exercised: a parameter, setting or state, in its unit as written. */
typedef struct vc_vdomain {
  char name[48], unit[24];
  double min, max;
} vc_vdomain;

/* The outcome of one QoI. */
typedef struct vc_vqoi_result {
  vc_metrics metrics;                      /* in internal units */
  vc_outcome outcome[VC_VTEST_MAX_SETS];   /* per rule set of the QoI */
  size_t npoints;
  double num_error; /* internal units: the largest change of the model's value when rtol is
                       tightened tenfold (NaN when the points differ, a value is not finite, or
                       the test did not run) */
} vc_vqoi_result;

/* The outcome of one definition; filled by vc_vtest_run. */
typedef struct vc_vresult {
  const vc_vtest *test;
  vc_vqoi_result q[VC_VTEST_MAX_QOI];
  vc_verdict seed, ventcred; /* worst over the QoIs of each named set (NOT_RUN when no QoI has it) */
  size_t ndomain;
  vc_vdomain domain[VC_VDOMAIN_MAX];
} vc_vresult;

/* Names of the kinds (static storage), NULL-terminated. */
VC_API extern const char *const vc_vkind_names[];

/* Runs t through its kind against the comparators of set — once with the
 * solver's rtol tightened tenfold, then as set — writes the test's files into
 * out (which must exist) and fills *res. A definition with status
 * not_yet_run is not run: every verdict is NOT_RUN. quick: shortened runs
 * (the verdicts are then those of the shortened runs). Errors: VC_EKEY at
 * the definition's 'kind' or QoI for a kind or QoI the registry does not
 * know or a comparator id the set lacks; any error of the runs. */
VC_API int vc_vtest_run(const vc_vtest *t, const char *root, const vc_comparator_set *set, const char *out,
                        int quick, vc_vresult *res, vc_error *err);

/* Runs tests[n] (results in res[n], in the same order) on jobs threads
 * (1 <= jobs <= 64), and a cohort's members on jobs threads within each test;
 * the results do not depend on jobs. On failure returns the error of the
 * first failing test in order. vc_vtest_run is the same on one thread. */
VC_API int vc_vtest_run_all(vc_vtest *const *tests, size_t n, const char *root, const vc_comparator_set *set,
                            const char *out, int quick, int jobs, vc_vresult *res, vc_error *err);

/* Writes summary.csv, summary.json and junit.xml of res[n] into out. */
VC_API int vc_validate_summaries(const vc_vresult *res, size_t n, const char *out, vc_error *err);

/* Loads every root/validation/V-<n>.yaml, sorted by n; *tests[*n] owned by
 * the caller (vc_vtest_destroy each, then free the array). Two files with
 * the same id, or an id that differs from the file name: VC_EKEY. */
VC_API int vc_vtest_load_all(const char *root, vc_vtest ***tests, size_t *n, vc_error *err);

/* Checks an expected-directions document (kind uq_directions' parameter
 * 'expected', 'ventcred: expected-directions') of size bytes, named name in
 * messages: its kind, its studies (each a study name and pairs) and every
 * pair (parameter, output, expected +, -, none or not stated, basis,
 * sources), as the kind checks them before its first run. Whether the names
 * are those of the studies is checked when the kind loads each study. */
VC_API int vc_expected_directions_check_buffer(const char *name, const char *text, size_t size, vc_error *err);

#endif
