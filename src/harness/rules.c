/* rules.c — the acceptance rules, their texts and the agreement metrics of
 * validation tests (see ventcred/vtest.h). Each rule is applied here and
 * nowhere else; its text is generated from the same parameters. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_cdf.h>

#include "ventcred/comparator.h"
#include "ventcred/vtest.h"

static int finite2(double a, double b) { return isfinite(a) && isfinite(b); }

void vc_metrics_compute(const vc_vseries *s, vc_metrics *m)
{
  double se = 0.0, sb = 0.0, ape = 0.0, sy = 0.0, syy = 0.0;
  size_t n = 0, n_ape = 0, n_iv = 0, n_in = 0;
  m->max_err = 0.0;
  for (size_t i = 0; i < s->n; i++) {
    const vc_vpoint *p = &s->pt[i];
    if (finite2(p->lower, p->upper) && isfinite(p->model)) {
      n_iv++;
      n_in += p->model >= p->lower && p->model <= p->upper;
    }
    if (!finite2(p->model, p->y)) continue;
    double e = p->model - p->y;
    n++;
    sb += e;
    se += e * e;
    sy += p->y;
    syy += p->y * p->y;
    m->max_err = fmax(m->max_err, fabs(e));
    if (p->y != 0.0) {
      ape += fabs(e / p->y);
      n_ape++;
    }
  }
  m->n = n;
  m->bias = n ? sb / n : NAN;
  m->rmse = n ? sqrt(se / n) : NAN;
  m->mape = n_ape ? 100.0 * ape / n_ape : NAN;
  if (!n) m->max_err = NAN;
  double sst = n ? syy - sy * sy / n : 0.0;
  m->r2 = n >= 2 && sst > 0.0 ? 1.0 - se / sst : NAN;
  m->share_inside = n_iv ? (double)n_in / n_iv : NAN;
}

static int ascending(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* The order-statistic 95 % interval of the median of the m values x (sorted here). */
static void median_mc95(double *x, size_t m, double *lo, double *hi)
{
  qsort(x, m, sizeof *x, ascending);
  size_t l = 0;
  while (l + 1 <= m / 2 && gsl_cdf_binomial_P((unsigned)l, 0.5, (unsigned)m) <= 0.025) l++;
  if (!l) return;
  *lo = x[l - 1];
  *hi = x[m - l];
}

void vc_vpoint_mc95(const vc_vpoint *p, double *lo, double *hi)
{
  double sum = 0.0, ss = 0.0;
  size_t m = 0;
  *lo = *hi = NAN;
  for (size_t i = 0; i < p->nmember; i++)
    if (isfinite(p->member[i])) {
      sum += p->member[i];
      m++;
    }
  if (m < 2) return;
  if (p->median) {
    double *x = malloc(m * sizeof *x);
    if (!x) return;
    for (size_t i = 0, j = 0; i < p->nmember; i++)
      if (isfinite(p->member[i])) x[j++] = p->member[i];
    median_mc95(x, m, lo, hi);
    free(x);
    return;
  }
  double mean = sum / m;
  for (size_t i = 0; i < p->nmember; i++)
    if (isfinite(p->member[i])) ss += (p->member[i] - mean) * (p->member[i] - mean);
  double h = gsl_cdf_tdist_Pinv(0.975, (double)(m - 1)) * sqrt(ss / (m - 1) / m);
  *lo = mean - h;
  *hi = mean + h;
}

/* " unit" after a number, nothing for the unit "1". */
static const char *sp(const char *unit) { return strcmp(unit, "1") ? " " : ""; }
static const char *un(const char *unit) { return strcmp(unit, "1") ? unit : ""; }

/* Clopper-Pearson bound of a proportion of n at 90 %: upper, the p with
 * P(X <= k) = 0.05; lower (k one less than the count), the p with P(X > k) = 0.05.
 * Bisection on the binomial distribution function, monotone in p. */
