/* ventcred/vtest.h — validation test definitions (validation/V-<n>.yaml),
 * the acceptance rules and the agreement metrics every test reports.
 *
 * Owns: the definition format (README, "Validation test files") and its
 * loader; the rules within_interval, mape_max, abs_diff_max, rel_diff_max,
 * inside_iqr, binomial, trend and justified, each applied in one place and
 * described by a text generated from its parameters; the verdicts a named
 * rule set yields; the metrics (bias, RMSE, MAPE, maximum error, R², n,
 * share inside).
 *
 * Intervals, named apart (one definition for every test):
 *   band             the comparator's lower..upper columns (statistic band:
 *                    a 90 % band of a curve); judges each model point.
 *   mean_ci90        y -/+ 1.6449 sd / sqrt(n): the 90 % confidence interval
 *                    of the comparator's mean; judges a cohort mean.
 *   reference_range  y -/+ 1.6449 sd: where 90 % of the comparator's
 *                    population lies; judges the share of cohort members
 *                    inside it (binomial against 0.90), never one patient.
 *   sampling90       the 90 % Clopper-Pearson interval of a proportion y of
 *                    n (statistic proportion): where the comparator's own
 *                    proportion could have fallen by sampling; judges the
 *                    model's proportion (rule binomial).
 * The middle two need a cohort: on a nominal patient a rule that uses them
 * yields VC_VERDICT_NOT_COMPARABLE ("not comparable: needs a cohort").
 *
 * Cohort size from a Monte Carlo error target (vc_vtest_members): the
 * smallest N >= VC_COHORT_MIN_MEMBERS with both 95 % Monte Carlo half-widths
 * at most their targets, z = 1.96:
 *   mean   z * SD / sqrt(N) <= mean_sd * SD (the cohort's SD taken as the
 *          comparator's):                 N >= (z / mean_sd)^2
 *   share  z * sqrt(p (1 - p) / N) <= share at p = VC_COHORT_SHARE_P, the
 *          coverage the binomial rule tests: N >= z^2 p (1 - p) / share^2
 */
#ifndef VENTCRED_VTEST_H
#define VENTCRED_VTEST_H

#include "ventcred/api.h"

#include <stddef.h>
#include "ventcred/status.h"

#define VC_VTEST_MAX_LIST 32  /* requirements, scenarios, comparators, parameters */
#define VC_VTEST_MAX_QOI 32
#define VC_VTEST_MAX_RULES 4  /* rules in one rule set */
#define VC_VTEST_MAX_SETS 2   /* rule sets per QoI: the seed's and ventcred's */

typedef enum { VC_RULE_WITHIN_INTERVAL = 0, VC_RULE_MAPE_MAX, VC_RULE_ABS_DIFF_MAX, VC_RULE_REL_DIFF_MAX,
               VC_RULE_INSIDE_IQR, VC_RULE_BINOMIAL, VC_RULE_TREND, VC_RULE_JUSTIFIED, VC_RULE_COUNT } vc_rule_kind;
typedef enum { VC_IV_BAND = 0, VC_IV_MEAN_CI90, VC_IV_REFERENCE_RANGE, VC_IV_SAMPLING90, VC_IV_COUNT } vc_iv;
typedef enum { VC_MODEL_BPM = 0, VC_MODEL_PDM } vc_model_kind;
typedef enum { VC_POP_NOMINAL = 0, VC_POP_COHORT } vc_population;
typedef enum { VC_VTEST_RUN = 0, VC_VTEST_NOT_YET_RUN } vc_vtest_status;

#define VC_COHORT_MIN_MEMBERS 200
#define VC_COHORT_Z95 1.959964  /* two-sided 95 % normal quantile */
#define VC_COHORT_SHARE_P 0.90  /* the share a reference range should hold */
/* Ordered from best to worst: a rule set's verdict is the worst of its QoIs. */
typedef enum { VC_VERDICT_PASS = 0, VC_VERDICT_JUSTIFIED, VC_VERDICT_NOT_RUN, VC_VERDICT_NOT_COMPARABLE,
               VC_VERDICT_FAIL } vc_verdict;

/* Words of the files and of the results (static storage). */
VC_API const char *vc_rule_name(vc_rule_kind k);
VC_API const char *vc_iv_name(vc_iv iv);
VC_API const char *vc_verdict_name(vc_verdict v);

