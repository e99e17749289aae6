/* uqdirval.c — the measurement kind uq_directions (V-8): the directions of
 * the parameter -> output relations of UQ studies against the expected ones.
 *
 * Parameters of the definition (paths relative to the tree):
 *   studies   study files (ventcred/uq.h), separated by spaces; each is run
 *             through the library as `ventcred uq` runs it (vc_uq_sample_values,
 *             vc_uq_run on one thread: the runner's jobs run tests side by
 *             side) and written by vc_uq_write into <out>/<ID>/<study name>/;
 *   expected  the expected directions ('ventcred: expected-directions'): per
 *             study (by name) one pair per parameter and output of the study,
 *             sign "+", "-", "none" or "not stated", with its basis and sources;
 *   samples   N per study, in place of the study's own (default: the study's);
 *   level     coverage of the interval of ρ (default 0.90);
 *   quick_samples  N of a quick run (default 8); quick runs also end each
 *             study's scenario at QUICK_RUN s with the window its last QUICK_WINDOW s.
 * Per pair: Spearman ρ of the input with the output over the samples with
 * status ok, and its percentile-bootstrap interval at level from the study's
 * bootstrap count and stream (the resamples of spearman.csv's 95 % interval).
 * Expected + or -: confirmed when the interval excludes zero with that sign,
 * contradicted when it excludes zero with the other; expected none:
 * contradicted when it excludes zero; otherwise (or without an interval)
 * undetermined. "not stated" pairs are reported, not judged.
 * QoIs: contradicted (count; its events are the judged pairs with an
 * interval) and confirmed (share of the + and - pairs; events: those with an
 * interval). The pairs go to <out>/<ID>-pairs.csv; the exercised domain is
 * the sampled range of every parameter ("<study> <parameter>", in its unit).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ventcred/registry.h"
#include "ventcred/table.h"
#include "ventcred/uq.h"
#include "ventcred/yaml.h"
#include "kinds.h"

#define MAX_STUDIES 8
#define QUICK_RUN 300.0    /* s, scenario duration of a quick run */
#define QUICK_WINDOW 120.0 /* s, its output window, at the end */

enum { SIGN_PLUS, SIGN_MINUS, SIGN_NONE, SIGN_NOT_STATED };
static const char *const sign_words[] = {"+", "-", "none", "not stated"};

typedef struct tally {
  size_t contradicted, confirmed, signed_pairs, judged_with_interval, signed_with_interval;
} tally;

/* The 'pairs' of study name in the expected-directions document that
 * check_expected accepted (NULL: none). */
static const vc_yaml_node *pairs_of(const vc_yaml_node *studies, const char *name)
{
  for (size_t i = 0; i < studies->n; i++)
    if (!strcmp(vc_yaml_get(studies->child[i], "study")->text, name)) return vc_yaml_get(studies->child[i], "pairs");
  return NULL;
}

static size_t index_of(const char *name, const char *base, size_t stride, size_t n)
{
  for (size_t i = 0; i < n; i++)
    if (!strcmp(base + i * stride, name)) return i;
  return n;
}

/* "; "-joined sources of a pair into buf. */
static int sources(const vc_yaml_node *pair, char *buf, size_t size, vc_error *err)
{
  const vc_yaml_node *s;
  int rc = vc_yaml_require(pair, "sources", &s, err);
  if (!rc) rc = vc_yaml_expect(s, VC_YAML_SEQUENCE, err);
  size_t o = 0;
  buf[0] = '\0';
  for (size_t i = 0; !rc && i < s->n; i++) {
    const char *t;
    rc = vc_yaml_string(s->child[i], &t, err);
    if (!rc && o < size) o += (size_t)snprintf(buf + o, size - o, "%s%s", i ? "; " : "", t);
  }
  return rc;
}

/* The fields of an expected pair: parameter and output (their nodes, for
 * messages), the sign, its basis and its "; "-joined sources into src. */
static int parse_pair(const vc_yaml_node *p, const vc_yaml_node **pn, const char **pname, const vc_yaml_node **on,
                      const char **oname, int *sign, const char **basis, char *src, size_t size, vc_error *err)
{
  const vc_yaml_node *en, *bn;
  int rc;
  if ((rc = vc_yaml_expect(p, VC_YAML_MAPPING, err)) || (rc = vc_yaml_require(p, "parameter", pn, err)) ||
      (rc = vc_yaml_string(*pn, pname, err)) || (rc = vc_yaml_require(p, "output", on, err)) ||
      (rc = vc_yaml_string(*on, oname, err)) || (rc = vc_yaml_require(p, "expected", &en, err)) ||
      (rc = vc_yaml_enum(en, sign_words, 4, sign, err)) || (rc = vc_yaml_require(p, "basis", &bn, err)) ||
      (rc = vc_yaml_string(bn, basis, err)))
    return rc;
  return sources(p, src, size, err);
}

