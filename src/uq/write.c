/* write.c — the result files of a study (vc_uq_write, ventcred/uq.h).
 *
 * Statistics use the samples with status ok; failed and implausible ones are
 * listed in failures.csv with their reason and counted in summary.csv and
 * summary.json. Intervals are 95 %. The report uses the Fisher-z interval
 * with the Bonett–Wright variance for ρ; the bootstrap interval is written
 * beside it as a check that does not assume the large-sample form.
 * Convergence: every estimate over the first N/8, N/4, N/2 and N samples
 * (by index). Numbers are written with %.10g (nan where undefined; JSON null).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_histogram.h>

#include "ventcred/atomic.h"
#include "ventcred/table.h"
#include "ventcred/uq.h"
#include "internal.h"

#define NBINS 20

static int nomem(vc_error *err) { return vc_error_set(err, VC_ENOMEM, NULL, 0, 0, "out of memory"); }

/* %.10g, with "nan" for every NaN (printf may write "-nan"). */
static const char *num(double v, char buf[32])
{
  if (isnan(v)) return "nan";
  snprintf(buf, 32, "%.10g", v);
  return buf;
}

static void put(FILE *fp, double v)
{
  char b[32];
  fputs(num(v, b), fp);
}

static void put_est(FILE *fp, const vc_uq_estimate *e)
{
  fputc(',', fp);
  put(fp, e->value);
  fputc(',', fp);
  put(fp, e->lo);
  fputc(',', fp);
  put(fp, e->hi);
}

void vc_uq_put_cell(FILE *fp, const char *s)
{
  if (!strpbrk(s, ",\"\n")) {
    fputs(s, fp);
    return;
  }
  fputc('"', fp);
  for (; *s; s++) {
    if (*s == '"') fputc('"', fp);
    fputc(*s, fp);
  }
  fputc('"', fp);
}

/* ",name [unit]" as one CSV cell. */
static void put_header(FILE *fp, const char *name, const char *unit)
{
  char cell[2 * VC_UQ_NAME + 4];
  snprintf(cell, sizeof cell, "%s [%s]", name, unit);
  fputc(',', fp);
  vc_uq_put_cell(fp, cell);
}

/* "output,parameter," as CSV cells. */
static void put_pair(FILE *fp, const char *output, const char *param)
{
  vc_uq_put_cell(fp, output);
  fputc(',', fp);
  vc_uq_put_cell(fp, param);
  fputc(',', fp);
}

void vc_uq_put_quoted(FILE *fp, const char *s)
{
  fputc('"', fp);
  for (; *s; s++) {
    unsigned char c = (unsigned char)*s;
    if (c == '"' || c == '\\') fprintf(fp, "\\%c", c);
    else if (c < 0x20) fprintf(fp, "\\u%04x", c);
    else fputc(c, fp);
  }
  fputc('"', fp);
}

static void put_json(FILE *fp, double v)
{
  if (isfinite(v)) put(fp, v);
  else fputs("null", fp);
}

static int open_in(vc_afile *f, const char *dir, const char *name, vc_error *err)
{
  char path[1024];
  if (snprintf(path, sizeof path, "%s/%s", dir, name) >= (int)sizeof path)
    return vc_error_set(err, VC_EIO, NULL, 0, 0, "the output path '%.60s...' is too long", dir);
  return vc_afile_open(f, path, err);
}

static int finish(vc_afile *f, vc_error *err)
{
  if (ferror(f->fp)) {
    vc_afile_abort(f);
    return vc_error_set(err, VC_EIO, f->path, 0, 0, "cannot write");
  }
  return vc_afile_commit(f, err);
}

/* Data shared by the writers: per output the ok values, and the matching rows
 * of the design, for the first n samples. */
typedef struct ens {
  const vc_uq_study *st;
  const double *x;
  const vc_uq_result *res;
  size_t n, nok;
  double *xs; /* nok × nparams */
  double *ys; /* noutputs × nok */
} ens;

static void select_ok(ens *e, size_t n)
{
  const vc_uq_study *st = e->st;
  e->n = n;
  e->nok = 0;
  for (size_t i = 0; i < n; i++) {
    if (e->res[i].status != VC_UQ_OK) continue;
    memcpy(e->xs + e->nok * st->nparams, e->x + i * st->nparams, st->nparams * sizeof *e->xs);
    for (size_t k = 0; k < st->noutputs; k++) e->ys[k * st->samples + e->nok] = e->res[i].y[k];
    e->nok++;
  }
}

