/* test_gas.c — physiological behaviour of the whole gas-exchange model
 * (src/model/gas.c with blood.c, driven by vc_simulate and vc_steady_state).
 *
 * The seed's healthy patient (validation/patients/seed/healthy.yaml: its
 * values) with the default gas-exchange forms (in-vivo buffer,
 * supply-dependent VO2) on an ideal volume-controlled source, passive. Each test states the magnitude it
 * expects and prints the numbers (print_message) so the log carries them:
 *   1 rest on room air settles by itself to normal blood gases;
 *   2 mass balance: lung O2 uptake and CO2 output equal the metabolic rates;
 *   3 acute respiratory acidosis (inspired CO2): PaCO2 40 → 60 lowers pH ≈ 0.15 (Brackett);
 *   4 more shunt lowers PaO2, hardly PaCO2;
 *   5 alveolar dead space widens the PaCO2–etCO2 gap;
 *   6 a cardiac-output step moves etCO2 (direction reported, not asserted);
 *   7 fever shifts the O2 dissociation curve right (blood and model);
 *   8 pressure control: stiffer lungs or higher resistance lower VT, raise PaCO2;
 *   9 the stationarity criterion can fail;
 *  10 SpO2 noise is deterministic per seed and stays in [0, 1].
 * Baseline ventilation: VT 0.5 L at 18 /min, I:E 1:2 (VA = 18·(0.5 − 0.15) =
 * 6.3 L/min), the rate at which this model's PaCO2 is ≈ 40 mmHg; the
 * alveolar-equation VA of 5.6 L/min (0.863·VCO2/40) gives PaCO2 ≈ 45.6
 * (test 2 prints it).
 * Cost at -O2: about 8 s (twelve steady states, most of 1200 + 420 s, one
 * settling run and a few short runs); deterministic (fixed seeds).
 * Internal units L, s, mmHg, mol, mol/L; metabolic rates mol/s.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vc_test.h" /* VC_ASSERT_NEAR, VC_ASSERT_REL: double precision */
#include "ventcred/blood.h"
#include "ventcred/config.h"
#include "ventcred/gasval.h"
#include "ventcred/sim.h"
#include "ventcred/units.h"
#include "model/noise.h"

#define PATIENT "validation/patients/seed/healthy.yaml" /* the seed's values, on which the pins were measured */
#define VENTILATOR "validation/ventilators/vc500-peep5.yaml"
#define SETTLE 1200.0    /* s, settling run of vc_steady_state (slow stores / 20) */
#define FINAL 420.0      /* s, final run: 7 windows, the first (restart transient) is not judged */
#define BASE_RR 18.0     /* 1/min */

/* ------------------------------------------------------------------ helpers */

static vc_scenario *load(void)
{
  vc_scenario *s = malloc(sizeof *s);
  assert_non_null(s);
  vc_error err = {0};
  int rc = vc_scenario_from_files(PATIENT, VENTILATOR, s, &err);
  if (rc) fail_msg("loading %s + %s: %s", PATIENT, VENTILATOR, err.message);
  /* the forms under test, as the pins were measured (the seed set's file
   * selects the seed's in-vitro buffer and fixed VO2) */
  s->gas.acid_base = VC_BLOOD_BUFFER_IN_VIVO;
  s->gas.vo2_form = VC_VO2_SUPPLY_DEPENDENT;
  return s;
}

/* Ideal volume control, passive patient, VT vt at rr breaths/min, I:E 1:2. */
static void set_vc(vc_scenario *s, double vt, double rr)
{
  double period = 60.0 / rr;
  s->vent.mode = VC_MODE_VC;
  s->vent.ideal_source = 1;
  s->vent.vt_set = vt;
  s->vent.t_insp = period / 3.0;
  s->vent.t_exp = 2.0 * period / 3.0;
  s->effort.shape = VC_EFFORT_NONE;
}

/* Ideal pressure control, passive: PEEP of the file + dp_cmh2o, Ti, Te. */
static void set_pc(vc_scenario *s, double dp_cmh2o, double ti, double te)
{
  s->vent.mode = VC_MODE_PC;
  s->vent.ideal_source = 1;
  s->vent.p_insp = dp_cmh2o * VC_CMH2O;
  s->vent.t_insp = ti;
  s->vent.t_exp = te;
  s->effort.shape = VC_EFFORT_NONE;
}

static void steady(const vc_scenario *s, double settle, double final, vc_steady *st)
{
  vc_error err = {0};
  int rc = vc_steady_state(s, settle, final, st, &err);
  if (rc) fail_msg("vc_steady_state: %s (%d)", err.message, rc);
}

