/* driver.c — integrates the patient–device model with CVODE.
 *
 * Method: BDF (variable order 1–5) with Newton iteration and a direct
 * solver (dense for the mechanics alone; with gas exchange the block-diagonal
 * matrix of blocksolve.c), because the PI-controlled circuit has poles of
 * 10²–10³ s⁻¹ next to breath-long mechanics and minute-long gas stores: the
 * problem is stiff and an explicit or Adams method would be step-limited by
 * stability. Adams is selectable for comparison. The vectors carry the
 * kernels of nvec_ops.c (SUNDIALS' arithmetic, compiled with the library).
 *
 * Hybrid automaton:
 *  - Sampled logic (the ventilator's 10 ms state machine) runs at every sample
 *    instant t_k = k·t_sample on the state interpolated by CVodeGetDky from the
 *    step that covers t_k, so the solver is not stopped every 10 ms. When it
 *    switches the mode at t_k the rest of the step is discarded and CVODE is
 *    re-initialised at t_k with the interpolated state.
 *  - Known times (effort kinks, the end of the pressure rise, scheduled
 *    changes, the end of the run) are stop times, so no step straddles them.
 *    Kinks keep the RHS continuous and the solver continues; scheduled
 *    changes may make it jump and are followed by re-initialisation.
 *  - Continuous-time switches of the patient (V = V_crit) are roots located by
 *    CVodeRootInit; the flags are updated and CVODE re-initialised.
 *  - Output samples at the output rate are interpolated from the step that
 *    covers them and handed to the sink: memory is constant in simulated time.
 * The maximum step bounds how far a sign change of a root function can hide
 * inside one step; the convergence test shows event times converge as rtol
 * and the maximum step shrink.
 */
#include <cvode/cvode.h>
#include <gsl/gsl_errno.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sundials/sundials_context.h>
#include <float.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "ventcred/sim.h"
#include "model/noise.h"
#include "sim/solver.h"

typedef struct driver {
  vc_model model;
  const vc_scenario *scenario;
  const vc_sink *sink;
  vc_sim_stats stats;
  SUNContext ctx;
  N_Vector y, ytmp, atol;
  SUNMatrix jac;
  SUNLinearSolver ls;
  void *cvode;
  int64_t n_periods;   /* effort cycles drawn so far: the next node of VC_NOISE_PERIOD */
  vc_blood_seed seeds[VC_SOLVES];     /* the RHS's blood solves (model.seeds) */
  vc_noise_cache noise;               /* the noise nodes of the centre and the SpO2 (model.noise) */
  vc_blood_seed row_seeds[VC_SOLVES]; /* the output rows' blood solves (vc_record.blood_seeds) */
  long next_sample;  /* index of the next sample instant */
  long next_output;  /* index of the next output instant */
  size_t next_change;
  vc_progress_fn progress; /* may be NULL */
  void *progress_ctx;
  double next_progress;    /* simulated time of the next progress call */
  vc_error *err;
} driver;

static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *ud)
{
  return vc_model_rhs(ud, t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), NULL);
}

/* With gas exchange: a block-diagonal Newton matrix (blocksolve.c) holding
 * the exact mechanics block (difference quotients of the mechanics rows,
 * which depend on the mechanics states only) and an approximate diagonal for
 * the slow gas and ARDS states. The gas dynamics are slow against the steps
 * the circuit forces, so the modified Newton iteration converges with it,
 * and neither the 27×27 dense factorisation nor 27 right-hand sides per
 * Jacobian are paid. The error control, not the Jacobian, sets the accuracy. */
static int jacobian(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix jac, void *ud, N_Vector t1, N_Vector t2,
                    N_Vector t3)
{
  (void)t1;
  const vc_model *m = ud;
  const double *yv = N_VGetArrayPointer(y), *f0 = N_VGetArrayPointer(fy);
  double *ytmp = N_VGetArrayPointer(t2), *f1 = N_VGetArrayPointer(t3);
  vc_model_jac_diag(m, t, yv, f0, vc_blockmat_diag(jac), ytmp, f1);
  for (int i = 0; i < m->n_states; i++) ytmp[i] = yv[i];
  for (int j = 0; j < VC_X_MECH_END; j++) {
    double h = sqrt(DBL_EPSILON) * fmax(fabs(yv[j]), 1e-3);
    ytmp[j] = yv[j] + h;
    vc_model_rhs_mech(m, t, ytmp, f1);
    for (int i = 0; i < VC_X_MECH_END; i++) *vc_blockmat_dense(jac, i, j) = (f1[i] - f0[i]) / h;
    ytmp[j] = yv[j];
  }
  return 0;
}

