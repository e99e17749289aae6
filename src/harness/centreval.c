/* centreval.c — the measurement kinds of the respiratory centre:
 * centre_steps (V-3) and ps_sweep (V-5).
 *
 * Patient: scenario file 1 of the definition with its respiratory centre
 * (effort 'centre'), through the ventilator of scenario file 2.
 * centre_steps, time courses (Reynolds 1972/73, digitised by BioGears;
 *   comparators/reynolds1972): the patient breathes through a mouthpiece
 *   (a ventilator file without support, tube or PEEP) the BioGears
 *   protocols — hypercapnia: air 150 s, then FiCO2 3, 5, 6, 7 % for 1500 s
 *   each with 1050 s of air between and 900 s after; hypoxia: air 300 s,
 *   then FiO2 0.09, 0.08, 0.07 for 600 s each with 1200 s of air after each.
 *   The model's VE, RR and VT at time t are the sums over the breaths (flow
 *   segmentation, breaths.h) starting in [t − 30 s, t + 30 s): VE = ΣVT/1 min,
 *   RR = count/1 min, VT = VE/RR. Each digitised point is compared at model
 *   time x − D_k, D_k the shift of its step from the comparators' alignment
 *   rule (vc_v3_shift on the ventilation curve, 300 s look-back, rise
 *   > 1 L/min). QoIs "<protocol> VE|RR|VT".
 * centre_steps, steady CO2 response (Int J Sports Exerc Med 1:014): VE at
 *   steady state at each FiCO2 of the comparator: the settle phase (sim.h
 *   vc_settle) at that FiCO2, then VE over the steady_window s (300) that
 *   follow it; where the phase did not converge, over the last
 *   steady_window s of steady_duration s (1800). QoI "steady VE".
 * ps_sweep (Ann Intensive Care 2023, Table 1; comparators/annicu2023): PS at
 *   the table's steps (parameter ps, cmH2O) over PEEP (parameter peep, 7.8
 *   cmH2O). With parameter clinical_ps (cmH2O) the patient is first settled
 *   (sim.h vc_settle) at his clinical PS, and each step starts from that
 *   state and runs duration s (600), as the comparator's patients were
 *   stepped from their clinical PS; a cohort spec that samples
 *   settings.p_insp (each member's clinical PS) shifts the table's steps by
 *   the member's PS minus clinical_ps (at least 0). Without clinical_ps each
 *   step is settled by itself and runs 'average' s, or duration s where the
 *   settle phase did not converge. VT, RR and MV are means over the breaths
 *   of the run's last 'average' s (240). Then, as the comparator measured:
 *   Pplat by end-inspiratory occlusions (pplat_hold s, 0.5; breaths.h
 *   Pplat_hold, the effort present at the hold included) and P0.1 by
 *   end-expiratory occlusions (p01_hold s, 3): Paw(onset + 0.1 s) − Paw(onset)
 *   at each neural onset inside an occlusion (negative, as published);
 *   'holds' (4) of each, hold_gap s (20) apart. The model's elastic recoil
 *   and the Pmus-based P0.1 are written beside them, not compared.
 * The kinds measure; the definitions' rules judge (registry.c).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ventcred/breaths.h"
#include "ventcred/centreval.h"
#include "ventcred/comparator.h"
#include "ventcred/config.h"
#include "ventcred/sim.h"
#include "ventcred/units.h"
#include "kinds.h"
#include "ventcred/table.h"

#define V3_LOOKBACK 300.0       /* s */
#define V3_RISE (1.0 / 60.0)    /* L/s: 1 L/min */
#define CMH2O_PER_MMHG (1.0 / VC_CMH2O)

double vc_v3_shift(const double *x, const double *y, size_t n, double t_k, double lookback, double rise)
{
  for (size_t i = 0; i + 1 < n; i++)
    if (x[i] >= t_k - lookback && y[i + 1] - y[i] > rise) return x[i] - t_k;
  return NAN;
}

/* ---- a sink that keeps the breaths and the P0.1 of each neural onset ---- */