static void print_steady(const char *label, const vc_steady *st)
{
  print_message("[%s] stationary %d (drift PAO2 %.4f, PACO2 %.4f mmHg; tol %.2f)\n", label, st->stationary,
                st->drift_pa_o2, st->drift_pa_co2, VC_STEADY_TOL);
  print_message("[%s] PAO2 %.2f / PACO2 %.2f mmHg (time mean), %.2f / %.2f (expiratory-flow weighted)\n", label,
                st->pa_o2, st->pa_co2, st->pa_o2_exp, st->pa_co2_exp);
  print_message("[%s] arterial PO2 %.2f PCO2 %.2f mmHg pH %.4f SO2 %.4f HCO3 %.2f mmol/L BE %.2f mmol/L\n", label,
                st->part_o2, st->part_co2, st->ph_art, st->so2_art, st->hco3_art * 1e3, st->be_art * 1e3);
  print_message("[%s] mixed venous PO2 %.2f PCO2 %.2f mmHg pH %.4f SO2 %.4f; etCO2 %.2f mmHg\n", label,
                st->pven_o2, st->pven_co2, st->ph_ven, st->so2_ven, st->etco2);
  print_message("[%s] PaCO2 - PACO2(exp) %.2f, PaCO2 - etCO2 %.2f mmHg; VO2 lung/met - 1 = %.2e, "
                "VCO2 lung/met - 1 = %.2e\n",
                label, st->part_co2 - st->pa_co2_exp, st->part_co2 - st->etco2, st->vo2_lung / st->vo2_met - 1.0,
                st->vco2_lung / st->vco2_met - 1.0);
}

/* The baseline steady state (RR 18, VT 0.5, room air), computed once. */
static vc_steady baseline;
static int have_baseline;

static const vc_steady *get_baseline(void)
{
  if (!have_baseline) {
    vc_scenario *s = load();
    set_vc(s, 0.5, BASE_RR);
    steady(s, SETTLE, FINAL, &baseline);
    free(s);
    have_baseline = 1;
    print_steady("baseline RR 18 VT 0.5", &baseline);
  }
  return &baseline;
}

/* Sink: the last state, breath-onset capnograph readings, tidal volume, and
 * flow-direction flips to "inspiring" during the expiratory phase. */
#define MAX_ONSETS 512
typedef struct probe {
  int n;
  double y[VC_STATE_MAX];
  double pdry;
  double t_onset[MAX_ONSETS], etco2[MAX_ONSETS];
  int n_onsets;
  double v_trigger, vt;
  int last_inspiring;
  long flips_in_exp, breaths;
  double t_ignore; /* flips and breaths before this are not counted */
} probe;

static int probe_sample(void *ctx, const vc_record *r)
{
  probe *p = ctx;
  memcpy(p->y, r->y, sizeof(double) * (size_t)p->n);
  int ins = r->model->gs.inspiring;
  if (r->t > p->t_ignore && ins && !p->last_inspiring && r->phase == VC_PHASE_EXP) p->flips_in_exp++;
  p->last_inspiring = ins;
  return 0;
}

static int probe_event(void *ctx, const vc_event *e)
{
  probe *p = ctx;
  if (e->kind == VC_EV_TRIGGER_TIME) {
    p->v_trigger = e->y[VC_X_VOLUME];
    if (e->t > p->t_ignore) p->breaths++;
    if (p->n_onsets < MAX_ONSETS) {
      p->t_onset[p->n_onsets] = e->t;
      p->etco2[p->n_onsets++] = e->y[VC_X_CAPNO] * p->pdry;
    }
  } else if (e->kind == VC_EV_CYCLE_TIME) {
    p->vt = e->y[VC_X_VOLUME] - p->v_trigger;
  }
  return 0;
}

static void run_probe(const vc_scenario *s, probe *p)
{
  vc_model m;
  vc_model_init(&m, s);
  p->n = m.n_states;
  p->pdry = s->gas.p_atm - s->gas.p_h2o;
  p->last_inspiring = 0;
  vc_sink sink = {probe_sample, probe_event, p};
  vc_error err = {0};
  int rc = vc_simulate(s, &sink, NULL, &err);
  if (rc) fail_msg("vc_simulate: %s (%d)", err.message, rc);
}

/* The end state of a settling run as vc_steady_state makes it (slow stores
 * scaled by 1/20: the steady state does not depend on them), in s->initial. */
static void settle_into(vc_scenario *s, double t_settle)
{
  vc_scenario *w = malloc(sizeof *w);
  probe *p = calloc(1, sizeof *p);
  assert_non_null(w);
  assert_non_null(p);
  *w = *s;
  w->n_changes = 0;
  w->gas.v_tissue /= 20.0;
  w->gas.v_brain /= 20.0;
  w->gas.tau_csf /= 20.0;
  double period = s->vent.t_insp + s->vent.t_exp;
  w->duration = ceil(t_settle / period) * period;
  w->output_rate = 1.0;
  run_probe(w, p);
  s->n_initial = p->n;
  memcpy(s->initial, p->y, sizeof s->initial);
  free(p);
  free(w);
}

/* Mechanics only: VT of the last of a few breaths, and the flow-direction
 * flips of the gas model in expiration (after the first breath). */
static double tidal_volume(const vc_scenario *s0, long *flips, long *breaths)
{
  vc_scenario *s = malloc(sizeof *s);
  probe *p = calloc(1, sizeof *p);
  assert_non_null(s);
  assert_non_null(p);
  *s = *s0;
  s->n_changes = 0;
  s->duration = 10.0 * (s->vent.t_insp + s->vent.t_exp);
  s->output_rate = 100.0;
  p->t_ignore = s->vent.t_insp + s->vent.t_exp - 1e-6;
  run_probe(s, p);
  double vt = p->vt;
  if (flips) *flips = p->flips_in_exp;
  if (breaths) *breaths = p->breaths;
  free(p);
  free(s);
  return vt;
}