static int roots(sunrealtype t, N_Vector y, sunrealtype *g, void *ud)
{
  vc_model_roots(ud, t, N_VGetArrayPointer(y), g);
  return 0;
}

/* CVODE's messages: warnings (positive codes) are dropped, errors kept for
 * the vc_error that the failing call produces. Library code prints nothing. */
static void cvode_messages(int code, const char *module, const char *function, char *msg, void *ud)
{
  (void)module;
  driver *d = ud;
  if (code < 0 && d->err && d->err->code == VC_OK)
    vc_error_set(d->err, VC_ESOLVER, NULL, 0, 0, "%s: %s", function, msg);
}

static int solver_error(driver *d, const char *call, int flag)
{
  char *name = CVodeGetReturnFlagName(flag);
  char detail[600] = "";
  if (d->err && d->err->code == VC_ESOLVER) snprintf(detail, sizeof detail, ": %.500s", d->err->message);
  vc_error_set(d->err, VC_ESOLVER, NULL, 0, 0, "%s failed: %s (%d)%s", call, name ? name : "?", flag, detail);
  free(name);
  return VC_ESOLVER;
}

/* The name of state i in the model's layout (enum vc_state_index, the ARDS
 * block at ix_ards, the centre block at ix_centre). */
static void state_name(const vc_model *m, int i, char *buf, size_t size)
{
  static const char *const gas[] = {"VC_X_VOLUME", "VC_X_PAW",    "VC_X_PI",    "VC_X_FA_O2", "VC_X_FA_CO2",
                                    "VC_X_CT_O2",  "VC_X_CT_CO2", "VC_X_CB_O2", "VC_X_CB_CO2", "VC_X_PCSF"};
  static const char *const lines[] = {"VC_DELAY_TISSUE", "VC_DELAY_BRAIN", "VC_DELAY_VENOUS", "VC_DELAY_FINGER"};
  static const char *const centre[] = {"VC_C_DC",   "VC_C_DO2",  "VC_C_DCO2", "VC_C_N0+VC_POP_E", "VC_C_N0+VC_POP_I",
                                       "VC_C_N0+VC_POP_L", "VC_C_N0+VC_POP_P", "VC_C_N0+VC_POP_R", "VC_C_RUA",
                                       "VC_C_SED", "VC_C_CLK_X", "VC_C_CLK_Y", "VC_C_MUS"};
  _Static_assert(sizeof gas / sizeof *gas == VC_X_DELAY0, "state names");
  _Static_assert(sizeof lines / sizeof *lines == VC_DELAY_LINES, "delay line names");
  _Static_assert(sizeof centre / sizeof *centre == VC_C_COUNT, "centre state names");
  if (m->centre.enabled && i >= m->ix_centre)
    snprintf(buf, size, "ix_centre+%s", centre[i - m->ix_centre]);
  else if (m->lung.ards.enabled && i >= m->ix_ards)
    i == m->ix_ards ? snprintf(buf, size, "ix_ards+VC_A_HYST")
                    : snprintf(buf, size, "ix_ards+VC_A_UNIT0+%d", i - m->ix_ards - VC_A_UNIT0);
  else if (i < VC_X_DELAY0)
    snprintf(buf, size, "%s", gas[i]);
  else if (i < VC_X_CAPNO)
    snprintf(buf, size, "VC_X_DELAY(%s, %d, %s)", lines[(i - VC_X_DELAY0) / (2 * VC_DELAY_STAGES)],
             (i - VC_X_DELAY0) / 2 % VC_DELAY_STAGES, (i - VC_X_DELAY0) % 2 ? "CO2" : "O2");
  else
    snprintf(buf, size, i == VC_X_CAPNO ? "VC_X_CAPNO" : "VC_X_BE");
}

/* Appends to buf the names of the three states with the largest score w_i
 * (positive, finite), each with its score, after the label. */
static void append_largest(const vc_model *m, double *w, const char *label, char *buf, size_t size)
{
  for (int r = 0; r < 3; r++) {
    int best = -1;
    for (int i = 0; i < m->n_states; i++)
      if (isfinite(w[i]) && w[i] > 0.0 && (best < 0 || w[i] > w[best])) best = i;
    if (best < 0) return;
    char s[48];
    size_t k = strlen(buf);
    state_name(m, best, s, sizeof s);
    snprintf(buf + k, size - k, "%s%s %.3g", r ? ", " : label, s, w[best]);
    w[best] = 0.0;
  }
}