/* The document's kind and its list of studies into *studies, every study
 * (study, pairs) and every pair checked, before any run. */
static int check_expected(const vc_yaml_node *root, const vc_yaml_node **studies, vc_error *err)
{
  const vc_yaml_node *n;
  const char *kind;
  int rc = vc_yaml_require(root, "ventcred", &n, err);
  if (!rc) rc = vc_yaml_string(n, &kind, err);
  if (!rc && strcmp(kind, "expected-directions"))
    rc = vc_error_set(err, VC_EKEY, n->file, n->line, n->column, "expected 'ventcred: expected-directions'");
  if (!rc) rc = vc_yaml_require(root, "studies", studies, err);
  if (!rc) rc = vc_yaml_expect(*studies, VC_YAML_SEQUENCE, err);
  char src[4096];
  for (size_t i = 0; !rc && i < (*studies)->n; i++) {
    const vc_yaml_node *st = (*studies)->child[i], *name, *pairs;
    const char *id;
    if ((rc = vc_yaml_expect(st, VC_YAML_MAPPING, err)) || (rc = vc_yaml_require(st, "study", &name, err)) ||
        (rc = vc_yaml_string(name, &id, err)) || (rc = vc_yaml_require(st, "pairs", &pairs, err)) ||
        (rc = vc_yaml_expect(pairs, VC_YAML_SEQUENCE, err)))
      break;
    for (size_t k = 0; !rc && k < pairs->n; k++) {
      const vc_yaml_node *pn, *on;
      const char *pname, *oname, *basis;
      int sign;
      rc = parse_pair(pairs->child[k], &pn, &pname, &on, &oname, &sign, &basis, src, sizeof src, err);
    }
  }
  return rc;
}

int vc_expected_directions_check_buffer(const char *name, const char *text, size_t size, vc_error *err)
{
  vc_yaml_doc *doc = NULL;
  const vc_yaml_node *studies;
  int rc = vc_yaml_load_buffer(name, text, size, &doc, err);
  if (!rc) rc = check_expected(vc_yaml_root(doc), &studies, err);
  vc_yaml_destroy(&doc);
  return rc;
}

/* Judges every pair of study st (results res[st->samples], values x) against
 * pairs; appends the rows to tab and the counts to *c. With res NULL it only
 * checks the pairs against the study (before the run). */