/* ------------------------------------------------------------------ 1 */

/* Resting healthy adult, room air, VT 0.5 L at 18 /min (VA 6.3 L/min): the
 * model reaches a stationary state by itself with normal blood gases.
 * Expected (this model): PaCO2 ≈ 40.6, pH ≈ 7.395, PaO2 ≈ 93, SaO2 ≈ 0.959,
 * PvO2 ≈ 34.7, PvCO2 ≈ 51.5, SvO2 ≈ 0.63 (low: VO2 0.30 L/min with Hb
 * 12.9 g/dL at Q 5 L/min gives a-vDO2 6 mL/dL). Asserted: these within
 * 1 mmHg, 0.01, 3 mmHg, 0.005, 1.5 mmHg, 1.5 mmHg and 0.02 (2-3 %; the run
 * is deterministic), and inside the normal ranges PaCO2 35–45, pH
 * 7.35–7.45, PaO2 75–105, SaO2 ≥ 0.93, PvO2 30–45, PvCO2 40–60. */
static void test_rest_normal_gases(void **state)
{
  (void)state;
  const vc_steady *st = get_baseline();
  assert_int_equal(st->stationary, 1);
  assert_true(st->drift_pa_o2 <= VC_STEADY_TOL && st->drift_pa_co2 <= VC_STEADY_TOL);
  assert_true(st->part_co2 >= 35.0 && st->part_co2 <= 45.0);
  assert_true(st->ph_art >= 7.35 && st->ph_art <= 7.45);
  assert_true(st->part_o2 >= 75.0 && st->part_o2 <= 105.0);
  assert_true(st->so2_art >= 0.93);
  assert_true(st->pven_o2 >= 30.0 && st->pven_o2 <= 45.0);
  assert_true(st->pven_co2 >= 40.0 && st->pven_co2 <= 60.0);
  VC_ASSERT_NEAR(st->part_co2, 40.6, 1.0);
  VC_ASSERT_NEAR(st->ph_art, 7.395, 0.01);
  VC_ASSERT_NEAR(st->part_o2, 93.0, 3.0);
  VC_ASSERT_NEAR(st->so2_art, 0.959, 0.005);
  VC_ASSERT_NEAR(st->pven_o2, 34.7, 1.5);
  VC_ASSERT_NEAR(st->pven_co2, 51.5, 1.5);
  VC_ASSERT_NEAR(st->so2_ven, 0.63, 0.02);
  /* Arterial above mixed venous O2, below it CO2; normal base excess kept. */
  assert_true(st->part_o2 > st->pven_o2 && st->part_co2 < st->pven_co2);
  /* The blood's base excess on the in-vivo line near PCO2 40 (±0.5 mmol/L). */
  VC_ASSERT_NEAR(st->be_art, 0.0, 5e-4);
}

/* ------------------------------------------------------------------ 2 */

/* Mass balance at steady state: lung O2 uptake equals total consumption
 * within 0.1 % and lung CO2 output equals production within 0.5 %
 * (observed: O2 within 2.2e-4, CO2 within 2.4e-3; the CO2 stores are slow,
 * so CO2 is the harder one). Checked at the baseline
 * and at the alveolar-equation ventilation VA = 5.6 L/min (16 /min), where
 * this model gives PaCO2 ≈ 45.6 mmHg (printed: not normal). */
static void test_mass_balance(void **state)
{
  (void)state;
  const vc_steady *b = get_baseline();
  vc_scenario *s = load();
  set_vc(s, 0.5, 16.0);
  vc_steady st;
  steady(s, SETTLE, FINAL, &st);
  print_steady("VA 5.6 L/min (16 /min)", &st);
  print_message("metabolic VO2 %.4e mol/s (%.1f mL/min STPD), VCO2 %.4e mol/s (%.1f mL/min)\n", st.vo2_met,
                st.vo2_met * 22414.0 * 60.0, st.vco2_met, st.vco2_met * 22414.0 * 60.0);
  const vc_steady *runs[2] = {b, &st};
  for (int i = 0; i < 2; i++) {
    assert_int_equal(runs[i]->stationary, 1);
    VC_ASSERT_REL(runs[i]->vo2_lung, runs[i]->vo2_met, 0.001);
    VC_ASSERT_REL(runs[i]->vco2_lung, runs[i]->vco2_met, 0.005);
  }
  /* The rates are the file's 0.25 + 0.05 L/min O2 and 0.21 + 0.05 L/min CO2. */
  VC_ASSERT_REL(st.vo2_met, 0.30 / VC_MOLAR_VOLUME / 60.0, 1e-9);
  VC_ASSERT_REL(st.vco2_met, 0.26 / VC_MOLAR_VOLUME / 60.0, 1e-9);
  free(s);
}

/* ------------------------------------------------------------------ 3 */