/* A failed CVode step: the scenario, the time reached, CVODE's reason, the
 * states (or their derivatives) that are not finite, and the three largest
 * weighted local errors |e_i|*w_i (the error test fails when their RMS norm
 * exceeds 1), or, when no step left an error estimate (a Newton failure),
 * the three fastest weighted rates |dy_i/dt|*w_i at the failing state. */
static int solver_failure(driver *d, int flag)
{
  char *name = CVodeGetReturnFlagName(flag), why[200] = "", bad[160] = "", top[240] = "";
  double t = d->stats.t_end;
  CVodeGetCurrentTime(d->cvode, &t);
  if (d->err && d->err->code == VC_ESOLVER) snprintf(why, sizeof why, ": %.180s", d->err->message);
  const int n = d->model.n_states;
  N_Vector ycur = NULL, ewt = N_VClone(d->y), ele = N_VClone(d->y);
  if (CVodeGetCurrentState(d->cvode, &ycur) != CV_SUCCESS || !ycur) ycur = d->y;
  if (ewt && ele && CVodeGetErrWeights(d->cvode, ewt) == CV_SUCCESS &&
      CVodeGetEstLocalErrors(d->cvode, ele) == CV_SUCCESS) {
    double *y = N_VGetArrayPointer(ycur), *w = N_VGetArrayPointer(ewt), *e = N_VGetArrayPointer(ele);
    double *rate = N_VGetArrayPointer(d->ytmp);
    vc_model_rhs(&d->model, t, y, rate, NULL);
    int estimated = 0;
    for (int i = 0; i < n; i++) {
      if (!isfinite(y[i]) || !isfinite(rate[i])) {
        char s[48];
        size_t k = strlen(bad);
        state_name(&d->model, i, s, sizeof s);
        snprintf(bad + k, sizeof bad - k, "%s%s%s", k ? ", " : "; not finite: ", s, isfinite(y[i]) ? " (its rate)" : "");
      }
      estimated |= e[i] != 0.0;
    }
    for (int i = 0; i < n; i++) e[i] = fabs((estimated ? e[i] : rate[i]) * w[i]);
    append_largest(&d->model, e, estimated ? "; largest weighted errors: " : "; fastest weighted rates (1/s): ", top,
                   sizeof top);
  }
  N_VDestroy(ele);
  N_VDestroy(ewt);
  vc_error_set(d->err, VC_ESOLVER, NULL, 0, 0, "scenario '%s': the solver failed at t = %.9g s with %s (%d)%s%s%s",
               d->scenario->name, t, name ? name : "?", flag, why, bad, top);
  free(name);
  return VC_ESOLVER;
}

static void accumulate_counters(driver *d)
{
  long n = 0;
  CVodeGetNumSteps(d->cvode, &n);
  d->stats.steps += n;
  CVodeGetNumRhsEvals(d->cvode, &n);
  d->stats.rhs_evals += n;
  CVodeGetNumJacEvals(d->cvode, &n);
  d->stats.jac_evals += n;
}

static int reinit(driver *d, double t, N_Vector y)
{
  accumulate_counters(d);
  int flag = CVodeReInit(d->cvode, t, y);
  if (flag != CV_SUCCESS) return solver_error(d, "CVodeReInit", flag);
  d->stats.reinits++;
  return 0;
}

static int emit_event(driver *d, double t, vc_event_kind kind, double value, const double *y)
{
  d->stats.count[kind]++;
  if (!d->sink || !d->sink->event) return 0;
  vc_event e = {t, kind, value, y};
  return d->sink->event(d->sink->ctx, &e);
}

/* Seeded SpO2 noise: stream VC_NOISE_SPO2 of noise.c, a continuous function
 * of time and seed only (not of solver steps or output rate) with the set
 * SD at every instant. */
#define VC_SPO2_NOISE_GRID 1.0 /* s */
static double spo2_noise(driver *d, double t)
{
  double sd = d->model.gas.spo2_noise_sd;
  if (!d->model.gas.enabled || sd <= 0.0) return 0.0;
  return sd * vc_noise_at(d->model.seed, VC_NOISE_SPO2, VC_SPO2_NOISE_GRID, t, &d->noise);
}

/* left: outputs just before a discrete switch at t (NULL when none happened). */
static int emit_sample(driver *d, double t, const double *y, const vc_outputs *left)
{
  if (!d->sink || !d->sink->sample) return 0;
  vc_outputs o;
  vc_model_outputs(&d->model, t, y, &o);
  vc_record r = {t, y, &o, left ? left : &o, d->model.vs.phase, &d->model, d->model.gas.enabled ? d->row_seeds : NULL,
                 spo2_noise(d, t)};
  return d->sink->sample(d->sink->ctx, &r);
}