static double clopper_pearson(unsigned k, unsigned n, int upper)
{
  double a = 0.0, b = 1.0;
  for (int i = 0; i < 60; i++) {
    double m = 0.5 * (a + b), cdf = gsl_cdf_binomial_P(k, m, n);
    if (upper ? cdf > 0.05 : cdf > 0.95) a = m;
    else b = m;
  }
  return 0.5 * (a + b);
}

/* The interval iv at p, or 0 when the comparator does not define it. */
static int interval_at(vc_iv iv, const vc_vpoint *p, double *lo, double *hi)
{
  switch (iv) {
  case VC_IV_BAND:
    *lo = p->lower;
    *hi = p->upper;
    break;
  case VC_IV_MEAN_CI90:
    if (!(p->n >= 1.0)) return 0;
    *lo = p->y - VC_Z90 * p->sd / sqrt(p->n);
    *hi = p->y + VC_Z90 * p->sd / sqrt(p->n);
    break;
  case VC_IV_REFERENCE_RANGE:
    *lo = p->y - VC_Z90 * p->sd;
    *hi = p->y + VC_Z90 * p->sd;
    break;
  case VC_IV_SAMPLING90: {
    if (!(p->n >= 1.0) || !(p->y >= 0.0 && p->y <= 1.0)) return 0;
    unsigned k = (unsigned)round(p->y * p->n), n = (unsigned)p->n;
    *lo = k > 0 ? clopper_pearson(k - 1, n, 0) : 0.0;
    *hi = k < n ? clopper_pearson(k, n, 1) : 1.0;
    break;
  }
  default: return 0;
  }
  return finite2(*lo, *hi);
}

static const char *iv_text(vc_iv iv)
{
  static const char *const t[VC_IV_COUNT] = {
      "the comparator's 90 % band", "the 90 % CI of the comparator's mean (y -/+ 1.645 SD/sqrt(n))",
      "the comparator's 90 % reference range (y -/+ 1.645 SD)",
      "the 90 % Clopper-Pearson sampling interval of the comparator's proportion"};
  return (unsigned)iv < VC_IV_COUNT ? t[iv] : "?";
}

static void put(char *buf, size_t size, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf, size, fmt, ap);
  va_end(ap);
}

void vc_rule_text(const vc_rule *r, const vc_qoi *q, char *buf, size_t size)
{
  switch (r->kind) {
  case VC_RULE_WITHIN_INTERVAL:
    if (r->limit >= 1.0) put(buf, size, "inside %s at every point", iv_text(r->interval));
    else put(buf, size, "inside %s at >= %g %% of the points", iv_text(r->interval), 100.0 * r->limit);
    break;
  case VC_RULE_MAPE_MAX: put(buf, size, "MAPE <= %g %%", r->limit); break;
  case VC_RULE_ABS_DIFF_MAX:
    put(buf, size, "abs(model - comparator) <= %g%s%s at every point", r->limit, sp(q->unit), un(q->unit));
    break;
  case VC_RULE_REL_DIFF_MAX:
    put(buf, size, "abs(model - comparator) / abs(comparator) <= %g at every point", r->limit);
    break;
  case VC_RULE_INSIDE_IQR: put(buf, size, "inside the comparator's [Q1, Q3] at every point"); break;
  case VC_RULE_BINOMIAL:
    if (r->interval == VC_IV_SAMPLING90) put(buf, size, "the model's proportion inside %s", iv_text(r->interval));
    else
      put(buf, size, "share of cohort members inside %s not below %g (one-sided binomial test, alpha %g)",
          iv_text(r->interval), r->limit, r->alpha);
    break;
  case VC_RULE_TREND:
    put(buf, size, "the model %s with x%s", r->sign > 0 ? "rises" : r->sign < 0 ? "falls" : "changes",
        r->sign ? "" : " in the comparator's direction");
    break;
  case VC_RULE_JUSTIFIED: put(buf, size, "justified: %s", r->text); break;
  default: put(buf, size, "?"); break;
  }
}