/* Acute respiratory acidosis: FiCO2 0.027 at the baseline ventilation raises
 * PaCO2 from ≈ 40.5 to ≈ 59.6 mmHg (+19.1; asserted +-1 mmHg). The whole-body
 * (in-vivo) CO2 titration curve of normal man (Brackett, Cohen & Schwartz
 * 1965, N Engl J Med 272:6 [S: slopes as quoted]): HCO3 +0.1 mmol/L and H+
 * +0.75 nmol/L per mmHg, pH −0.15 for +20 mmHg. Asserted per mmHg of the
 * model's rise: ΔpH/ΔPaCO2 −0.0075 ± 0.00075, ΔHCO3/ΔPaCO2 0.1 ± 0.025
 * mmol/L, ΔH+/ΔPaCO2 0.75 ± 0.08 nmol/L (the tolerances of test_blood.c:
 * about a third of the way to the in-vitro line, −0.0061, 0.16, 0.65, which
 * the landed model followed and which fails). Model: −0.0072, 0.10, 0.77. */
static void test_acute_respiratory_acidosis(void **state)
{
  (void)state;
  const vc_steady *b = get_baseline();
  vc_scenario *s = load();
  set_vc(s, 0.5, BASE_RR);
  s->gas.fico2 = 0.027;
  vc_steady st;
  steady(s, SETTLE, FINAL, &st);
  print_steady("FiCO2 0.027", &st);
  double dpco2 = st.part_co2 - b->part_co2, dph = st.ph_art - b->ph_art;
  double dhco3 = 1e3 * (st.hco3_art - b->hco3_art), dh = pow(10.0, 9.0 - st.ph_art) - pow(10.0, 9.0 - b->ph_art);
  print_message("PaCO2 %.2f -> %.2f (+%.2f) mmHg, pH %.4f -> %.4f (%.4f, %.5f per mmHg), HCO3 +%.2f mmol/L "
                "(%.3f per mmHg), H+ %.3f nmol/L per mmHg\n",
                b->part_co2, st.part_co2, dpco2, b->ph_art, st.ph_art, dph, dph / dpco2, dhco3, dhco3 / dpco2,
                dh / dpco2);
  VC_ASSERT_NEAR(dpco2, 19.1, 1.0);
  VC_ASSERT_NEAR(dph / dpco2, -0.0075, 0.00075);
  VC_ASSERT_NEAR(dhco3 / dpco2, 0.1, 0.025);
  VC_ASSERT_NEAR(dh / dpco2, 0.75, 0.08);
  free(s);
}

/* ------------------------------------------------------------------ 4 */

/* Total shunt 0.04 → 0.25 at the same ventilation: PaO2 falls ≈ 93 → 55
 * (−38; asserted −38 +- 4 mmHg), PaCO2 rises by ≈ 2.2 (asserted +- 0.5 mmHg:
 * shunted venous blood carries PvCO2 ≈ 54 into the arterial mix). */
static void test_shunt(void **state)
{
  (void)state;
  const vc_steady *b = get_baseline();
  vc_scenario *s = load();
  set_vc(s, 0.5, BASE_RR);
  s->gas.f_shunt = 0.25;
  s->gas.f_fshunt = 0.0;
  vc_steady st;
  steady(s, SETTLE, FINAL, &st);
  print_steady("shunt 0.25", &st);
  print_message("shunt 0.04 -> 0.25: PaO2 %.2f -> %.2f (%.2f), PaCO2 %.2f -> %.2f (%+.2f) mmHg\n", b->part_o2,
                st.part_o2, st.part_o2 - b->part_o2, b->part_co2, st.part_co2, st.part_co2 - b->part_co2);
  assert_int_equal(st.stationary, 1);
  VC_ASSERT_NEAR(st.part_o2 - b->part_o2, -38.0, 4.0);
  VC_ASSERT_NEAR(st.part_co2 - b->part_co2, 2.2, 0.5);
  free(s);
}

/* ------------------------------------------------------------------ 5 */

/* Alveolar dead space f_VD 0 → 0.3 with the same ventilator settings: VA
 * falls by 30 %, PaCO2 rises (≈ 40.6 → 56.4), and the capnograph, which sees
 * alveolar gas diluted by dead-space gas, does not move (39.14 → 39.14):
 * the PaCO2–etCO2 gap grows ≈ 1.4 → 17.2. Asserted: PaCO2 and the gap up
 * by 15.8 +- 1.6 mmHg, etCO2 within 0.2 mmHg. The seed's
 * narrative says alveolar dead space raises etCO2: the model does not. */
static void test_dead_space_gap(void **state)
{
  (void)state;
  const vc_steady *b = get_baseline();
  vc_scenario *s = load();
  set_vc(s, 0.5, BASE_RR);
  s->gas.f_vd = 0.3;
  vc_steady st;
  steady(s, SETTLE, FINAL, &st);
  print_steady("f_VD 0.3", &st);
  double gap0 = b->part_co2 - b->etco2, gap1 = st.part_co2 - st.etco2;
  print_message("f_VD 0 -> 0.3: PaCO2 %.2f -> %.2f, etCO2 %.2f -> %.2f, gap %.2f -> %.2f mmHg (+%.2f)\n",
                b->part_co2, st.part_co2, b->etco2, st.etco2, gap0, gap1, gap1 - gap0);
  assert_int_equal(st.stationary, 1);
  assert_true(isfinite(gap0) && isfinite(gap1));
  VC_ASSERT_NEAR(gap1 - gap0, 15.8, 1.6);
  VC_ASSERT_NEAR(st.part_co2 - b->part_co2, 15.8, 1.6);
  VC_ASSERT_NEAR(st.etco2, b->etco2, 0.2);
  free(s);
}