static double draw_period(driver *d)
{
  double base = 1.0 / d->model.effort.rate, cv = d->model.effort.rate_cv;
  if (cv <= 0.0) return base;
  double z = vc_noise_normal(d->model.seed, VC_NOISE_PERIOD, d->n_periods++);
  if (z > 3.0) z = 3.0;
  if (z < -3.0) z = -3.0;
  return base * (1.0 + cv * z);
}

/* Next stop time after t and what happens there. */
typedef enum { STOP_END, STOP_EFFORT, STOP_RAMP, STOP_CHANGE } stop_kind;

static double next_stop(const driver *d, double t, stop_kind *kind, vc_event_kind *effort_kind)
{
  double eps = 1e-12 * (1.0 + fabs(t));
  double best = d->scenario->duration;
  *kind = STOP_END;
  double te = vc_effort_next_boundary(&d->model, t, effort_kind);
  if (te < best - eps) {
    best = te;
    *kind = STOP_EFFORT;
  }
  const vc_vent_state *vs = &d->model.vs;
  double tr = vs->t_ref + vs->t_ramp;
  if (!d->model.sw.smooth && vs->t_ramp > 0.0 && tr > t + eps && tr < best - eps) {
    best = tr;
    *kind = STOP_RAMP;
  }
  if (d->next_change < d->scenario->n_changes) {
    double tc = d->scenario->changes[d->next_change].at;
    if (tc < best - eps) {
      best = tc;
      *kind = STOP_CHANGE;
    }
  }
  return best;
}

static int handle_stop(driver *d, double t, stop_kind kind, vc_event_kind effort_kind)
{
  int rc = 0;
  switch (kind) {
  case STOP_END:
  case STOP_RAMP:
    break;
  case STOP_EFFORT: {
    vc_effort_state *es = &d->model.es;
    if (effort_kind == VC_EV_EFFORT_ONSET && t >= es->t_onset + es->period - 1e-9)
      vc_effort_next_cycle(&d->model, t, draw_period(d));
    rc = emit_event(d, t, effort_kind, 0.0, N_VGetArrayPointer(d->y));
    break;
  }
  case STOP_CHANGE:
    while (!rc && d->next_change < d->scenario->n_changes &&
           d->scenario->changes[d->next_change].at <= t + 1e-12) {
      const vc_change *c = &d->scenario->changes[d->next_change++];
      vc_model_apply_change(&d->model, t, c);
      if (c->kind == VC_CHANGE_SETTING)
        rc = emit_event(d, t, VC_EV_SETTING, c->value, N_VGetArrayPointer(d->y));
    }
    break;
  }
  return rc;
}

/* Processes the sample and output instants in (t_prev, t_ret]. Returns 1 and
 * sets *t_switch when the sampled logic switched the mode (state in ytmp). */
static int process_instants(driver *d, double t_prev, double t_ret, double *t_switch, int *rc)
{
  const double ts = d->model.vent.t_sample, dt_out = 1.0 / d->scenario->output_rate;
  const double tiny = 1e-12 * (1.0 + fabs(t_ret));
  double *yt = N_VGetArrayPointer(d->ytmp);
  for (;;) {
    double tk = d->next_sample * ts, to = d->next_output * dt_out;
    if (to > d->scenario->duration + tiny) to = HUGE_VAL;
    double tau = tk < to ? tk : to;
    if (tau > t_ret + tiny) return 0;
    if (t_prev < t_ret) { /* else: the instant t_ret itself, state already in ytmp */
      int flag = CVodeGetDky(d->cvode, tau > t_prev ? (tau < t_ret ? tau : t_ret) : t_prev, 0, d->ytmp);
      if (flag != CV_SUCCESS) {
        *rc = solver_error(d, "CVodeGetDky", flag);
        return 0;
      }
    }
    int switched = 0, output = to <= tau + tiny;
    vc_outputs left;
    if (tk <= tau + tiny) {
      d->next_sample++;
      if (output && d->sink && d->sink->sample) vc_model_outputs(&d->model, tau, yt, &left);
      vc_vent_event ev[VC_VENT_MAX_EVENTS];
      int n = vc_vent_sample(&d->model, tau, yt, ev);
      for (int i = 0; i < n && !*rc; i++) *rc = emit_event(d, tau, ev[i].kind, ev[i].value, yt);
      switched = n > 0;
    }
    if (output) {
      d->next_output++;
      if (!*rc) *rc = emit_sample(d, tau, yt, switched ? &left : NULL);
    }
    if (*rc) return 0;
    if (switched) {
      *t_switch = tau;
      return 1;
    }
  }
}