static void column(const ens *e, size_t j, double *col)
{
  for (size_t i = 0; i < e->nok; i++) col[i] = e->xs[i * e->st->nparams + j];
}

static const char *const status_word[] = {"ok", "failed", "implausible"};

static int write_design(const ens *e, const char *dir, vc_error *err)
{
  const vc_uq_study *st = e->st;
  vc_afile f;
  int rc = open_in(&f, dir, "design.csv", err);
  if (rc) return rc;
  fputs("index", f.fp);
  for (size_t j = 0; j < st->nparams; j++) put_header(f.fp, st->param[j].name, st->param[j].unit);
  fputc('\n', f.fp);
  for (size_t i = 0; i < st->samples; i++) {
    fprintf(f.fp, "%zu", i);
    for (size_t j = 0; j < st->nparams; j++) {
      fputc(',', f.fp);
      put(f.fp, e->x[i * st->nparams + j] / st->param[j].to_internal);
    }
    fputc('\n', f.fp);
  }
  return finish(&f, err);
}

static int write_outputs(const ens *e, const char *dir, vc_error *err)
{
  const vc_uq_study *st = e->st;
  vc_afile f, g;
  int rc = open_in(&f, dir, "outputs.csv", err);
  if (rc) return rc;
  if ((rc = open_in(&g, dir, "failures.csv", err))) {
    vc_afile_abort(&f);
    return rc;
  }
  fputs("index,status", f.fp);
  for (size_t k = 0; k < st->noutputs; k++) put_header(f.fp, st->output[k].name, st->output[k].unit);
  fputc('\n', f.fp);
  fputs("index,status,reason\n", g.fp);
  for (size_t i = 0; i < st->samples; i++) {
    const vc_uq_result *r = &e->res[i];
    fprintf(f.fp, "%zu,%s", i, status_word[r->status]);
    for (size_t k = 0; k < st->noutputs; k++) {
      fputc(',', f.fp);
      put(f.fp, r->y[k]);
    }
    fputc('\n', f.fp);
    if (r->status != VC_UQ_OK) {
      fprintf(g.fp, "%zu,%s,", i, status_word[r->status]);
      vc_uq_put_cell(g.fp, r->reason);
      fputc('\n', g.fp);
    }
  }
  rc = finish(&f, err);
  if (rc) {
    vc_afile_abort(&g);
    return rc;
  }
  return finish(&g, err);
}

static int write_summary(const ens *e, const vc_uq_summary *s, const char *dir, vc_error *err)
{
  const vc_uq_study *st = e->st;
  vc_afile f;
  int rc = open_in(&f, dir, "summary.csv", err);
  if (rc) return rc;
  fputs("output,unit,n_ok,mean,mean_low,mean_high,sd,sd_low,sd_high,p5,p5_low,p5_high,p50,p50_low,p50_high,"
        "p95,p95_low,p95_high\n",
        f.fp);
  for (size_t k = 0; k < st->noutputs; k++) {
    put_pair(f.fp, st->output[k].name, st->output[k].unit);
    fprintf(f.fp, "%zu", s[k].n);
    put_est(f.fp, &s[k].mean);
    put_est(f.fp, &s[k].sd);
    put_est(f.fp, &s[k].p5);
    put_est(f.fp, &s[k].p50);
    put_est(f.fp, &s[k].p95);
    fputc('\n', f.fp);
  }
  return finish(&f, err);
}

static int write_histogram(const ens *e, const char *dir, vc_error *err)
{
  const vc_uq_study *st = e->st;
  vc_afile f;
  gsl_histogram *h = gsl_histogram_alloc(NBINS);
  if (!h) return nomem(err);
  int rc = open_in(&f, dir, "histogram.csv", err);
  if (rc) {
    gsl_histogram_free(h);
    return rc;
  }
  fputs("output,unit,bin,low,high,count\n", f.fp);
  for (size_t k = 0; k < st->noutputs && e->nok > 0; k++) {
    const double *y = e->ys + k * st->samples;
    double lo = y[0], hi = y[0];
    for (size_t i = 1; i < e->nok; i++) {
      if (y[i] < lo) lo = y[i];
      if (y[i] > hi) hi = y[i];
    }
    if (!(hi > lo)) hi = lo + (lo != 0.0 ? fabs(lo) * 1e-6 : 1e-12); /* a constant output: one occupied bin */
    double w = (hi - lo) / NBINS;
    gsl_histogram_set_ranges_uniform(h, lo, hi + 1e-9 * w); /* upper edge is open in GSL */
    for (size_t i = 0; i < e->nok; i++) gsl_histogram_increment(h, y[i]);
    for (size_t b = 0; b < NBINS; b++) {
      double a, z;
      gsl_histogram_get_range(h, b, &a, &z);
      put_pair(f.fp, st->output[k].name, st->output[k].unit);
      fprintf(f.fp, "%zu,", b);
      put(f.fp, a);
      fputc(',', f.fp);
      put(f.fp, z);
      fprintf(f.fp, ",%.0f\n", gsl_histogram_get(h, b));
    }
  }
  gsl_histogram_free(h);
  return finish(&f, err);
}