/* ------------------------------------------------------------------ 6 */

/* Mean of the breath-onset etCO2 readings in [t0, t1). */
static double mean_etco2(const probe *p, double t0, double t1, int *n)
{
  double sum = 0.0;
  int k = 0;
  for (int i = 0; i < p->n_onsets; i++)
    if (p->t_onset[i] >= t0 && p->t_onset[i] < t1) sum += p->etco2[i], k++;
  if (n) *n = k;
  return k ? sum / k : NAN;
}

/* Cardiac output 5 → 3 L/min at fixed ventilation, from the baseline steady
 * state (the real model from the settled state; the step at 90 s, after the
 * restart transient of the first breaths). Physiology: less blood brings
 * less CO2 to the lung at once, so etCO2 falls, then recovers as venous CO2
 * accumulates. Observed: −4.2 mmHg within 45 s (39.2 → 35.0), recovering
 * ≈ 0.15 mmHg/min, 9 % of the fall by 3 min (the 39 L tissue store fills
 * slowly). Asserted with a fixed VO2: the minute after the step 4.2 +- 0.4
 * mmHg below the baseline, and 1 +- 3 % of the fall recovered by 3 min (9 %
 * with the whole-blood buffer line: on the in-vivo line the falling alveolar
 * PCO2 raises the blood's base excess, which holds PCO2 down for about a
 * minute); with the supply-dependent VO2 less is recovered. */
static void test_cardiac_output_etco2(void **state)
{
  (void)state;
  const double t_step = 90.0, t_end = t_step + 180.0;
  vc_scenario *s = load();
  set_vc(s, 0.5, BASE_RR);
  settle_into(s, SETTLE);
  {
    vc_model m;
    vc_model_init(&m, s);
    vc_blood_report br;
    vc_model_blood(&m, s->initial, &br);
    print_message("settled state at end-expiration: PACO2 %.2f, end-capillary PCO2 %.2f, PaCO2 %.2f, "
                  "PvCO2 %.2f mmHg\n",
                  s->initial[VC_X_FA_CO2] * (s->gas.p_atm - s->gas.p_h2o), br.capillary.pco2, br.arterial.pco2,
                  br.venous.pco2);
  }
  s->duration = t_end;
  s->output_rate = 10.0;
  s->n_changes = 1;
  s->changes[0] = (vc_change){.at = t_step, .kind = VC_CHANGE_SETTING, .setting = VC_SET_CARDIAC_OUTPUT,
                              .value = 3.0 / 60.0};
  probe *p = calloc(1, sizeof *p);
  assert_non_null(p);
  /* With the supply-dependent VO2 (default), CO 3 L/min delivers 7.5 mL/kg/min
   * of O2, below the critical 8.2 (Shibutani 1983): tissue VO2 and VCO2 fall
   * and etCO2 recovers less than with a fixed VO2 (checked below). */
  run_probe(s, p);
  double recovered_supply;
  {
    double b0 = mean_etco2(p, 45.0, t_step, NULL), m3 = mean_etco2(p, t_end - 10.0, t_end + 1.0, NULL), lo = HUGE_VAL;
    for (int i = 0; i < p->n_onsets; i++)
      if (p->t_onset[i] > t_step && p->t_onset[i] <= t_step + 120.0) lo = fmin(lo, p->etco2[i]);
    recovered_supply = (m3 - lo) / (b0 - lo);
  }
  memset(p, 0, sizeof *p);
  s->gas.vo2_form = VC_VO2_FIXED;
  run_probe(s, p);
  int n0, n1, n2, n3;
  double base = mean_etco2(p, 45.0, t_step, &n0);
  double first_min = mean_etco2(p, t_step + 50.0, t_step + 60.0, &n1);
  double lowest = HUGE_VAL, t_low = NAN, max_dev = 0.0;
  for (int i = 0; i < p->n_onsets; i++) {
    double t = p->t_onset[i];
    if (t <= t_step || t > t_step + 120.0) continue;
    if (p->etco2[i] < lowest) lowest = p->etco2[i], t_low = t;
    max_dev = fmax(max_dev, fabs(p->etco2[i] - base));
  }
  double min2 = mean_etco2(p, t_step + 110.0, t_step + 120.0, &n2);
  double min3 = mean_etco2(p, t_end - 10.0, t_end + 1.0, &n3);
  print_message("etCO2 before %.2f (%d breaths), at 1 min %.2f (%+.2f), lowest %.2f at +%.0f s, at 2 min %.2f, "
                "at 3 min %.2f (%+.2f vs baseline)\n",
                base, n0, first_min, first_min - base, lowest, t_low - t_step, min2, min3, min3 - base);
  print_message("direction: %s; recovered %.0f %% of the fall by 3 min\n",
                first_min < base ? "lower CO -> lower etCO2" : "lower CO -> higher etCO2",
                100.0 * (min3 - lowest) / (base - lowest));
  assert_true(n0 >= 10 && n1 >= 2 && n2 >= 2 && n3 >= 2);
  assert_true(isfinite(base) && base > 30.0 && base < 50.0);
  /* Baseline flat before the step. */
  VC_ASSERT_NEAR(mean_etco2(p, 45.0, 67.5, NULL), mean_etco2(p, 67.5, t_step, NULL), 0.1);
  assert_true(max_dev > 1.0);
  VC_ASSERT_NEAR(first_min - base, -4.2, 0.4);
  VC_ASSERT_NEAR((min3 - lowest) / (base - lowest), 0.01, 0.03);
  print_message("supply-dependent VO2: recovered %.0f %% of the fall by 3 min\n", 100.0 * recovered_supply);
  assert_true(recovered_supply < (min3 - lowest) / (base - lowest));
  free(p);
  free(s);
}