static int setup(driver *d)
{
  const vc_solver_params *sp = &d->scenario->solver;
  int flag = SUNContext_Create(NULL, &d->ctx);
  if (flag) return vc_error_set(d->err, VC_ESOLVER, NULL, 0, 0, "SUNContext_Create failed (%d)", flag);
  const int n = d->model.n_states;
  d->y = N_VNew_Serial(n, d->ctx);
  d->ytmp = N_VNew_Serial(n, d->ctx);
  d->atol = N_VNew_Serial(n, d->ctx);
  if (!d->y || !d->ytmp || !d->atol) return vc_error_set(d->err, VC_ENOMEM, NULL, 0, 0, "out of memory");
  vc_nvector_fast_ops(d->y); /* CVODE's own vectors are clones of y and atol */
  vc_nvector_fast_ops(d->ytmp);
  vc_nvector_fast_ops(d->atol);
  double *a = N_VGetArrayPointer(d->atol);
  for (int i = 0; i < n; i++) a[i] = 1e-6;
  a[VC_X_VOLUME] = sp->atol_volume;
  a[VC_X_PAW] = sp->atol_pressure;
  a[VC_X_PI] = sp->atol_flow;
  if (d->scenario->n_initial) {
    if (d->scenario->n_initial != n)
      return vc_error_set(d->err, VC_EINVAL, NULL, 0, 0, "initial state has %d values, the model %d",
                          d->scenario->n_initial, n);
    for (int i = 0; i < n; i++) N_VGetArrayPointer(d->y)[i] = d->scenario->initial[i];
  } else {
    vc_model_initial_state(&d->model, N_VGetArrayPointer(d->y));
  }
  d->cvode = CVodeCreate(sp->adams ? CV_ADAMS : CV_BDF, d->ctx);
  if (!d->cvode) return vc_error_set(d->err, VC_ENOMEM, NULL, 0, 0, "CVodeCreate failed");
  if ((flag = CVodeSetErrHandlerFn(d->cvode, cvode_messages, d))) return solver_error(d, "CVodeSetErrHandlerFn", flag);
  if ((flag = CVodeInit(d->cvode, rhs, 0.0, d->y))) return solver_error(d, "CVodeInit", flag);
  if ((flag = CVodeSVtolerances(d->cvode, sp->rtol, d->atol))) return solver_error(d, "CVodeSVtolerances", flag);
  if ((flag = CVodeSetUserData(d->cvode, &d->model))) return solver_error(d, "CVodeSetUserData", flag);
  if ((flag = CVodeSetMaxStep(d->cvode, sp->max_step))) return solver_error(d, "CVodeSetMaxStep", flag);
  int block = d->model.gas.enabled;
  d->jac = block ? vc_blockmat_create(n, d->ctx) : SUNDenseMatrix(n, n, d->ctx);
  d->ls = !d->jac ? NULL : block ? vc_blocksolver_create(d->ctx) : SUNLinSol_Dense(d->y, d->jac, d->ctx);
  if (!d->jac || !d->ls) return vc_error_set(d->err, VC_ENOMEM, NULL, 0, 0, "out of memory");
  if ((flag = CVodeSetLinearSolver(d->cvode, d->ls, d->jac))) return solver_error(d, "CVodeSetLinearSolver", flag);
  if (block && (flag = CVodeSetJacFn(d->cvode, jacobian))) return solver_error(d, "CVodeSetJacFn", flag);

  int nr = vc_model_nroots(&d->model);
  if (nr > 0 && (flag = CVodeRootInit(d->cvode, nr, roots))) return solver_error(d, "CVodeRootInit", flag);
  vc_model_init_flags(&d->model, N_VGetArrayPointer(d->y));
  if (d->model.effort.shape != VC_EFFORT_NONE)
    vc_effort_next_cycle(&d->model, d->model.effort.t_first, draw_period(d));
  return 0;
}

static void teardown(driver *d)
{
  SUNLinSolFree(d->ls);
  SUNMatDestroy(d->jac);
  CVodeFree(&d->cvode);
  N_VDestroy(d->atol);
  N_VDestroy(d->ytmp);
  N_VDestroy(d->y);
  SUNContext_Free(&d->ctx);
}