typedef struct probe {
  vc_breath_seg seg;
  vc_breath_list br;
  struct onset {
    double t, p01; /* s, neural onset; mmHg, P0.1 */
  } *on, *occ; /* occ: P0.1 = Paw(onset + 0.1 s) - Paw(onset) of onsets inside an occlusion */
  size_t np, capp, nocc, capo;
  int pending_occ;
  double paw_onset, paw_prev;
  int insp_prev;
  double t_onset, pmus_onset, t_prev, pmus_prev;
  int pending;
  int oom;
} probe;

static int probe_sample(void *ctx, const vc_record *r)
{
  probe *p = ctx;
  const vc_outputs *o = r->o;
  vc_error e;
  int rc = vc_breath_seg_push(&p->seg, r->t, o->paw, o->flow, o->pel, o->pset, o->p_capno, o->pmus, &e);
  if (rc) return rc == VC_EDATA ? 0 : rc;
  if (p->pending && r->t >= p->t_onset + 0.1) {
    double w = (p->t_onset + 0.1 - p->t_prev) / (r->t - p->t_prev);
    double pm = p->pmus_prev + w * (o->pmus - p->pmus_prev);
    if (vc_grow((void **)&p->on, &p->capp, p->np + 1, sizeof *p->on)) return p->oom = VC_ENOMEM;
    p->on[p->np].t = p->t_onset;
    p->on[p->np++].p01 = -(pm - p->pmus_onset);
    p->pending = 0;
  }
  if (p->pending_occ && r->phase != VC_PHASE_HOLD) p->pending_occ = 0; /* the occlusion ended too soon */
  if (p->pending_occ && r->t >= p->t_onset + 0.1) {
    double w = (p->t_onset + 0.1 - p->t_prev) / (r->t - p->t_prev);
    if (vc_grow((void **)&p->occ, &p->capo, p->nocc + 1, sizeof *p->occ)) return p->oom = VC_ENOMEM;
    p->occ[p->nocc].t = p->t_onset;
    p->occ[p->nocc++].p01 = p->paw_prev + w * (o->paw - p->paw_prev) - p->paw_onset;
    p->pending_occ = 0;
  }
  if (o->neural_insp && !p->insp_prev) {
    p->t_onset = r->t;
    p->pmus_onset = o->pmus;
    p->pending = 1;
    p->paw_onset = o->paw;
    p->pending_occ = r->phase == VC_PHASE_HOLD;
  }
  p->paw_prev = o->paw;
  p->insp_prev = o->neural_insp;
  p->t_prev = r->t;
  p->pmus_prev = o->pmus;
  return 0;
}

static void probe_free(probe *p)
{
  free(p->br.b);
  free(p->on);
  free(p->occ);
  memset(p, 0, sizeof *p);
}

static int simulate(const vc_scenario *s, probe *p, vc_error *err)
{
  memset(p, 0, sizeof *p);
  int rc = vc_breath_seg_init(&p->seg, NULL, vc_breath_list_add, &p->br, err);
  vc_sink sink = {probe_sample, NULL, p};
  if (!rc) rc = vc_simulate(s, &sink, NULL, err);
  if (p->oom) rc = vc_error_set(err, VC_ENOMEM, NULL, 0, 0, "out of memory");
  return rc;
}

/* Length of the run after a settle phase with figures st: the measurement
 * window alone when the phase converged (the run starts at steady state),
 * else the long run whose end is measured. */
static double settled_run(const vc_sim_stats *st, double window, double duration)
{
  return st->settled && st->settle_converged ? window : duration;
}

/* The window quantities (breaths.h) of the breaths starting in [t0, t1). */
static void window(const probe *p, double t0, double t1, vc_breath_summary *m)
{
  vc_breath_window w;
  vc_breath_window_init(&w, t0, t1, 1, NULL);
  for (size_t i = 0; i < p->br.n; i++) vc_breath_window_add(&w, &p->br.b[i]);
  vc_breath_window_get(&w, INFINITY, m);
}

static double mean_p01(const probe *p, double t0, double t1)
{
  double s = 0.0;
  size_t n = 0;
  for (size_t i = 0; i < p->np; i++)
    if (p->on[i].t >= t0 && p->on[i].t < t1) {
      s += p->on[i].p01;
      n++;
    }
  return n ? s / n : NAN;
}