/* One rule. Limits are in the QoI's unit (as written) except mape_max
 * (percent) and the shares (fractions). */
typedef struct vc_rule {
  vc_rule_kind kind;
  vc_iv interval; /* within_interval; binomial: reference_range or sampling90 */
  double limit;   /* within_interval: least share of points inside (default 1);
                     mape_max: percent; abs_diff_max: QoI unit; rel_diff_max: fraction;
                     binomial: the coverage tested (default 0.90) */
  double alpha;   /* binomial: one-sided significance (default 0.05) */
  int sign;       /* trend: +1 rising, -1 falling, 0 the comparator's direction */
  char *text;     /* justified: the justification */
  int line, column;
} vc_rule;

/* A named rule set: the seed's rule as printed, or ventcred's own. */
typedef struct vc_rule_set {
  char *name;     /* "seed", "ventcred" */
  int any;        /* 1: any_of (either/or, the passing branch is named); 0: all_of */
  size_t n;
  vc_rule rule[VC_VTEST_MAX_RULES];
  char *argument; /* why this set (required for sets other than "seed") */
} vc_rule_set;

/* A quantity of interest and how it is measured. */
typedef struct vc_qoi {
  char *name;
  char *unit;        /* as written; values are compared in internal units */
  double scale;      /* internal = written * scale */
  char *window, *statistic, *manoeuvre; /* how the model's value is read */
  int events;        /* 1: a proportion or index of events (fails when the model has none) */
  int cohort;        /* 1: measured on the test's cohort; 0: on its nominal patient */
  size_t ncomp;
  char *comparator[VC_VTEST_MAX_LIST];
  size_t nset;
  vc_rule_set set[VC_VTEST_MAX_SETS];
  int line, column;
} vc_qoi;

/* A kind parameter: key and its scalar text (read with vc_vtest_param_*). */
typedef struct vc_vparam {
  char *key, *text;
  int line, column;
} vc_vparam;

/* A loaded definition; read-only for users, freed by vc_vtest_destroy. */
typedef struct vc_vtest {
  char *path;
  char *id;          /* "V-<n>" */
  int number;        /* n */
  char *title;
  vc_model_kind model;
  int category;      /* FDA evidence category, 1..8 (FDA 2023 CM&S guidance, Table 2) */
  size_t nreq, nscen;
  char *req[VC_VTEST_MAX_LIST];       /* AWP-F1 ... */
  char *scenario[VC_VTEST_MAX_LIST];  /* paths relative to the tree root */
  char *kind;        /* measurement kind of the registry (ventcred/registry.h) */
  int kind_line, kind_column;
  size_t nparam;
  vc_vparam param[VC_VTEST_MAX_LIST];
  vc_population population;
  long cohort_size;  /* members; 0 for nominal */
  char *cohort_spec; /* cohort spec (a file under validation/cohorts, relative to the tree root) whose
                        members the runner hands to the kind one by one; NULL: the kind draws its own */
  double mc_mean, mc_share; /* Monte Carlo error targets (NaN: none), cohort_size follows */
  int pop_line, pop_column;
  char *matching;    /* how the patient or cohort matches the comparator's population */
  vc_vtest_status status;
  char *status_note; /* required when not yet run */
  char *justification; /* optional text for the whole test */
  size_t nqoi;
  vc_qoi qoi[VC_VTEST_MAX_QOI];
} vc_vtest;

/* 1 when s is a test id "V-<n>" (n = 1..9999, no leading zero), its n in *number. */
VC_API int vc_vtest_id_parse(const char *s, int *number);

/* Loads and checks the definition at path. *out owned by the caller
 * (vc_vtest_destroy); NULL on error. Errors at file:line:column: VC_EIO,
 * VC_ESYNTAX, VC_EKEY, VC_ETYPE, VC_ERANGE, VC_EUNIT, VC_ENOMEM. */
VC_API int vc_vtest_load(const char *path, vc_vtest **out, vc_error *err);
/* The same from len bytes at buf, named name in errors. */
VC_API int vc_vtest_load_buffer(const char *name, const char *buf, size_t len, vc_vtest **out, vc_error *err);
/* Frees *t and sets it NULL; t or *t may be NULL. */
VC_API void vc_vtest_destroy(vc_vtest **t);