/* ------------------------------------------------------------------ 7 */

/* Fever 39 vs 37 °C. Blood: at the same PO2, pH and PCO2 the saturation is
 * lower (Severinghaus: P50 × 10^0.048 ≈ +3 mmHg; SO2 −5.5 points at PO2
 * 40, −1.1 at PO2 93; asserted +- 0.5 and 0.2 points). Model at the same
 * ventilation and metabolic rates: the lower SaO2 lowers CaO2 and with the
 * same a-v content difference (Fick) SvO2 is lower (observed −0.0086,
 * asserted +- 30 %), while PvO2 is higher (+3.6 mmHg, asserted +- 10 %,
 * right-shifted curve). p_h2o is kept at 47 mmHg (the model's 37 °C value). */
static void test_fever_right_shift(void **state)
{
  (void)state;
  vc_blood_params bp;
  vc_blood_defaults(&bp);
  static const double po2[] = {27.0, 40.0, 60.0, 93.0};
  for (size_t i = 0; i < sizeof po2 / sizeof po2[0]; i++) {
    double s37 = vc_blood_so2(&bp, po2[i], 7.40, 40.0, 37.0), s39 = vc_blood_so2(&bp, po2[i], 7.40, 40.0, 39.0);
    print_message("PO2 %5.1f: SO2 37 °C %.4f, 39 °C %.4f (%+.4f)\n", po2[i], s37, s39, s39 - s37);
    assert_true(s39 < s37);
    if (po2[i] == 40.0) VC_ASSERT_NEAR(s39 - s37, -0.055, 0.005);
    if (po2[i] == 93.0) VC_ASSERT_NEAR(s39 - s37, -0.011, 0.002);
  }
  const vc_steady *b = get_baseline();
  vc_scenario *s = load();
  set_vc(s, 0.5, BASE_RR);
  s->gas.temp = 39.0;
  vc_steady st;
  steady(s, SETTLE, FINAL, &st);
  print_steady("39 °C", &st);
  print_message("37 -> 39 °C: SaO2 %.4f -> %.4f, SvO2 %.4f -> %.4f, PaO2 %.2f -> %.2f, PvO2 %.2f -> %.2f\n",
                b->so2_art, st.so2_art, b->so2_ven, st.so2_ven, b->part_o2, st.part_o2, b->pven_o2, st.pven_o2);
  assert_int_equal(st.stationary, 1);
  assert_true(st.so2_ven < b->so2_ven);
  assert_true(st.so2_art < b->so2_art);
  assert_true(st.pven_o2 > b->pven_o2);
  VC_ASSERT_REL(st.so2_ven - b->so2_ven, -0.0086, 0.3);
  VC_ASSERT_REL(st.pven_o2 - b->pven_o2, 3.6, 0.1);
  free(s);
}

/* ------------------------------------------------------------------ 8 */

/* Pressure control (ideal source, ΔP 15 cmH2O above PEEP 5, rise 0.2 s),
 * FiO2 0.4 so that the hypoventilated cases stay in a physiological O2
 * range. Elastance (lung and chest wall) doubled at Ti 0.8 s, Te 1.2 s
 * (30 /min): VT 0.47 → 0.26 L (−44 %; the plateau halves, the rise time
 * keeps the baseline below it), PaCO2 ≈ 28 → 72 mmHg. Resistance (airway,
 * both directions) tripled at the short Ti 0.6 s, Te 2.4 s: VT 0.40 → 0.33 L
 * (−19 %), PaCO2 ≈ 50 → 68. The hypercapnic runs are not stationary after
 * 1200 s of settling: their PaCO2 still rises, so the rises asserted are
 * lower bounds (35 and 15 mmHg, 80 % of the +43.6 and +18.8 measured); the
 * VT falls are asserted as 0.40–0.55 and 0.19 +- 0.03. Te is kept short of ~15 expiratory time constants: when the
 * expiratory flow has decayed to ~0 long before the next breath, the gas
 * model's flow-direction root chatters (flips to 'inspiring' in expiration,
 * printed here, expected 0) and can stop CVODE with CV_ILL_INPUT (doubled
 * elastance at Ti 1 s, Te 2 s does so in the sanitizer build). */