/* Mean occlusion P0.1 of the onsets in [t0, t1); *n of them. */
static double mean_occluded_p01(const probe *p, double t0, double t1, size_t *n)
{
  double s = 0.0;
  *n = 0;
  for (size_t i = 0; i < p->nocc; i++)
    if (p->occ[i].t >= t0 && p->occ[i].t < t1) {
      s += p->occ[i].p01;
      ++*n;
    }
  return *n ? s / *n : NAN;
}

static void add_change(vc_scenario *s, double at, vc_setting what, double value)
{
  vc_change *c = &s->changes[s->n_changes++];
  memset(c, 0, sizeof *c);
  c->at = at;
  c->kind = VC_CHANGE_SETTING;
  c->setting = what;
  c->value = value;
}

/* ---- V-3 time courses ---------------------------------------------------- */

typedef struct protocol {
  const char *name;      /* hypercapnia, hypoxia */
  vc_setting gas;
  const double *level;   /* inspired fraction of each step */
  size_t nsteps;
  double t0, step, rest, tail; /* s: air before, step length, air after each, extra air at the end */
} protocol;

static const double co2_levels[] = {0.03, 0.05, 0.06, 0.07};
static const double o2_levels[] = {0.09, 0.08, 0.07};
static const protocol protocols[] = {
    {"hypercapnia", VC_SET_FICO2, co2_levels, 4, 150.0, 1500.0, 1050.0, -150.0},
    {"hypoxia", VC_SET_FIO2, o2_levels, 3, 300.0, 600.0, 1200.0, 0.0},
};

static double onset(const protocol *pr, size_t k) { return pr->t0 + k * (pr->step + pr->rest); }

/* Adds the points of one curve to QoI what (model at each digitised point's
 * aligned time); rows into t. */
static int compare_curve(vc_vrun *run, const char *what, const protocol *pr, const probe *p, const vc_comparator *c,
                         const double *shift, const char *quantity, double scale, const char *unit, vc_table *t,
                         vc_error *err)
{
  const double *x = c->col[VC_ROLE_X], *y = c->col[VC_ROLE_Y];
  int rc = 0;
  for (size_t i = 0; !rc && i < c->nrow; i++) {
    size_t k = 0;
    while (k + 1 < pr->nsteps && x[i] >= onset(pr, k + 1) - V3_LOOKBACK) k++;
    double tm = x[i] - shift[k];
    vc_breath_summary m;
    window(p, tm - VC_V3_HALF_WINDOW, tm + VC_V3_HALF_WINDOW, &m);
    /* per second; no breath in the window (apnoea): VT 0, like VE and RR */
    double model = !strcmp(quantity, "VE") ? m.mv / 60.0 : !strcmp(quantity, "RR") ? m.rate / 60.0
                                                        : (m.n ? m.vt_exp.mean : 0.0);
    rc = vc_vrun_add(run, what, x[i], NAN, model, NULL, 0, err);
    vc_vrun_domain(run, quantity, unit, 1.0 / scale, model);
    vc_table_add_row(t);
    vc_table_text(t, 0, pr->name);
    vc_table_text(t, 1, quantity);
    vc_table_num(t, 2, x[i], VC_TABLE_FIXED, 1);
    vc_table_num(t, 3, shift[k], VC_TABLE_FIXED, 1);
    vc_table_num(t, 4, tm, VC_TABLE_FIXED, 1);
    vc_table_num(t, 5, y[i] * scale, VC_TABLE_SIG, 4);
    vc_table_num(t, 6, model * scale, VC_TABLE_SIG, 4);
    vc_table_text(t, 7, unit);
    if (!rc) rc = vc_table_status(t, err);
  }
  return rc;
}

/* The patient (with its respiratory centre, a cohort member's values set)
 * through ventilator file i of the definition; *file_ps: the file's PS
 * before a member's values (NULL: not wanted). */
static int centre_scenario(vc_vrun *run, size_t i, vc_scenario *s, double *file_ps, vc_error *err)
{
  char patient[1200], vent[1200];
  vc_vrun_scenario(run, 0, patient, sizeof patient);
  vc_vrun_scenario(run, i, vent, sizeof vent);
  int rc = vc_scenario_from_files(patient, vent, s, err);
  if (file_ps) *file_ps = s->vent.p_insp;
  if (!rc) rc = vc_vrun_member(run, s, err);
  vc_vrun_solver(run, s);
  if (!rc && !s->centre.in_patient)
    rc = vc_error_set(err, VC_EINVAL, patient, 0, 0, "the patient has no respiratory_centre block");
  s->centre.enabled = 1;
  s->output_rate = 50.0;
  return rc;
}