static int run(driver *d)
{
  const double t_end = d->scenario->duration;
  double t = 0.0;
  int rc = 0;
  /* Instants at t = 0: changes due at 0, the first sample and output. */
  stop_kind kind = STOP_CHANGE;
  vc_event_kind ek = VC_EV_SETTING;
  if (d->scenario->n_changes && d->scenario->changes[0].at <= 0.0)
    if ((rc = handle_stop(d, 0.0, STOP_CHANGE, ek))) return rc;
  if (d->model.effort.shape != VC_EFFORT_NONE && d->model.es.t_onset <= 0.0 &&
      (rc = emit_event(d, 0.0, VC_EV_EFFORT_ONSET, 0.0, N_VGetArrayPointer(d->y))))
    return rc;
  N_VScale(1.0, d->y, d->ytmp);
  double t_switch;
  if (process_instants(d, 0.0, 0.0, &t_switch, &rc) && !rc) {
    N_VScale(1.0, d->ytmp, d->y);
    vc_model_sync_flags(&d->model, 0.0, N_VGetArrayPointer(d->y));
    rc = reinit(d, 0.0, d->y);
  }
  if (rc) return rc;
  while (t < t_end) {
    d->stats.t_end = t;
    if (d->progress && t >= d->next_progress) {
      d->progress(d->progress_ctx, t, t_end);
      d->next_progress = t + t_end / VC_PROGRESS_CALLS;
    }
    double t_stop = next_stop(d, t, &kind, &ek);
    if (kind == STOP_CHANGE && t_stop <= t) {
      /* A root or switch returned exactly at a change's instant: apply it now. */
      if ((rc = handle_stop(d, t, kind, ek))) return rc;
      vc_model_sync_flags(&d->model, t, N_VGetArrayPointer(d->y));
      if ((rc = reinit(d, t, d->y))) return rc;
      continue;
    }
    int flag = CVodeSetStopTime(d->cvode, t_stop);
    if (flag != CV_SUCCESS) return solver_error(d, "CVodeSetStopTime", flag);
    double t_ret;
    flag = CVode(d->cvode, t_end, d->y, &t_ret, CV_ONE_STEP);
    if (flag < 0) return solver_failure(d, flag);
    int switched = process_instants(d, t, t_ret, &t_switch, &rc);
    if (rc) return rc;
    int restart = switched;
    if (switched) {
      N_VScale(1.0, d->ytmp, d->y);
      /* Events at t_ret still happen when the switch is at the same instant. */
      if (t_switch < t_ret) flag = CV_SUCCESS;
      t_ret = t_switch;
    }
    t = t_ret;
    if (flag == CV_ROOT_RETURN) {
      int dir[VC_MAX_ROOTS] = {0};
      d->stats.root_returns++;
      if ((flag = CVodeGetRootInfo(d->cvode, dir)) != CV_SUCCESS) return solver_error(d, "CVodeGetRootInfo", flag);
      vc_model_update_flags(&d->model, N_VGetArrayPointer(d->y), dir);
      vc_event_kind kinds[1];
      for (int i = 0, n = vc_model_root_events(&d->model, dir, kinds); i < n; i++)
        if ((rc = emit_event(d, t, kinds[i], 0.0, N_VGetArrayPointer(d->y)))) return rc;
      /* Re-initialise even when no flag changed: CVODE then treats a root
       * function that stays at zero (no flow) as inactive instead of failing. */
      restart = 1;
    } else if (flag == CV_TSTOP_RETURN && t < t_end) {
      if ((rc = handle_stop(d, t, kind, ek))) return rc;
      /* Effort boundaries and the end of the rise are kinks (the RHS stays
       * continuous): the solver continues; changes may jump, so re-initialise. */
      restart |= kind == STOP_CHANGE;
    }
    /* A switch may jump the flow direction over zero without a root. */
    if (restart) vc_model_sync_flags(&d->model, t, N_VGetArrayPointer(d->y));
    if (restart && t < t_end && (rc = reinit(d, t, d->y))) return rc;
  }
  accumulate_counters(d);
  d->stats.t_end = t;
  if (d->progress) d->progress(d->progress_ctx, t, t_end);
  return 0;
}

/* GSL's default error handler aborts, and library code must not: every GSL
 * status is checked instead. The handler is process-wide, so the first run
 * of the process switches it off (pthread_once) if the program left GSL's
 * default in place, and never touches it again; a handler the program
 * installs, before or after, stays. Saving and restoring it around each run
 * would race: a run that ends while another is under way would put the
 * aborting handler back under it. */
static pthread_once_t gsl_handler_once = PTHREAD_ONCE_INIT;

static void gsl_handler_off_once(void)
{
  gsl_error_handler_t *program = gsl_set_error_handler_off();
  if (program) gsl_set_error_handler(program);
}