void vc_rule_set_text(const vc_rule_set *s, const vc_qoi *q, char *buf, size_t size)
{
  size_t len = 0;
  buf[0] = '\0';
  if (s->n > 1) len = (size_t)snprintf(buf, size, "%s ", s->any ? "any of:" : "all of:");
  for (size_t i = 0; i < s->n && len < size; i++) {
    char t[512];
    vc_rule_text(&s->rule[i], q, t, sizeof t);
    if (s->n == 1) len += (size_t)snprintf(buf + len, size - len, "%s", t);
    else len += (size_t)snprintf(buf + len, size - len, "%s(%c) %s", i ? "; " : "", (int)('a' + i), t);
  }
}

static void set_out(vc_outcome *o, vc_verdict v, double value, const char *fmt, ...)
{
  va_list ap;
  o->verdict = v;
  o->value = value;
  o->branch = -1;
  va_start(ap, fmt);
  vsnprintf(o->reason, sizeof o->reason, fmt, ap);
  va_end(ap);
}

/* Appends to o's reason the cohort mean (or median) with its 95 % Monte Carlo interval
 * at the point nearest to leaving the interval iv (or farthest outside). */
static void worst_mean(vc_iv iv, const vc_qoi *q, const vc_vseries *s, vc_outcome *o)
{
  size_t w = 0;
  double excess = -INFINITY, lo = NAN, hi = NAN;
  for (size_t i = 0; i < s->n; i++) {
    double a, b;
    if (!interval_at(iv, &s->pt[i], &a, &b)) continue;
    double e = isfinite(s->pt[i].model) ? fmax(a - s->pt[i].model, s->pt[i].model - b) / (b - a) : INFINITY;
    if (e > excess) {
      excess = e;
      w = i;
      lo = a;
      hi = b;
    }
  }
  double ml, mh;
  vc_vpoint_mc95(&s->pt[w], &ml, &mh);
  size_t len = strlen(o->reason);
  snprintf(o->reason + len, sizeof o->reason - len, "; nearest the edge: cohort %s %.4g%s%s (95 %% MC %.4g to "
           "%.4g) against [%.4g, %.4g]", s->pt[w].median ? "median" : "mean", s->pt[w].model / q->scale, sp(q->unit), un(q->unit), ml / q->scale,
           mh / q->scale, lo / q->scale, hi / q->scale);
}

/* The share of members inside the interval at each point, tested against the coverage. */
static void binomial_members(const vc_rule *r, const vc_vseries *s, vc_outcome *o)
{
  double pmin = 1.0, share_min = 1.0;
  size_t bad = 0, judged = 0;
  for (size_t i = 0; i < s->n; i++) {
    const vc_vpoint *p = &s->pt[i];
    double lo, hi;
    if (!p->nmember || !interval_at(r->interval, p, &lo, &hi)) continue;
    unsigned k = 0, m = (unsigned)p->nmember;
    for (size_t j = 0; j < p->nmember; j++) k += p->member[j] >= lo && p->member[j] <= hi;
    double pv = gsl_cdf_binomial_P(k, r->limit, m);
    judged++;
    pmin = fmin(pmin, pv);
    share_min = fmin(share_min, (double)k / m);
    bad += pv < r->alpha;
  }
  if (!judged) {
    set_out(o, VC_VERDICT_FAIL, NAN, "no point has cohort members and %s", iv_text(r->interval));
    return;
  }
  set_out(o, bad ? VC_VERDICT_FAIL : VC_VERDICT_PASS, share_min,
          "smallest share inside %.3f, smallest p-value %.3g against %g at %zu of %zu points (alpha %g)", share_min,
          pmin, r->limit, bad, judged, r->alpha);
}

static void apply(const vc_rule *r, const vc_qoi *q, const vc_vseries *s, vc_outcome *o);