static void test_pc_mechanics(void **state)
{
  (void)state;
  if (!vc_test_full()) skip(); /* a sweep of minutes under valgrind: plain and sanitizer runs */
  struct pc_case {
    const char *name;
    double ti, te, e_factor, r_factor;
  } cases[4] = {{"PC Ti 0.8 baseline", 0.8, 1.2, 1.0, 1.0},
                {"PC Ti 0.8 elastance x2", 0.8, 1.2, 2.0, 1.0},
                {"PC Ti 0.6 baseline", 0.6, 2.4, 1.0, 1.0},
                {"PC Ti 0.6 resistance x3", 0.6, 2.4, 1.0, 3.0}};
  double vt[4], paco2[4];
  vc_scenario *s = load();
  vc_scenario *base = load();
  for (int i = 0; i < 4; i++) {
    *s = *base;
    set_pc(s, 15.0, cases[i].ti, cases[i].te);
    s->gas.fio2 = 0.4;
    s->lung.e_lung *= cases[i].e_factor;
    s->lung.e_cw *= cases[i].e_factor;
    s->lung.r_insp *= cases[i].r_factor;
    s->lung.r_exp *= cases[i].r_factor;
    long flips = 0, breaths = 0;
    vt[i] = tidal_volume(s, &flips, &breaths);
    vc_steady st;
    steady(s, SETTLE, FINAL, &st);
    paco2[i] = st.part_co2;
    print_message("[%s] VT %.4f L (t_rise %.2f s)\n", cases[i].name, vt[i], s->vent.t_rise);
    print_message("[%s] gas-model flow reversals to 'inspiring' during expiration: %ld in %ld breaths\n",
                  cases[i].name, flips, breaths);
    print_steady(cases[i].name, &st);
  }
  double dvt_e = 1.0 - vt[1] / vt[0], dvt_r = 1.0 - vt[3] / vt[2];
  print_message("elastance x2: VT -%.1f %%, PaCO2 %.2f -> %.2f (%+.2f) mmHg\n", 100.0 * dvt_e, paco2[0], paco2[1],
                paco2[1] - paco2[0]);
  print_message("resistance x3 at Ti 0.6 s: VT -%.1f %%, PaCO2 %.2f -> %.2f (%+.2f) mmHg\n", 100.0 * dvt_r,
                paco2[2], paco2[3], paco2[3] - paco2[2]);
  assert_true(vt[0] > 0.42 && vt[0] < 0.55);
  assert_true(dvt_e >= 0.40 && dvt_e <= 0.55);
  assert_true(paco2[1] - paco2[0] > 35.0);
  VC_ASSERT_NEAR(dvt_r, 0.19, 0.03);
  assert_true(paco2[3] - paco2[2] > 15.0);
  free(base);
  free(s);
}

/* ------------------------------------------------------------------ 9 */

/* The stationarity criterion can fail: halving the baseline alveolar
 * ventilation (VT 0.325 L at 18 /min, VA 3.15 L/min) and settling only 60 s
 * from the model's initial state (PaCO2 40) leaves PACO2 rising through the
 * final 360 s (observed drift ≈ 3.3 mmHg ≫ 0.1, asserted +- 30 %; 2.1 with
 * the whole-blood buffer line, whose CO2 store per mmHg is larger): not
 * stationary. A final run
 * shorter than VC_STEADY_WINDOWS windows is never stationary. (Halving the
 * rate instead, Te 4.4 s, makes the flow-direction root chatter: see 8.) */
static void test_stationarity_can_fail(void **state)
{
  (void)state;
  vc_scenario *s = load();
  set_vc(s, 0.325, BASE_RR);
  s->settle = 0; /* the model's initial state, not the driver's settle phase */
  vc_steady st;
  steady(s, 60.0, 360.0, &st);
  print_steady("VT 0.325 RR 18, settle 60 s, final 360 s", &st);
  assert_int_equal(st.stationary, 0);
  assert_true(st.drift_pa_co2 > VC_STEADY_TOL);
  VC_ASSERT_REL(st.drift_pa_co2, 3.3, 0.3);
  set_vc(s, 0.5, BASE_RR);
  steady(s, 60.0, 240.0, &st);
  print_steady("RR 18, settle 60 s, final 240 s (4 windows)", &st);
  assert_int_equal(st.stationary, 0);
  free(s);
}

/* ------------------------------------------------------------------ 10 */

typedef struct spo2_log {
  double t[1024], spo2[1024], noise[1024];
  int n;
} spo2_log;

/* Column of the oximeter reading among the standard output columns. */
static int spo2_column(void)
{
  for (int i = 0; i < VC_RECORD_NCOL_MAX; i++)
    if (!strcmp(vc_record_names[i], "spo2")) return i;
  return -1;
}