/* One run of s; a positive status is the sink's (not converted). */
static int simulate_one(const vc_scenario *s, const vc_sink *sink, vc_progress_fn progress, void *progress_ctx,
                        vc_sim_stats *stats, vc_error *err)
{
  int rc;
  driver *d = calloc(1, sizeof *d);
  if (!d) return vc_error_set(err, VC_ENOMEM, NULL, 0, 0, "out of memory");
  d->scenario = s;
  d->sink = sink;
  d->progress = progress;
  d->progress_ctx = progress_ctx;
  d->err = err;
  vc_model_init(&d->model, s);
  if (d->model.gas.enabled) d->model.seeds = d->seeds; /* calloc: no seed valid yet */
  d->model.noise = &d->noise;
  rc = setup(d);
  if (!rc) rc = run(d);
  if (stats) *stats = d->stats;
  teardown(d);
  free(d);
  return rc;
}

/* ---- settle phase (params.h, VC_SETTLE_*) ---- */

#define SETTLE_DONE 1 /* the settle sink's status when it converged */

typedef struct settle_probe {
  int n;                      /* model states */
  double t0, sum_co2, sum_o2; /* window start; sums of the alveolar pressures over samples */
  long samples;
  double v_trigger, v_in;     /* volume at the last trigger; inspired volume in the window */
  int have_trigger;
  double hist[VC_SETTLE_STREAK][3]; /* means of the last windows: PACO2, PAO2, VE (L/s), oldest first */
  int windows;
  double trend[3];            /* least-squares trends per window over hist (VE relative to its mean) */
  int converged;
  double y[VC_STATE_MAX];     /* state at the last window's closing breath onset, or the last sample */
} settle_probe;

static int settle_sample(void *ctx, const vc_record *r)
{
  settle_probe *p = ctx;
  p->sum_co2 += r->o->pa_co2;
  p->sum_o2 += r->o->pa_o2;
  p->samples++;
  if (!p->windows) memcpy(p->y, r->y, sizeof(double) * (size_t)p->n);
  return 0;
}

/* Least-squares slopes of the VC_SETTLE_STREAK window means in p->hist. */
static void settle_trends(settle_probe *p)
{
  const int k = VC_SETTLE_STREAK;
  double xm = 0.5 * (k - 1), sxx = 0.0;
  for (int i = 0; i < k; i++) sxx += (i - xm) * (i - xm);
  for (int q = 0; q < 3; q++) {
    double sxy = 0.0, mean = 0.0;
    for (int i = 0; i < k; i++) {
      sxy += (i - xm) * p->hist[i][q];
      mean += p->hist[i][q] / k;
    }
    p->trend[q] = fabs(sxy / sxx);
    if (q == 2) p->trend[q] = mean > 0.0 ? p->trend[q] / mean : 0.0;
  }
}

static int settle_event(void *ctx, const vc_event *e)
{
  settle_probe *p = ctx;
  if (e->kind == VC_EV_CYCLE_FLOW || e->kind == VC_EV_CYCLE_TIME) {
    if (p->have_trigger) p->v_in += e->y[VC_X_VOLUME] - p->v_trigger;
    p->have_trigger = 0;
    return 0;
  }
  if (e->kind != VC_EV_TRIGGER_PATIENT && e->kind != VC_EV_TRIGGER_TIME) return 0;
  p->v_trigger = e->y[VC_X_VOLUME];
  p->have_trigger = 1;
  if (e->t - p->t0 < VC_SETTLE_WINDOW || !p->samples) return 0;
  memmove(p->hist[0], p->hist[1], sizeof(double) * 3 * (VC_SETTLE_STREAK - 1));
  double *m = p->hist[VC_SETTLE_STREAK - 1];
  m[0] = p->sum_co2 / (double)p->samples;
  m[1] = p->sum_o2 / (double)p->samples;
  m[2] = p->v_in / (e->t - p->t0);
  memcpy(p->y, e->y, sizeof(double) * (size_t)p->n);
  p->t0 = e->t;
  p->sum_co2 = p->sum_o2 = p->v_in = 0.0;
  p->samples = 0;
  if (++p->windows < VC_SETTLE_STREAK + 1) return 0; /* the first window holds the start's transient */
  settle_trends(p);
  p->converged = p->trend[0] <= VC_SETTLE_TOL_PCO2 && p->trend[1] <= VC_SETTLE_TOL_PO2 && p->trend[2] <= VC_SETTLE_TOL_VE;
  return p->converged ? SETTLE_DONE : 0;
}

/* The state of the last sample (a run whose last output instant is its end). */
static int last_sample(void *ctx, const vc_record *r)
{
  settle_probe *p = ctx;
  memcpy(p->y, r->y, sizeof(double) * (size_t)p->n);
  return 0;
}