static int write_named(vc_vrun *run, const char *suffix, const vc_table *t, const char *const *names,
                       const char *const *units, vc_error *err)
{
  char f[96];
  if (!vc_vrun_out(run)) return 0; /* a cohort member's run */
  snprintf(f, sizeof f, "%s-%s.csv", vc_vrun_test(run)->id, suffix);
  return vc_table_write(t, vc_vrun_out(run), f, names, units, err);
}

static int run_v3(vc_vrun *run, const vc_scenario *base, vc_error *err)
{
  static const char *const names[] = {"protocol", "quantity", "t_data", "shift", "t_model", "data", "model", "unit"};
  static const char *const units[] = {"", "", "s", "s", "s", "", "", ""};
  static const char *const quantity[3] = {"VE", "RR", "VT"};
  static const double scale[3] = {60.0, 60.0, 1000.0};
  static const char *const unit[3] = {"L/min", "1/min", "mL"};
  int quick = vc_vrun_quick(run);
  vc_table t = {.ncol = 8};
  vc_scenario *s = malloc(sizeof *s);
  probe p = {0};
  int rc = s ? 0 : vc_error_set(err, VC_ENOMEM, NULL, 0, 0, "out of memory");
  for (size_t q = 0; !rc && q < 2; q++) {
    const protocol *pr = &protocols[q];
    const vc_comparator *c[3];
    char what[3][64];
    int any = 0;
    for (size_t j = 0; j < 3; j++) {
      snprintf(what[j], sizeof what[j], "%s %s", pr->name, quantity[j]);
      c[j] = vc_vrun_comparator(run, what[j]);
      any |= c[j] != NULL;
    }
    if (!any) continue;
    /* The alignment rule reads the ventilation curve; without it, the first curve asked for. */
    const vc_comparator *ca = c[0];
    if (!ca) {
      const vc_vtest *d = vc_vrun_test(run);
      rc = vc_error_set(err, VC_EKEY, d->path, d->kind_line, d->kind_column, "centre_steps: the alignment rule "
                        "reads the ventilation curve; QoI '%s' is needed with the other %s curves", what[0], pr->name);
      break;
    }
    double shift[8];
    for (size_t k = 0; !rc && k < pr->nsteps; k++) {
      shift[k] = vc_v3_shift(ca->col[VC_ROLE_X], ca->col[VC_ROLE_Y], ca->nrow, onset(pr, k), V3_LOOKBACK, V3_RISE);
      if (!isfinite(shift[k]))
        rc = vc_error_set(err, VC_EDATA, ca->path, 0, 0, "no data onset found for step %zu", k + 1);
    }
    if (!rc) {
      *s = *base;
      s->n_changes = 0;
      for (size_t k = 0; k < pr->nsteps; k++) {
        add_change(s, onset(pr, k), pr->gas, pr->level[k]);
        add_change(s, onset(pr, k) + pr->step, pr->gas, pr->gas == VC_SET_FICO2 ? 0.0 : base->gas.fio2);
        vc_vrun_domain(run, pr->gas == VC_SET_FICO2 ? "FiCO2" : "FiO2", "1", 1.0, pr->level[k]);
      }
      s->duration = onset(pr, pr->nsteps) + pr->tail;
      if (quick) s->duration = onset(pr, 1);
      rc = simulate(s, &p, err);
    }
    for (size_t j = 0; !rc && j < 3; j++) {
      if (!c[j]) continue;
      /* quick: only the points the shortened run covers */
      vc_comparator cut = *c[j];
      if (quick)
        while (cut.nrow > 0 && cut.col[VC_ROLE_X][cut.nrow - 1] - shift[0] > s->duration - VC_V3_HALF_WINDOW)
          cut.nrow--;
      rc = compare_curve(run, what[j], pr, &p, &cut, shift, quantity[j], scale[j], unit[j], &t, err);
    }
    probe_free(&p);
  }
  if (!rc && t.nrow) rc = write_named(run, "detail", &t, names, units, err);
  vc_table_free(&t);
  free(s);
  return rc;
}