typedef struct corr {
  double rho, p, lo, hi, blo, bhi;
} corr;

/* Spearman ρ (with bootstrap when boot) and PRCC of every output with every
 * parameter over the selected samples; sp and pr are noutputs × nparams. */
static int correlations(const ens *e, int boot, corr *sp, corr *pr, vc_error *err)
{
  const vc_uq_study *st = e->st;
  size_t d = st->nparams, n = e->nok;
  double *col = malloc((n ? n : 1) * sizeof *col), *prcc = malloc(d * sizeof *prcc);
  int rc = col && prcc ? 0 : nomem(err);
  for (size_t k = 0; !rc && k < st->noutputs; k++) {
    const double *y = e->ys + k * st->samples;
    for (size_t j = 0; !rc && j < d; j++) {
      corr *c = &sp[k * d + j];
      column(e, j, col);
      c->rho = NAN;
      if (n >= 2) rc = vc_uq_spearman(col, y, n, &c->rho, err);
      c->p = vc_uq_corr_p(c->rho, n, 0);
      vc_uq_fisher_ci(c->rho, n, 0, &c->lo, &c->hi);
      c->blo = c->bhi = NAN;
      if (!rc && boot) rc = vc_uq_bootstrap_ci(col, y, n, st->bootstrap, st->seed, k * VC_UQ_MAX_PARAMS + j, &c->blo,
                                               &c->bhi, err);
    }
    if (!rc && pr) rc = vc_uq_prcc(e->xs, y, n, d, prcc, err);
    for (size_t j = 0; !rc && pr && j < d; j++) {
      corr *c = &pr[k * d + j];
      c->rho = prcc[j];
      c->p = vc_uq_corr_p(c->rho, n, d - 1);
      vc_uq_fisher_ci(c->rho, n, d - 1, &c->lo, &c->hi);
      c->blo = c->bhi = NAN;
    }
  }
  free(prcc);
  free(col);
  return rc;
}

static int write_corr(const ens *e, const corr *c, const char *dir, const char *name, int boot, vc_error *err)
{
  const vc_uq_study *st = e->st;
  vc_afile f;
  int rc = open_in(&f, dir, name, err);
  if (rc) return rc;
  fputs(boot ? "output,parameter,n,rho,p,fisher_low,fisher_high,bootstrap_low,bootstrap_high\n"
             : "output,parameter,n,prcc,p,fisher_low,fisher_high\n",
        f.fp);
  for (size_t k = 0; k < st->noutputs; k++)
    for (size_t j = 0; j < st->nparams; j++) {
      const corr *q = &c[k * st->nparams + j];
      double v[] = {q->rho, q->p, q->lo, q->hi, q->blo, q->bhi};
      put_pair(f.fp, st->output[k].name, st->param[j].name);
      fprintf(f.fp, "%zu", e->nok);
      for (size_t m = 0; m < (boot ? 6u : 4u); m++) {
        fputc(',', f.fp);
        put(f.fp, v[m]);
      }
      fputc('\n', f.fp);
    }
  return finish(&f, err);
}

static int summaries(const ens *e, vc_uq_summary *s, vc_error *err)
{
  int rc = 0;
  for (size_t k = 0; !rc && k < e->st->noutputs; k++) rc = vc_uq_summarize(e->ys + k * e->st->samples, e->nok, &s[k], err);
  return rc;
}