/* Runs the settle phase of s and leaves its end state in *out (s's copy with
 * the initial state set); the phase's figures go to st. A prescribed effort
 * is settled at its mean period (rate_cv 0) and, once converged, rerun to the
 * next whole number of periods, so that the run starts at the effort phase
 * of t = 0; otherwise the phase ends at a breath onset. */
static int settle(const vc_scenario *s, vc_scenario *out, vc_sim_stats *st, vc_error *err)
{
  settle_probe *p = calloc(1, sizeof *p);
  if (!p) return vc_error_set(err, VC_ENOMEM, NULL, 0, 0, "out of memory");
  *out = *s;
  size_t first = 0; /* the settings at t = 0: the changes due then, not the later ones */
  while (first < s->n_changes && s->changes[first].at <= 0.0) first++;
  out->n_changes = first;
  out->gas.v_tissue /= VC_SETTLE_SPEEDUP;
  out->effort.rate_cv = 0.0;
  out->duration = VC_SETTLE_MAX;
  out->output_rate = 10.0; /* Hz: the window means of the alveolar pressures */
  vc_model m;
  vc_model_init(&m, out);
  p->n = m.n_states;
  vc_sink sink = {settle_sample, settle_event, p};
  vc_sim_stats ss;
  int rc = simulate_one(out, &sink, NULL, NULL, &ss, err);
  if (rc == SETTLE_DONE) rc = 0;
  else if (rc > 0) rc = vc_error_set(err, VC_EINVAL, NULL, 0, 0, "the settle phase stopped (%d)", rc);
  if (!rc && !s->centre.enabled && s->effort.shape != VC_EFFORT_NONE) {
    double period = 1.0 / s->effort.rate;
    out->duration = period * ceil(ss.t_end / period - 1e-9);
    out->output_rate = ceil(10.0 * out->duration) / out->duration; /* an output instant at the end */
    vc_sink last = {last_sample, NULL, p};
    long steps = ss.steps;
    rc = simulate_one(out, &last, NULL, NULL, &ss, err);
    ss.steps += steps;
  }
  if (!rc) {
    *out = *s;
    out->n_initial = p->n;
    memcpy(out->initial, p->y, sizeof(double) * (size_t)p->n);
    st->settled = 1;
    st->settle_converged = p->converged;
    st->settle_windows = p->windows;
    st->settle_time = ss.t_end;
    st->settle_steps = ss.steps;
    st->settle_dpco2 = p->trend[0];
    st->settle_dpo2 = p->trend[1];
    st->settle_dve = p->trend[2];
  }
  free(p);
  return rc;
}

int vc_settle(const vc_scenario *s, vc_scenario *out, vc_sim_stats *stats, vc_error *err)
{
  pthread_once(&gsl_handler_once, gsl_handler_off_once);
  vc_sim_stats phase = {0};
  int rc = vc_scenario_check(s, err);
  if (!rc && s->settle && s->gas.enabled && !s->n_initial) rc = settle(s, out, &phase, err);
  else if (!rc) *out = *s;
  if (stats) *stats = phase;
  return rc;
}

int vc_simulate_progress(const vc_scenario *s, const vc_sink *sink, vc_progress_fn progress, void *progress_ctx,
                         vc_sim_stats *stats, vc_error *err)
{
  vc_sim_stats st = {0}, phase = {0};
  vc_scenario *settled = malloc(sizeof *settled);
  int rc = settled ? vc_settle(s, settled, &phase, err) : vc_error_set(err, VC_ENOMEM, NULL, 0, 0, "out of memory");
  if (!rc) rc = simulate_one(settled, sink, progress, progress_ctx, &st, err);
  if (rc > 0 || (rc < 0 && err && err->code == VC_OK))
    rc = vc_error_set(err, rc > 0 ? VC_EINVAL : rc, NULL, 0, 0, "the output sink stopped the run at t = %g s (%d)",
                      st.t_end, rc);
  st.settled = phase.settled;
  st.settle_converged = phase.settle_converged;
  st.settle_windows = phase.settle_windows;
  st.settle_time = phase.settle_time;
  st.settle_steps = phase.settle_steps;
  st.settle_dpco2 = phase.settle_dpco2;
  st.settle_dpo2 = phase.settle_dpo2;
  st.settle_dve = phase.settle_dve;
  if (stats) *stats = st;
  free(settled);
  return rc;
}

int vc_simulate(const vc_scenario *s, const vc_sink *sink, vc_sim_stats *stats, vc_error *err)
{
  return vc_simulate_progress(s, sink, NULL, NULL, stats, err);
}