/* ---- V-3 steady CO2 response ------------------------------------------- */

static int run_v3_steady(vc_vrun *run, const vc_scenario *base, vc_error *err)
{
  static const char *const names[] = {"FICO2", "VE", "settle_converged", "run"};
  static const char *const units[] = {"1", "L/min", "1", "s"};
  const vc_comparator *c = vc_vrun_comparator(run, "steady VE");
  if (!c) return 0;
  int quick = vc_vrun_quick(run);
  double t_win, t_long;
  int rc = vc_vrun_num(run, "steady_window", quick ? 120.0 : 300.0, &t_win, err);
  if (!rc) rc = vc_vrun_num(run, "steady_duration", quick ? 300.0 : 1800.0, &t_long, err);
  if (!rc && !(t_win > 0.0 && t_win <= t_long))
    rc = vc_error_set(err, VC_ERANGE, vc_vrun_test(run)->path, vc_vrun_test(run)->kind_line, 0,
                      "centre_steps: needs 0 < steady_window <= steady_duration");
  vc_scenario *s = malloc(2 * sizeof *s), *b = s ? s + 1 : NULL;
  if (!rc && !s) rc = vc_error_set(err, VC_ENOMEM, NULL, 0, 0, "out of memory");
  vc_table t = {.ncol = 4};
  for (size_t i = 0; !rc && i < c->nrow; i++) {
    double fico2 = c->col[VC_ROLE_X][i];
    *b = *base;
    b->n_changes = 0;
    b->gas.fico2 = fico2;
    vc_sim_stats st;
    rc = vc_settle(b, s, &st, err);
    if (rc) break;
    s->duration = settled_run(&st, t_win, t_long);
    probe p;
    rc = simulate(s, &p, err);
    vc_breath_summary m;
    if (!rc) window(&p, s->duration - t_win, s->duration, &m);
    probe_free(&p);
    if (rc) break;
    double ve = m.mv / 60.0; /* L/s */
    rc = vc_vrun_add(run, "steady VE", fico2, NAN, ve, NULL, 0, err);
    vc_vrun_domain(run, "FiCO2", "1", 1.0, fico2);
    vc_vrun_domain(run, "VE", "L/min", 1.0 / 60.0, ve);
    vc_table_add_row(&t);
    vc_table_num(&t, 0, fico2, VC_TABLE_SIG, 3);
    vc_table_num(&t, 1, ve * 60.0, VC_TABLE_FIXED, 2);
    vc_table_int(&t, 2, st.settle_converged);
    vc_table_num(&t, 3, s->duration, VC_TABLE_SIG, 6);
    if (!rc) rc = vc_table_status(&t, err);
  }
  if (!rc) rc = write_named(run, "steady", &t, names, units, err);
  vc_table_free(&t);
  free(s);
  return rc;
}

int vc_kind_centre_steps(vc_vrun *run, vc_error *err)
{
  vc_scenario *base = malloc(sizeof *base);
  int rc = base ? 0 : vc_error_set(err, VC_ENOMEM, NULL, 0, 0, "out of memory");
  if (!rc) rc = centre_scenario(run, 1, base, NULL, err);
  if (!rc) rc = run_v3(run, base, err);
  if (!rc) rc = run_v3_steady(run, base, err);
  free(base);
  return rc;
}

/* ---- V-5 ----------------------------------------------------------------- */

/* Occlusions after the breathing-pattern window: end-inspiratory holds of
 * pplat_hold seconds, then end-expiratory holds of p01_hold seconds, n_holds
 * each, spaced by hold_gap seconds. */
static void add_hold(vc_scenario *s, double at, vc_change_kind kind, double duration)
{
  vc_change *c = &s->changes[s->n_changes++];
  memset(c, 0, sizeof *c);
  c->at = at;
  c->kind = kind;
  c->duration = duration;
}

/* Mean of the held plateau pressures (breaths.h Pplat_hold) of breaths starting in [t0, t1). */
static double mean_pplat_hold(const probe *p, double t0, double t1, size_t *n)
{
  double sum = 0.0;
  *n = 0;
  for (size_t i = 0; i < p->br.n; i++)
    if (p->br.b[i].t_start >= t0 && p->br.b[i].t_start < t1 && isfinite(p->br.b[i].pplat_hold)) {
      sum += p->br.b[i].pplat_hold;
      ++*n;
    }
  return *n ? sum / *n : NAN;
}