static int write_convergence(ens *e, corr *sp, const char *dir, vc_error *err)
{
  const vc_uq_study *st = e->st;
  static const char *const stat_name[] = {"mean", "sd", "p5", "p50", "p95"};
  vc_uq_summary s[VC_UQ_MAX_OUTPUTS];
  vc_afile f;
  int rc = open_in(&f, dir, "convergence.csv", err);
  if (rc) return rc;
  fputs("n_samples,n_ok,output,statistic,parameter,value,ci_low,ci_high\n", f.fp);
  size_t last = 0;
  for (int q = 8; !rc && q >= 1; q /= 2) {
    size_t n = st->samples / (size_t)q;
    if (n == 0 || n == last) continue;
    last = n;
    select_ok(e, n);
    if ((rc = summaries(e, s, err)) || (rc = correlations(e, 0, sp, NULL, err))) break;
    for (size_t k = 0; k < st->noutputs; k++) {
      const vc_uq_estimate *est[] = {&s[k].mean, &s[k].sd, &s[k].p5, &s[k].p50, &s[k].p95};
      for (size_t m = 0; m < 5; m++) {
        fprintf(f.fp, "%zu,%zu,", n, e->nok);
        put_pair(f.fp, st->output[k].name, stat_name[m]);
        put_est(f.fp, est[m]);
        fputc('\n', f.fp);
      }
      for (size_t j = 0; j < st->nparams; j++) {
        const corr *c = &sp[k * st->nparams + j];
        fprintf(f.fp, "%zu,%zu,", n, e->nok);
        put_pair(f.fp, st->output[k].name, "spearman");
        vc_uq_put_cell(f.fp, st->param[j].name);
        fputc(',', f.fp);
        put(f.fp, c->rho);
        fputc(',', f.fp);
        put(f.fp, c->lo);
        fputc(',', f.fp);
        put(f.fp, c->hi);
        fputc('\n', f.fp);
      }
    }
  }
  if (rc) {
    vc_afile_abort(&f);
    return rc;
  }
  return finish(&f, err);
}

static void json_est(FILE *fp, const char *name, const vc_uq_estimate *e, int comma)
{
  fprintf(fp, "\"%s\": {\"value\": ", name);
  put_json(fp, e->value);
  fputs(", \"low\": ", fp);
  put_json(fp, e->lo);
  fputs(", \"high\": ", fp);
  put_json(fp, e->hi);
  fprintf(fp, "}%s", comma ? ", " : "");
}