static int spo2_sample(void *ctx, const vc_record *r)
{
  spo2_log *l = ctx;
  int col = spo2_column();
  if (col < 0) return 1;
  if (l->n >= 1024) return 0;
  double row[VC_RECORD_NCOL_MAX];
  size_t n = vc_record_row(r, row);
  if (n != VC_RECORD_NCOL + VC_RECORD_NCOL_GAS) return 1;
  l->t[l->n] = r->t;
  l->spo2[l->n] = row[col];
  l->noise[l->n++] = r->spo2_noise;
  return 0;
}

static void run_spo2(unsigned long seed, double rate, spo2_log *l)
{
  vc_scenario *s = load();
  set_vc(s, 0.5, BASE_RR);
  s->gas.spo2_noise_sd = 0.05; /* large (file: 0.01) so that the reading clips at 1 */
  s->seed = seed;
  s->duration = 60.0;
  s->output_rate = rate;
  memset(l, 0, sizeof *l);
  vc_sink sink = {spo2_sample, NULL, l};
  vc_error err = {0};
  int rc = vc_simulate(s, &sink, NULL, &err);
  if (rc) fail_msg("vc_simulate: %s (%d)", err.message, rc);
  free(s);
}

/* SpO2 with seeded noise (SD 5 % here, SaO2 ≈ 0.96): the same seed gives
 * bit-identical readings, another seed differs, every reading is in [0, 1]
 * (about a fifth clip at 1), and the noise is a function of time and seed
 * only: sampling at 4 Hz gives the values of the 10 Hz run at common times,
 * each value is 0.05 times stream VC_NOISE_SPO2 of noise.c at its time (the
 * generator of the centre's noises), and a seed differing only above bit 31
 * gives another stream (all 64 bits are used). */
static void test_spo2_noise_determinism(void **state)
{
  (void)state;
  spo2_log *a = malloc(sizeof *a), *b = malloc(sizeof *b), *c = malloc(sizeof *c), *d = malloc(sizeof *d);
  spo2_log *e = malloc(sizeof *e);
  assert_true(a && b && c && d && e);
  run_spo2(7, 10.0, a);
  run_spo2(7, 10.0, b);
  run_spo2(8, 10.0, c);
  run_spo2(7, 4.0, d);
  run_spo2(7 + (1ul << 32), 10.0, e);
  assert_int_equal(a->n, 601);
  assert_int_equal(b->n, a->n);
  assert_int_equal(c->n, a->n);
  assert_memory_equal(a->spo2, b->spo2, sizeof(double) * (size_t)a->n);
  int n_diff = 0, n_one = 0, n_out = 0, n_high = 0;
  double lo = HUGE_VAL, hi = -HUGE_VAL, sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < a->n; i++) {
    n_diff += a->spo2[i] != c->spo2[i];
    n_high += a->noise[i] != e->noise[i];
    assert_true(a->noise[i] == 0.05 * vc_noise_at(7, VC_NOISE_SPO2, 1.0, a->t[i], NULL));
    n_one += a->spo2[i] == 1.0;
    n_out += !(a->spo2[i] >= 0.0 && a->spo2[i] <= 1.0) + !(c->spo2[i] >= 0.0 && c->spo2[i] <= 1.0);
    lo = fmin(lo, a->spo2[i]);
    hi = fmax(hi, a->spo2[i]);
    sum += a->noise[i];
    sum2 += a->noise[i] * a->noise[i];
  }
  double sd = sqrt(sum2 / a->n - (sum / a->n) * (sum / a->n));
  print_message("seed 7: SpO2 in [%.4f, %.4f], %d of %d readings clipped at 1; noise SD of the samples %.4f "
                "(asserted 0.05 +- 30 %%); seed 8 differs in %d readings, seed 7 + 2^32 in %d noise values\n",
                lo, hi, n_one, a->n, sd, n_diff, n_high);
  assert_int_equal(n_out, 0);
  assert_true(n_one > 0);
  assert_true(n_diff > a->n / 2);
  /* SD 0.05 at every instant; 61 grid nodes in 60 s: the sample SD has a
   * relative SD of about 1/sqrt(2 * 61) = 9 %, so +-30 % is over 3 SD. */
  VC_ASSERT_REL(sd, 0.05, 0.3);
  assert_true(n_high > a->n / 2);
  int n_common = 0;
  for (int i = 0; i < d->n; i++) {
    int j = (int)lround(d->t[i] * 10.0);
    if (j < a->n && fabs(a->t[j] - d->t[i]) < 1e-9) {
      VC_ASSERT_NEAR(d->noise[i], a->noise[j], 1e-12);
      n_common++;
    }
  }
  assert_true(n_common >= 100);
  free(a);
  free(b);
  free(c);
  free(d);
  free(e);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_rest_normal_gases),
      cmocka_unit_test(test_mass_balance),
      cmocka_unit_test(test_acute_respiratory_acidosis),
      cmocka_unit_test(test_shunt),
      cmocka_unit_test(test_dead_space_gap),
      cmocka_unit_test(test_cardiac_output_etco2),
      cmocka_unit_test(test_fever_right_shift),
      cmocka_unit_test(test_pc_mechanics),
      cmocka_unit_test(test_stationarity_can_fail),
      cmocka_unit_test(test_spo2_noise_determinism),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