/* *out: base on PS p_insp (internal units, at least 0) over PEEP peep_cm, no schedule. */
static void ps_scenario(const vc_scenario *base, double peep_cm, double p_insp, vc_scenario *out)
{
  *out = *base;
  out->n_changes = 0;
  out->vent.mode = VC_MODE_PS;
  out->vent.peep = peep_cm * VC_CMH2O;
  out->vent.p_insp = fmax(0.0, p_insp);
}

int vc_kind_ps_sweep(vc_vrun *run, vc_error *err)
{
  enum { NQ = 5 };
  static const char *const qname[NQ] = {"VT", "RR", "MV", "Pplat", "P0.1"};
  static const char *const names[] = {"PS", "VT", "RR", "MV", "Pplat_hold", "n_pplat_holds", "P0.1_occlusion",
                                      "n_p01_occlusions", "Pplat_model", "P0.1_pmus", "settle_converged", "run"};
  static const char *const units[] = {"cmH2O", "L", "1/min", "L/min", "cmH2O", "1", "cmH2O", "1", "cmH2O", "cmH2O",
                                      "1", "s"};
  static const double ps_def[] = {1.8, 4.8, 7.8, 10.8, 13.8};
  double ps_cm[32], peep_cm, t_long, t_avg, hold_i, hold_e, gap, nh;
  size_t nps;
  int quick = vc_vrun_quick(run);
  vc_scenario *base = malloc(4 * sizeof *base);
  vc_scenario *b = base ? base + 1 : NULL, *s = base ? base + 2 : NULL, *start = base ? base + 3 : NULL;
  int rc = base ? 0 : vc_error_set(err, VC_ENOMEM, NULL, 0, 0, "out of memory");
  if (!rc) rc = vc_vrun_list(run, "ps", ps_def, 5, ps_cm, 32, &nps, err);
  if (!rc) rc = vc_vrun_num(run, "peep", 7.8, &peep_cm, err);
  if (!rc) rc = vc_vrun_num(run, "duration", quick ? 240.0 : 600.0, &t_long, err);
  if (!rc) rc = vc_vrun_num(run, "average", quick ? 120.0 : 240.0, &t_avg, err);
  if (!rc) rc = vc_vrun_num(run, "pplat_hold", 0.5, &hold_i, err);
  if (!rc) rc = vc_vrun_num(run, "p01_hold", 3.0, &hold_e, err);
  if (!rc) rc = vc_vrun_num(run, "hold_gap", 20.0, &gap, err);
  if (!rc) rc = vc_vrun_num(run, "holds", quick ? 2.0 : 4.0, &nh, err);
  if (!rc && !(t_avg > 0.0 && t_avg <= t_long && hold_i > 0.0 && hold_e > 0.1 && gap > hold_e && nh >= 1.0 &&
               nh <= 32.0))
    rc = vc_error_set(err, VC_ERANGE, vc_vrun_test(run)->path, vc_vrun_test(run)->kind_line, 0,
                      "ps_sweep: needs 0 < average <= duration, pplat_hold > 0, p01_hold > 0.1 s, hold_gap > p01_hold "
                      "and 1 to 32 holds");
  double clinical_cm = NAN, file_ps = 0.0;
  if (!rc) rc = vc_vrun_num(run, "clinical_ps", NAN, &clinical_cm, err);
  if (!rc) rc = centre_scenario(run, 1, base, &file_ps, err);
  /* a member whose cohort sets its clinical PS: every step shifted by its difference from clinical_ps */
  double offset = !rc && isfinite(clinical_cm) && base->vent.p_insp != file_ps ? base->vent.p_insp -
                  clinical_cm * VC_CMH2O : 0.0;
  vc_table t = {.ncol = 12};
  /* with a clinical PS: every step from the state settled there */
  int from_clinical = isfinite(clinical_cm);
  vc_sim_stats st_clinical = {0};
  if (!rc && from_clinical) {
    ps_scenario(base, peep_cm, clinical_cm * VC_CMH2O + offset, b);
    rc = vc_settle(b, start, &st_clinical, err);
  }
  for (size_t i = 0; !rc && i < nps; i++) {
    double ps_level = fmax(0.0, ps_cm[i] * VC_CMH2O + offset), t_run = t_long;
    vc_sim_stats st = st_clinical;
    if (from_clinical) {
      *s = *start;
      s->vent.p_insp = ps_level;
    } else {
      ps_scenario(base, peep_cm, ps_level, b);
      if ((rc = vc_settle(b, s, &st, err))) break;
      t_run = settled_run(&st, t_avg, t_long);
    }
    s->n_changes = 0;
    /* the comparator's manoeuvres after the window: Pplat by end-inspiratory, P0.1 by end-expiratory occlusion */
    size_t k = (size_t)nh;
    for (size_t h = 0; h < k; h++) add_hold(s, t_run + gap * (double)h, VC_CHANGE_HOLD_INSP, hold_i);
    for (size_t h = 0; h < k; h++) add_hold(s, t_run + gap * (double)(k + h), VC_CHANGE_HOLD_EXP, hold_e);
    s->duration = t_run + gap * (double)(2 * k);
    probe p;
    rc = simulate(s, &p, err);
    if (rc) break;
    double m[NQ];
    size_t n_pplat, n_p01;
    vc_breath_summary w;
    window(&p, t_run - t_avg, t_run, &w);
    m[0] = w.vt_exp.mean;
    m[1] = w.rate / 60.0;
    m[2] = w.mv / 60.0;
    m[3] = mean_pplat_hold(&p, t_run, t_run + gap * (double)k, &n_pplat);
    m[4] = mean_occluded_p01(&p, t_run + gap * (double)k, s->duration, &n_p01);
    double p01_pmus = mean_p01(&p, t_run - t_avg, t_run);
    probe_free(&p);
    /* the table's own PS steps only: no interpolation between them, none outside */
    for (size_t q = 0; !rc && q < NQ; q++) {
      const vc_comparator *c = vc_vrun_comparator(run, qname[q]);
      int at = 0;
      for (size_t r = 0; c && r < c->nrow; r++) at |= fabs(c->col[VC_ROLE_X][r] - ps_cm[i] * VC_CMH2O) <= 1e-6 * ps_cm[i];
      if (at) rc = vc_vrun_add(run, qname[q], ps_cm[i] * VC_CMH2O, NAN, m[q], NULL, 0, err);
    }
    if (rc) break;
    vc_vrun_domain(run, "PS", "cmH2O", VC_CMH2O, s->vent.p_insp);
    vc_vrun_domain(run, "PEEP", "cmH2O", VC_CMH2O, peep_cm * VC_CMH2O);
    vc_vrun_domain(run, "VT", "L", 1.0, m[0]);
    vc_vrun_domain(run, "RR", "1/min", 1.0 / 60.0, m[1]);
    vc_vrun_domain(run, "Pplat", "cmH2O", VC_CMH2O, m[3]);
    vc_table_add_row(&t);
    vc_table_num(&t, 0, ps_cm[i], VC_TABLE_FIXED, 1);
    vc_table_num(&t, 1, m[0], VC_TABLE_FIXED, 3);
    vc_table_num(&t, 2, m[1] * 60.0, VC_TABLE_FIXED, 1);
    vc_table_num(&t, 3, m[2] * 60.0, VC_TABLE_FIXED, 2);
    vc_table_num(&t, 4, m[3] * CMH2O_PER_MMHG, VC_TABLE_FIXED, 2);
    vc_table_int(&t, 5, (long long)n_pplat);
    vc_table_num(&t, 6, m[4] * CMH2O_PER_MMHG, VC_TABLE_FIXED, 2);
    vc_table_int(&t, 7, (long long)n_p01);
    vc_table_num(&t, 8, w.pplat_model * CMH2O_PER_MMHG, VC_TABLE_FIXED, 2);
    vc_table_num(&t, 9, p01_pmus * CMH2O_PER_MMHG, VC_TABLE_FIXED, 2);
    vc_table_int(&t, 10, st.settle_converged);
    vc_table_num(&t, 11, t_run, VC_TABLE_SIG, 6);
    rc = vc_table_status(&t, err);
  }
  if (!rc) rc = write_named(run, "detail", &t, names, units, err);
  vc_table_free(&t);
  free(base);
  return rc;
}