static int write_json(const ens *e, const vc_uq_summary *s, const corr *sp, const corr *pr, const char *dir,
                      vc_error *err)
{
  const vc_uq_study *st = e->st;
  static const char *const dist_name[] = {"normal", "lognormal", "uniform"};
  size_t nfail = 0, nimp = 0;
  for (size_t i = 0; i < st->samples; i++) {
    nfail += e->res[i].status == VC_UQ_FAILED;
    nimp += e->res[i].status == VC_UQ_IMPLAUSIBLE;
  }
  vc_afile f;
  int rc = open_in(&f, dir, "summary.json", err);
  if (rc) return rc;
  FILE *fp = f.fp;
  fputs("{\n  \"study\": ", fp);
  vc_uq_put_quoted(fp, st->name);
  fprintf(fp, ",\n  \"study_sha256\": \"%s\",\n  \"design\": \"%s\",\n  \"samples\": %zu,\n  \"seed\": %llu,\n",
          st->digest, st->design == VC_DESIGN_LHS ? "lhs" : "mc", st->samples, (unsigned long long)st->seed);
  fprintf(fp, "  \"window_s\": [");
  put_json(fp, st->t_from);
  fputs(", ", fp);
  put_json(fp, st->t_to);
  fprintf(fp, "],\n  \"ok\": %zu,\n  \"failed\": %zu,\n  \"implausible\": %zu,\n", e->nok, nfail, nimp);
  fputs("  \"interval\": \"95 %; rho by Fisher z with the Bonett-Wright variance (1 + rho^2/2)/(n - 3) "
        "(the one the report uses), bootstrap percentile beside it\",\n  \"parameters\": [\n",
        fp);
  for (size_t j = 0; j < st->nparams; j++) {
    const vc_uq_param *p = &st->param[j];
    fputs("    {\"name\": ", fp);
    vc_uq_put_quoted(fp, p->name);
    fprintf(fp, ", \"distribution\": \"%s\", \"unit\": ", dist_name[p->dist.kind]);
    vc_uq_put_quoted(fp, p->unit);
    fputs(", \"mean\": ", fp);
    put_json(fp, p->dist.mean / p->to_internal);
    fputs(", \"sd\": ", fp);
    put_json(fp, p->dist.sd / p->to_internal);
    fputs(", \"lower\": ", fp);
    put_json(fp, p->dist.lower / p->to_internal);
    fputs(", \"upper\": ", fp);
    put_json(fp, p->dist.upper / p->to_internal);
    fputs(", \"source\": ", fp);
    vc_uq_put_quoted(fp, p->source);
    fprintf(fp, "}%s\n", j + 1 < st->nparams ? "," : "");
  }
  fputs("  ],\n  \"unused\": [\n", fp);
  for (size_t j = 0; j < st->nunused; j++) {
    fputs("    {\"name\": ", fp);
    vc_uq_put_quoted(fp, st->unused[j].name);
    fputs(", \"reason\": ", fp);
    vc_uq_put_quoted(fp, st->unused[j].reason);
    fprintf(fp, "}%s\n", j + 1 < st->nunused ? "," : "");
  }
  fputs("  ],\n  \"screen\": [\n", fp);
  for (size_t j = 0; j < st->nscreen; j++) {
    const vc_uq_screen *r = &st->screen[j];
    static const char *const q[] = {"vt_insp", "vt_exp", "rr", "etco2"};
    fprintf(fp, "    {\"measure\": \"%s\", \"min\": ", q[r->kind]);
    put_json(fp, r->min / r->to_internal);
    fputs(", \"max\": ", fp);
    put_json(fp, r->max / r->to_internal);
    fputs(", \"unit\": ", fp);
    vc_uq_put_quoted(fp, r->unit);
    fputs(", \"source\": ", fp);
    vc_uq_put_quoted(fp, r->source);
    fprintf(fp, "}%s\n", j + 1 < st->nscreen ? "," : "");
  }
  fputs("  ],\n  \"outputs\": [\n", fp);
  for (size_t k = 0; k < st->noutputs; k++) {
    fputs("    {\"name\": ", fp);
    vc_uq_put_quoted(fp, st->output[k].name);
    fputs(", \"unit\": ", fp);
    vc_uq_put_quoted(fp, st->output[k].unit);
    fprintf(fp, ", \"n\": %zu, ", s[k].n);
    json_est(fp, "mean", &s[k].mean, 1);
    json_est(fp, "sd", &s[k].sd, 1);
    json_est(fp, "p5", &s[k].p5, 1);
    json_est(fp, "p50", &s[k].p50, 1);
    json_est(fp, "p95", &s[k].p95, 1);
    fputs("\"spearman\": [", fp);
    for (size_t j = 0; j < st->nparams; j++) {
      const corr *c = &sp[k * st->nparams + j], *r = &pr[k * st->nparams + j];
      fputs("\n      {\"parameter\": ", fp);
      vc_uq_put_quoted(fp, st->param[j].name);
      fputs(", \"rho\": ", fp);
      put_json(fp, c->rho);
      fputs(", \"p\": ", fp);
      put_json(fp, c->p);
      fputs(", \"fisher\": [", fp);
      put_json(fp, c->lo);
      fputs(", ", fp);
      put_json(fp, c->hi);
      fputs("], \"bootstrap\": [", fp);
      put_json(fp, c->blo);
      fputs(", ", fp);
      put_json(fp, c->bhi);
      fputs("], \"prcc\": ", fp);
      put_json(fp, r->rho);
      fprintf(fp, "}%s", j + 1 < st->nparams ? "," : "");
    }
    fprintf(fp, "]}%s\n", k + 1 < st->noutputs ? "," : "");
  }
  fputs("  ]\n}\n", fp);
  return finish(&f, err);
}

int vc_uq_write(const vc_uq_study *st, const double *x, const vc_uq_result *res, const char *dir, vc_error *err)
{
  size_t d = st->nparams, K = st->noutputs;
  ens e = {.st = st, .x = x, .res = res};
  e.xs = malloc(st->samples * d * sizeof *e.xs);
  e.ys = malloc(st->samples * K * sizeof *e.ys);
  corr *sp = malloc(K * d * sizeof *sp), *pr = malloc(K * d * sizeof *pr);
  vc_uq_summary s[VC_UQ_MAX_OUTPUTS];
  int rc = e.xs && e.ys && sp && pr ? 0 : nomem(err);
  if (!rc) rc = vc_make_dir(dir, err);
  if (!rc) rc = write_design(&e, dir, err);
  if (!rc) rc = write_outputs(&e, dir, err);
  if (!rc) rc = write_convergence(&e, sp, dir, err);
  if (!rc) select_ok(&e, st->samples);
  if (!rc) rc = summaries(&e, s, err);
  if (!rc) rc = write_summary(&e, s, dir, err);
  if (!rc) rc = write_histogram(&e, dir, err);
  if (!rc) rc = correlations(&e, 1, sp, pr, err);
  if (!rc) rc = write_corr(&e, sp, dir, "spearman.csv", 1, err);
  if (!rc) rc = write_corr(&e, pr, dir, "prcc.csv", 0, err);
  if (!rc) rc = write_json(&e, s, sp, pr, dir, err);
  free(pr);
  free(sp);
  free(e.ys);
  free(e.xs);
  return rc;
}