/* The members a cohort needs for the Monte Carlo error targets mean_sd and
 * share (NaN: no target; see above), at least VC_COHORT_MIN_MEMBERS. */
VC_API long vc_vtest_members(double mean_sd, double share);
/* The text of that size rule for t, generated from its targets, into buf. */
VC_API void vc_vtest_members_text(const vc_vtest *t, char *buf, size_t size);

/* The parameter called key, or NULL. */
VC_API const vc_vparam *vc_vtest_param(const vc_vtest *t, const char *key);
/* Its number (def when absent); VC_ETYPE at the parameter when not a number. */
VC_API int vc_vtest_param_num(const vc_vtest *t, const char *key, double def, double *out, vc_error *err);

/* ---- measurements, metrics and rules --------------------------------------- */

/* One compared point, internal units. The comparator's statistic decides
 * which fields are set (NaN otherwise): band lower/upper, mean_sd sd and n,
 * median_iqr lower = Q1, upper = Q3, proportion n. */
typedef struct vc_vpoint {
  double x;          /* the swept setting (NaN for a single value) */
  double model;      /* the model's value (the cohort's statistic for a cohort) */
  double y, lower, upper, sd, n;
  size_t nmember;    /* cohort: values of each member at this point */
  const double *member;
  int median;        /* cohort: model is the members' median (else their mean) */
} vc_vpoint;

/* The measurement of one QoI against one comparator. */
typedef struct vc_vseries {
  size_t n;
  const vc_vpoint *pt;
  vc_population population; /* of the model's values */
  long events;              /* events the model produced (for an events QoI), else -1 */
  long excluded;            /* cohort members screened out or whose run failed (not among the
                               members' values; counted in the reasons when non-zero or when the
                               points carry members), -1: not a drawn cohort */
} vc_vseries;

/* The 95 % Monte Carlo interval of a cohort point's statistic over the
 * members' m finite values: of the mean, mean -/+ t(0.975, m - 1) SD / sqrt(m);
 * of the median (p->median), the distribution-free order-statistic interval
 * [x(l), x(m + 1 - l)], l the largest rank with P(Bin(m, 1/2) <= l - 1) <=
 * 0.025 (Conover, Practical Nonparametric Statistics, 3rd ed., 1999, §3.2).
 * NaN for fewer than 2 values, and for a median whose m gives no such l (m < 6). */
VC_API void vc_vpoint_mc95(const vc_vpoint *p, double *lo, double *hi);

/* Agreement metrics over the points with a finite model value and y. */
typedef struct vc_metrics {
  size_t n;
  double bias, rmse, mape, max_err, r2; /* QoI internal units; MAPE in percent */
  double share_inside;                  /* inside [lower, upper] where both are finite; NaN if none */
} vc_metrics;
VC_API void vc_metrics_compute(const vc_vseries *s, vc_metrics *m);

/* The outcome of one rule or rule set. */
typedef struct vc_outcome {
  vc_verdict verdict;
  double value;      /* the statistic the rule compared (NaN when none) */
  int branch;        /* any_of: index of the rule that decided (-1: none) */
  char reason[512];  /* what was compared and why the verdict */
} vc_outcome;

/* Writes the rule's text, generated from its parameters and q's unit, to buf. */
VC_API void vc_rule_text(const vc_rule *r, const vc_qoi *q, char *buf, size_t size);
/* The text of a rule set ("any of: A; B; C"). */
VC_API void vc_rule_set_text(const vc_rule_set *s, const vc_qoi *q, char *buf, size_t size);
/* Applies r to s. Never a silent pass: justified yields VC_VERDICT_JUSTIFIED,
 * an interval that needs a cohort on a nominal patient NOT_COMPARABLE, and an
 * events QoI with no events FAIL. */
VC_API void vc_rule_apply(const vc_rule *r, const vc_qoi *q, const vc_vseries *s, vc_outcome *out);
/* Applies a rule set: any_of takes the best branch (PASS, else JUSTIFIED,
 * else NOT_COMPARABLE when a branch could not be judged, else FAIL), all_of
 * the worst; the deciding branch is named in the reason. */
VC_API void vc_rule_set_apply(const vc_rule_set *set, const vc_qoi *q, const vc_vseries *s, vc_outcome *out);

#endif