static int judge_study(const vc_uq_study *st, const double *x, const vc_uq_result *res, const vc_yaml_node *pairs,
                       double level, vc_table *tab, tally *c, vc_error *err)
{
  size_t N = st->samples, d = st->nparams, nok = 0;
  double *col = malloc((N ? N : 1) * sizeof *col), *y = malloc((N ? N : 1) * sizeof *y);
  unsigned char *seen = calloc(d * VC_UQ_MAX_OUTPUTS, 1);
  int rc = col && y && seen ? 0 : vc_error_set(err, VC_ENOMEM, NULL, 0, 0, "out of memory");
  char src[4096];
  for (size_t i = 0; !rc && i < pairs->n; i++) {
    const vc_yaml_node *p = pairs->child[i], *pn, *on;
    const char *pname, *oname, *basis;
    int sign;
    if ((rc = parse_pair(p, &pn, &pname, &on, &oname, &sign, &basis, src, sizeof src, err))) break;
    size_t j = index_of(pname, st->param[0].name, sizeof st->param[0], d);
    size_t k = index_of(oname, st->output[0].name, sizeof st->output[0], st->noutputs);
    if (k == st->noutputs) {
      rc = vc_error_set(err, VC_EKEY, on->file, on->line, on->column, "'%s' is no output of study %s", oname,
                        st->name);
      break;
    }
    /* A parameter the study does not vary is reported only when no sign is expected. */
    if (j == d && sign != SIGN_NOT_STATED) {
      rc = vc_error_set(err, VC_EKEY, pn->file, pn->line, pn->column, "'%s' is no parameter of study %s", pname,
                        st->name);
      break;
    }
    if (j < d && seen[j * VC_UQ_MAX_OUTPUTS + k]++) {
      rc = vc_error_set(err, VC_EKEY, p->file, p->line, p->column, "a second pair (%s, %s) of study %s", pname,
                        oname, st->name);
      break;
    }
    if (!res) continue;
    double rho = NAN, lo = NAN, hi = NAN;
    nok = 0;
    for (size_t s = 0; j < d && s < N; s++)
      if (res[s].status == VC_UQ_OK) {
        col[nok] = x[s * d + j];
        y[nok++] = res[s].y[k];
      }
    if (nok >= 2) rc = vc_uq_spearman(col, y, nok, &rho, err);
    if (!rc && nok)
      rc = vc_uq_bootstrap_interval(col, y, nok, st->bootstrap, st->seed, k * VC_UQ_MAX_PARAMS + j, level, &lo, &hi,
                                    err);
    if (rc) break;
    int has = isfinite(lo) && isfinite(hi), pos = has && lo > 0.0, neg = has && hi < 0.0;
    const char *verdict = "not judged";
    if (sign != SIGN_NOT_STATED) {
      int contra = sign == SIGN_PLUS ? neg : sign == SIGN_MINUS ? pos : pos || neg;
      int conf = sign == SIGN_PLUS ? pos : sign == SIGN_MINUS ? neg : 0;
      verdict = contra ? "contradicted" : conf ? "confirmed" : "undetermined";
      c->contradicted += (size_t)contra;
      c->confirmed += (size_t)conf;
      c->judged_with_interval += (size_t)has;
      c->signed_pairs += sign != SIGN_NONE;
      c->signed_with_interval += (size_t)(has && sign != SIGN_NONE);
    }
    vc_table_add_row(tab);
    vc_table_text(tab, 0, st->name);
    vc_table_text(tab, 1, pname);
    vc_table_text(tab, 2, oname);
    vc_table_text(tab, 3, sign_words[sign]);
    vc_table_int(tab, 4, (long long)nok);
    vc_table_num(tab, 5, rho, VC_TABLE_SIG, 6);
    vc_table_num(tab, 6, lo, VC_TABLE_SIG, 6);
    vc_table_num(tab, 7, hi, VC_TABLE_SIG, 6);
    vc_table_text(tab, 8, verdict);
    vc_table_text(tab, 9, basis);
    vc_table_text(tab, 10, src);
  }
  /* Every parameter and output of the study has its expectation. */
  for (size_t j = 0; !rc && j < d; j++)
    for (size_t k = 0; !rc && k < st->noutputs; k++)
      if (!seen[j * VC_UQ_MAX_OUTPUTS + k])
        rc = vc_error_set(err, VC_EKEY, pairs->file, pairs->line, pairs->column,
                          "study %s: no expected direction for (%s, %s)", st->name, st->param[j].name,
                          st->output[k].name);
  free(seen);
  free(y);
  free(col);
  return rc;
}

/* Runs study file path (relative to the tree) with N samples (0: the
 * study's own), writes its files and judges its pairs. */
static int run_study(vc_vrun *run, const char *path, size_t N, double level, const vc_yaml_node *studies,
                     vc_table *tab, tally *c, vc_error *err)
{
  char file[1200], dir[1400];
  snprintf(file, sizeof file, "%s/%s", vc_vrun_root(run), path);
  vc_uq_study *st = malloc(sizeof *st);
  double *x = NULL;
  vc_uq_result *res = NULL;
  int rc = st ? vc_uq_study_load(file, st, err) : vc_error_set(err, VC_ENOMEM, NULL, 0, 0, "out of memory");
  const vc_yaml_node *pairs = NULL;
  if (!rc && !(pairs = pairs_of(studies, st->name)))
    rc = vc_error_set(err, VC_EKEY, studies->file, studies->line, studies->column,
                      "no expected directions for study %s (%s)", st->name, path);
  if (!rc) rc = judge_study(st, NULL, NULL, pairs, level, tab, c, err);
  if (!rc) {
    N = st->samples = N ? N : st->samples;
    vc_vrun_solver(run, &st->scenario);
    if (vc_vrun_quick(run) && st->scenario.duration > QUICK_RUN) {
      st->scenario.duration = QUICK_RUN;
      st->t_from = QUICK_RUN - QUICK_WINDOW;
      st->t_to = QUICK_RUN;
    }
    x = malloc(N * st->nparams * sizeof *x);
    res = malloc(N * sizeof *res);
    if (!x || !res) rc = vc_error_set(err, VC_ENOMEM, NULL, 0, 0, "out of memory");
  }
  if (!rc) rc = vc_uq_sample_values(st, x, err);
  if (!rc) rc = vc_uq_run(st, x, 1, NULL, res, NULL, NULL, NULL, err);
  if (!rc) {
    snprintf(dir, sizeof dir, "%s/%s/%s", vc_vrun_out(run), vc_vrun_test(run)->id, st->name);
    rc = vc_uq_write(st, x, res, dir, err);
  }
  if (!rc) rc = judge_study(st, x, res, pairs, level, tab, c, err);
  for (size_t i = 0; !rc && i < N * st->nparams; i++) {
    const vc_uq_param *p = &st->param[i % st->nparams];
    char name[2 * VC_UQ_NAME + 130];
    snprintf(name, sizeof name, "%s %s", st->name, p->name);
    vc_vrun_domain(run, name, p->unit, p->to_internal, x[i]);
  }
  free(res);
  free(x);
  free(st);
  return rc;
}