void vc_rule_apply(const vc_rule *r, const vc_qoi *q, const vc_vseries *s, vc_outcome *o)
{
  apply(r, q, s, o);
  size_t members = s->n ? s->pt[0].nmember : 0;
  if (s->excluded < 0 || (!members && !s->excluded) || o->verdict == VC_VERDICT_JUSTIFIED) return;
  size_t len = strlen(o->reason);
  snprintf(o->reason + len, sizeof o->reason - len, " [%zu members, %ld excluded: screened out or failed]",
           members, s->excluded);
}

static void apply(const vc_rule *r, const vc_qoi *q, const vc_vseries *s, vc_outcome *o)
{
  vc_metrics m;
  vc_metrics_compute(s, &m);
  if (q->events && s->events == 0) {
    set_out(o, VC_VERDICT_FAIL, NAN, "the model produced no events: a proportion of none is no agreement");
    return;
  }
  if (r->kind == VC_RULE_JUSTIFIED) {
    set_out(o, VC_VERDICT_JUSTIFIED, NAN, "justified, not compared: %s", r->text);
    return;
  }
  int needs_cohort = (r->kind == VC_RULE_WITHIN_INTERVAL || r->kind == VC_RULE_BINOMIAL) &&
                     (r->interval == VC_IV_MEAN_CI90 || r->interval == VC_IV_REFERENCE_RANGE);
  if (needs_cohort && s->population != VC_POP_COHORT) {
    set_out(o, VC_VERDICT_NOT_COMPARABLE, NAN, "not comparable: needs a cohort (%s judges a population, not one "
            "nominal patient)", iv_text(r->interval));
    return;
  }
  if (!s->n) {
    set_out(o, VC_VERDICT_FAIL, NAN, "no compared points");
    return;
  }
  switch (r->kind) {
  case VC_RULE_WITHIN_INTERVAL:
  case VC_RULE_INSIDE_IQR: {
    vc_iv iv = r->kind == VC_RULE_INSIDE_IQR ? VC_IV_BAND : r->interval;
    size_t in = 0, judged = 0;
    for (size_t i = 0; i < s->n; i++) {
      const vc_vpoint *p = &s->pt[i];
      double lo, hi;
      if (!interval_at(iv, p, &lo, &hi)) continue;
      judged++;
      in += p->model >= lo && p->model <= hi;
    }
    if (judged < s->n) {
      set_out(o, VC_VERDICT_FAIL, NAN, "the comparator defines %s at %zu of %zu points", iv_text(iv), judged, s->n);
      return;
    }
    double share = (double)in / judged, need = r->kind == VC_RULE_INSIDE_IQR ? 1.0 : r->limit;
    set_out(o, share >= need ? VC_VERDICT_PASS : VC_VERDICT_FAIL, share, "%zu of %zu points inside (share %.3f, "
            "needed %g)", in, judged, share, need);
    if (s->pt[0].nmember) worst_mean(iv, q, s, o);
    return;
  }
  case VC_RULE_MAPE_MAX:
    if (!isfinite(m.mape)) set_out(o, VC_VERDICT_FAIL, NAN, "MAPE undefined (no point with a non-zero comparator)");
    else
      set_out(o, m.mape <= r->limit ? VC_VERDICT_PASS : VC_VERDICT_FAIL, m.mape, "MAPE %.2f %% (limit %g %%)", m.mape,
              r->limit);
    return;
  case VC_RULE_ABS_DIFF_MAX:
  case VC_RULE_REL_DIFF_MAX: {
    double worst = 0.0;
    size_t used = 0;
    for (size_t i = 0; i < s->n; i++) {
      const vc_vpoint *p = &s->pt[i];
      if (!finite2(p->model, p->y)) continue;
      double d = fabs(p->model - p->y);
      if (r->kind == VC_RULE_REL_DIFF_MAX) {
        if (p->y == 0.0) continue;
        d /= fabs(p->y);
      } else
        d /= q->scale;
      worst = fmax(worst, d);
      used++;
    }
    if (used < s->n) {
      set_out(o, VC_VERDICT_FAIL, NAN, "%zu of %zu points have no finite difference", s->n - used, s->n);
      return;
    }
    const char *u = r->kind == VC_RULE_REL_DIFF_MAX ? "(relative)" : q->unit;
    set_out(o, worst <= r->limit ? VC_VERDICT_PASS : VC_VERDICT_FAIL, worst, "largest difference %.4g%s%s (limit "
            "%g%s%s)", worst, sp(u), un(u), r->limit, sp(u), un(u));
    return;
  }
  case VC_RULE_BINOMIAL:
    if (r->interval == VC_IV_REFERENCE_RANGE) {
      binomial_members(r, s, o);
      return;
    }
    {
      size_t in = 0, judged = 0;
      for (size_t i = 0; i < s->n; i++) {
        double lo, hi;
        if (!interval_at(r->interval, &s->pt[i], &lo, &hi)) continue;
        judged++;
        in += s->pt[i].model >= lo && s->pt[i].model <= hi;
      }
      if (judged < s->n)
        set_out(o, VC_VERDICT_FAIL, NAN, "the comparator defines no proportion of n at %zu of %zu points",
                s->n - judged, s->n);
      else
        set_out(o, in == judged ? VC_VERDICT_PASS : VC_VERDICT_FAIL, (double)in / judged,
                "%zu of %zu proportions inside their sampling interval", in, judged);
      return;
    }
  case VC_RULE_TREND: {
    double sx = 0, sm = 0, sy = 0, sxx = 0, sxm = 0, sxy = 0;
    size_t n = 0;
    for (size_t i = 0; i < s->n; i++) {
      const vc_vpoint *p = &s->pt[i];
      if (!isfinite(p->x) || !isfinite(p->model)) continue;
      double y = isfinite(p->y) ? p->y : 0.0;
      n++;
      sx += p->x;
      sm += p->model;
      sy += y;
      sxx += p->x * p->x;
      sxm += p->x * p->model;
      sxy += p->x * y;
    }
    double d = n * sxx - sx * sx;
    if (n < 2 || !(d > 0.0)) {
      set_out(o, VC_VERDICT_FAIL, NAN, "a trend needs two or more distinct settings");
      return;
    }
    double slope = (n * sxm - sx * sm) / d, cslope = (n * sxy - sx * sy) / d;
    int want = r->sign ? r->sign : (cslope > 0.0) - (cslope < 0.0), got = (slope > 0.0) - (slope < 0.0);
    set_out(o, want && got == want ? VC_VERDICT_PASS : VC_VERDICT_FAIL, slope,
            "model slope %.4g per unit of x, expected %s", slope, want > 0 ? "rising" : want < 0 ? "falling" :
            "a direction (the comparator has none)");
    return;
  }
  default: set_out(o, VC_VERDICT_FAIL, NAN, "unknown rule"); return;
  }
}

void vc_rule_set_apply(const vc_rule_set *set, const vc_qoi *q, const vc_vseries *s, vc_outcome *out)
{
  vc_outcome o[VC_VTEST_MAX_RULES];
  int best = -1, worst = -1;
  for (size_t i = 0; i < set->n; i++) {
    vc_rule_apply(&set->rule[i], q, s, &o[i]);
    if (best < 0 || o[i].verdict < o[best].verdict) best = (int)i;
    if (worst < 0 || o[i].verdict > o[worst].verdict) worst = (int)i;
  }
  /* The verdicts are ordered PASS, JUSTIFIED, ..., FAIL: either/or takes the best. */
  int pick = set->any ? best : worst;
  *out = o[pick];
  out->branch = set->n > 1 ? pick : -1;
  size_t len = 0;
  out->reason[0] = '\0';
  for (size_t i = 0; i < set->n && len < sizeof out->reason; i++)
    len += (size_t)snprintf(out->reason + len, sizeof out->reason - len, "%s%s(%c) %s: %.230s", i ? "; " : "",
                            (int)i == pick && set->n > 1 ? "decided by " : "", (int)('a' + i),
                            vc_verdict_name(o[i].verdict), o[i].reason);
}