int vc_kind_uq_directions(vc_vrun *run, vc_error *err)
{
  static const char *const names[] = {"study", "input", "output", "expected", "n", "rho", "lo", "hi", "verdict",
                                      "basis", "source"};
  static const char *const units[] = {"", "", "", "", "1", "1", "1", "1", "", "", ""};
  const vc_vtest *t = vc_vrun_test(run);
  const vc_vparam *ps = vc_vtest_param(t, "studies"), *pe = vc_vtest_param(t, "expected");
  if (!ps || !pe)
    return vc_error_set(err, VC_EKEY, t->path, t->kind_line, t->kind_column, "kind uq_directions needs the "
                        "parameters 'studies' and 'expected'");
  double level, samples, quick;
  int rc = vc_vrun_num(run, "level", 0.90, &level, err);
  if (!rc) rc = vc_vrun_num(run, "samples", 0.0, &samples, err);
  if (!rc) rc = vc_vrun_num(run, "quick_samples", 8.0, &quick, err);
  if (rc) return rc;
  const vc_vparam *bad = !(level > 0.0 && level < 1.0) ? vc_vtest_param(t, "level")
                         : !(samples == 0.0 || (samples >= 3.0 && samples <= 1e6 && samples == floor(samples)))
                             ? vc_vtest_param(t, "samples")
                         : !(quick >= 3.0 && quick <= 1e6 && quick == floor(quick)) ? vc_vtest_param(t, "quick_samples")
                                                                                      : NULL;
  if (bad)
    return vc_error_set(err, VC_ERANGE, t->path, bad->line, bad->column, "parameter %s: %s", bad->key,
                        !strcmp(bad->key, "level") ? "a coverage in (0, 1)" : "a whole number of samples >= 3");
  char file[1200];
  snprintf(file, sizeof file, "%s/%s", vc_vrun_root(run), pe->text);
  vc_yaml_doc *doc = NULL;
  const vc_yaml_node *studies = NULL;
  rc = vc_yaml_load(file, &doc, err);
  if (!rc) rc = check_expected(vc_yaml_root(doc), &studies, err);
  /* The paths first, so that a bad list is refused before any run. */
  char path[MAX_STUDIES][1024];
  size_t nst = 0;
  for (const char *s = ps->text; !rc && *(s += strspn(s, " \t\n"));) {
    size_t w = strcspn(s, " \t\n");
    if (w >= sizeof path[0] || nst == MAX_STUDIES)
      rc = vc_error_set(err, VC_ERANGE, t->path, ps->line, ps->column, "parameter studies: at most %d paths of "
                        "fewer than %zu characters", MAX_STUDIES, sizeof path[0]);
    else {
      memcpy(path[nst], s, w);
      path[nst++][w] = '\0';
      s += w;
    }
  }
  vc_table tab = {.ncol = 11};
  tally c = {0};
  for (size_t i = 0; !rc && i < nst; i++)
    rc = run_study(run, path[i], (size_t)(vc_vrun_quick(run) ? quick : samples), level, studies, &tab, &c, err);
  vc_yaml_destroy(&doc);
  if (!rc) {
    vc_vrun_events(run, "contradicted", (long)c.judged_with_interval);
    vc_vrun_events(run, "confirmed", (long)c.signed_with_interval);
    rc = vc_vrun_add(run, "contradicted", NAN, NAN, (double)c.contradicted, NULL, 0, err);
  }
  if (!rc)
    rc = vc_vrun_add(run, "confirmed", NAN, NAN, c.signed_pairs ? (double)c.confirmed / (double)c.signed_pairs : NAN,
                     NULL, 0, err);
  char name[96];
  snprintf(name, sizeof name, "%s-pairs.csv", t->id);
  if (!rc) rc = vc_table_write(&tab, vc_vrun_out(run), name, names, units, err);
  vc_table_free(&tab);
  return rc;
}
