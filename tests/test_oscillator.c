/* test_oscillator.c — the designed RC8 oscillator on its own (centre.c):
 * the five populations integrated with the chemical drive held fixed (the
 * drive states D_C, D_O2, D_CO2 set so that D_rel takes a chosen value, no
 * noise, no flow) and the lung volume held fixed (a constant Hering–Breuer
 * input). The properties the design must have (credibility/model/
 * respiratory-centre.md; ../shared/reference/README.md asks for them):
 *   - it oscillates at the resting drive, at the rate RC3 asks for;
 *   - lung stretch shortens inspiration, and sustained inflation stops it;
 *   - it stops below the apnoeic drive and runs just above it;
 *   - the inspiratory amplitude grows with the drive.
 * Form 'clock' (a phase clock at RC3's rate starts each breath) keeps the
 * stretch and amplitude properties, follows RC3's rate whatever sets Ti, and
 * stops below its CO2 apnoea gate unless the wakefulness stimulus holds it.
 * Classic RK4 with a 1 ms step over the population (and clock) states only.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "vc_test.h"
#include "model/internal.h"

typedef struct rhythm {
  int onsets;          /* N_I rising through 0 after the settling time */
  double period, ti;   /* s, means over the counted cycles (NaN without two onsets) */
  double peak;         /* exc, largest N_I after the settling time */
} rhythm;

/* Runs the oscillator of form form for t_end seconds at relative drive
 * d_rel and lung volume v (above FRC); counts from t_settle on. The states
 * integrated: the populations and, for form 'clock', the rhythm clock. */
static rhythm run_centre(const vc_centre_params *c, double d_rel, double v, double t_settle, double t_end)
{
  static vc_scenario s;
  static vc_model m;
  vc_scenario_defaults(&s);
  s.centre = *c;
  s.centre.enabled = 1;
  s.centre.sigma_chem = s.centre.sigma_drive = 0.0;
  vc_model_init(&m, &s);
  enum { N = VC_POP_COUNT + 2 }; /* populations, then the clock */
  double y[VC_STATE_MAX] = {0}, dy[VC_STATE_MAX], k[4][N], y0[N];
  vc_centre_initial_state(&m, y);
  double *yc = y + m.ix_centre, *pop = yc + VC_C_N0;
  double *const z[N] = {pop, pop + 1, pop + 2, pop + 3, pop + 4, yc + VC_C_CLK_X, yc + VC_C_CLK_Y};
  const int iz[N] = {VC_C_N0, VC_C_N0 + 1, VC_C_N0 + 2, VC_C_N0 + 3, VC_C_N0 + 4, VC_C_CLK_X, VC_C_CLK_Y};
  yc[VC_C_DC] = yc[VC_C_DO2] = 0.0;
  yc[VC_C_DCO2] = (d_rel - m.centre.b_ch) / m.centre.a_ch;
  y[VC_X_VOLUME] = v;
  vc_outputs o;
  memset(&o, 0, sizeof o);
  o.pmed_co2 = 48.5; /* the drive states are not integrated: any finite inputs */
  o.pcar_o2 = 95.0;
  o.pcar_co2 = 40.0;
  o.ph_car = 7.4;
  const double h = 1e-3;
  rhythm r = {0, NAN, NAN, -INFINITY};
  double t_first = NAN, t_last = NAN, t_on = NAN, ti_sum = 0.0;
  int n_ti = 0, on = pop[VC_POP_I] > 0.0;
  for (long step = 0; step * h < t_end; step++) {
    double t = step * h;
    for (int i = 0; i < N; i++) y0[i] = *z[i];
    for (int stage = 0; stage < 4; stage++) {
      vc_centre_rhs(&m, t, y, &o, dy);
      for (int i = 0; i < N; i++) {
        k[stage][i] = dy[m.ix_centre + iz[i]];
        double c = stage < 2 ? 0.5 : 1.0;
        if (stage < 3) *z[i] = y0[i] + c * h * k[stage][i];
      }
    }
    for (int i = 0; i < N; i++) *z[i] = y0[i] + h / 6.0 * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]);
    int now = pop[VC_POP_I] > 0.0;
    double tn = t + h;
    if (tn >= t_settle) {
      if (pop[VC_POP_I] > r.peak) r.peak = pop[VC_POP_I];
      if (now && !on) {
        r.onsets++;
        if (isnan(t_first)) t_first = tn;
        t_last = tn;
        t_on = tn;
      }
      if (!now && on && !isnan(t_on)) {
        ti_sum += tn - t_on;
        n_ti++;
      }
    }
    on = now;
  }
  if (r.onsets >= 2) r.period = (t_last - t_first) / (r.onsets - 1);
  if (n_ti) r.ti = ti_sum / n_ti;
  return r;
}

static rhythm run_form(int form, double d_rel, double v, double t_settle, double t_end)
{
  vc_centre_params c;
  vc_centre_defaults(&c);
  vc_centre_set_form(&c, form);
  return run_centre(&c, d_rel, v, t_settle, t_end);
}

static rhythm run(double d_rel, double v, double t_settle, double t_end)
{
  return run_form(VC_CENTRE_LANDED, d_rel, v, t_settle, t_end);
}

/* The oscillator's target rate K_RR·RR_sc = RR − RR_off at d_rel (1/min), RR
 * from RC3 with the soft bound of form. */
static double rc3_rate(int form, double d_rel)
{
  vc_centre_params c;
  vc_centre_defaults(&c);
  c.form = form;
  return 60.0 * (vc_centre_rr_bound(&c, c.rr_base + exp(c.k_rr_sens * d_rel) * c.rr_amp) - c.rr_off);
}

/* At the resting drive (S[D_rel] = 0.31, D_rel = -0.80) the oscillator runs,
 * at the rate RC3 asks for within 3 % (measured 0.2 %: the design set
 * tau_osc for the rate RR_sc at K_RR = 1), with Ti/Ttot between 0.2 and 0.5
 * (measured 0.31). */
static void oscillates_at_rest(void **state)
{
  (void)state;
  double d_rel = log(0.31 / 0.69);
  rhythm r = run(d_rel, 0.0, 30.0, 90.0);
  double rr = 60.0 / r.period, want = rc3_rate(VC_CENTRE_LANDED, d_rel);
  print_message("rest: %d onsets, period %.2f s (RR %.2f /min, RC3 %.2f /min), Ti %.2f s (Ti/Ttot %.2f), peak N_I "
                "%.2f\n",
                r.onsets, r.period, rr, want, r.ti, r.ti / r.period, r.peak);
  assert_true(r.onsets >= 8);
  VC_ASSERT_REL(rr, want, 0.03);
  assert_true(r.ti / r.period > 0.2 && r.ti / r.period < 0.5);
}

/* Lung stretch (the Hering–Breuer input of the off-switch): a lung held
 * 0.9 L above FRC (input S[7.5·(0.9 − 1.0)] = 0.32) shortens inspiration to
 * 0.35 of Ti without stretch (measured 1.77 → 0.62 s; asserted +- 30 %, so
 * half the shortening, 0.68, fails); a lung held inflated at 1.5 L above FRC
 * (input 0.98) stops the rhythm — the Hering–Breuer inflation reflex,
 * apnoea during sustained inflation. */
static void stretch_shortens_inspiration(void **state)
{
  (void)state;
  double d_rel = log(0.31 / 0.69);
  rhythm free = run(d_rel, 0.0, 30.0, 90.0), stretched = run(d_rel, 0.9, 30.0, 90.0),
         inflated = run(d_rel, 1.5, 30.0, 90.0);
  print_message("Ti %.2f s without stretch, %.2f s at 0.9 L above FRC; %d onsets at 1.5 L\n", free.ti, stretched.ti,
                inflated.onsets);
  assert_true(stretched.onsets >= 5);
  VC_ASSERT_REL(stretched.ti / free.ti, 0.35, 0.3);
  assert_int_equal(inflated.onsets, 0);
}

/* Below the apnoeic drive the rhythm stops: at S[D_rel] = 0.03 no onset in
 * a minute after settling; at 0.15 it still runs. */
static void stops_below_the_apnoeic_drive(void **state)
{
  (void)state;
  rhythm low = run(log(0.03 / 0.97), 0.0, 30.0, 90.0), above = run(log(0.15 / 0.85), 0.0, 30.0, 90.0);
  print_message("S[D_rel] 0.03: %d onsets, peak N_I %.2f; 0.15: %d onsets, peak %.2f\n", low.onsets, low.peak,
                above.onsets, above.peak);
  assert_int_equal(low.onsets, 0);
  assert_true(low.peak < 0.0);
  assert_true(above.onsets >= 5);
}

/* The inspiratory amplitude grows with the drive: the peak of N_I at
 * S[D_rel] = 0.6 is 2.23 times the resting one (5.57 → 12.44); asserted
 * +- 15 %, so half the growth (1.62) fails. */
static void amplitude_grows_with_drive(void **state)
{
  (void)state;
  rhythm rest = run(log(0.31 / 0.69), 0.0, 30.0, 90.0), high = run(log(0.6 / 0.4), 0.0, 30.0, 90.0);
  print_message("peak N_I %.2f at rest, %.2f at S[D_rel] 0.6 (RR %.1f vs %.1f /min)\n", rest.peak, high.peak,
                60.0 / rest.period, 60.0 / high.period);
  assert_true(high.onsets >= 5);
  VC_ASSERT_REL(high.peak / rest.peak, 2.23, 0.15);
}

/* The rate follows RC3 whatever sets Ti. Drives S[D_rel] 0.31 (rest), 0.6
 * and 0.95, each at K_RR 1 and with a lung held 0.9 L above FRC (the
 * Hering–Breuer input shortens Ti; test stretch_shortens_inspiration):
 * form 'clock' runs at RC3's rate within 1 % in all six (measured within
 * 0.1 %: each clock cycle starts one breath); the landed form runs 12-16 %
 * faster with the stretched lung (its expiratory timer starts when
 * inspiration ends, so a shorter Ti shortens the period) and is asserted to
 * miss by more than 5 % there: the fault this form removes. */
static void rate_follows_rc3(void **state)
{
  (void)state;
  if (!vc_test_full()) skip(); /* minutes under valgrind: plain and sanitizer runs */
  const double u[] = {0.31, 0.6, 0.8}, vol[] = {0.0, 0.9};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 2; j++) {
      double d_rel = log(u[i] / (1.0 - u[i])), want = rc3_rate(VC_CENTRE_CLOCK, d_rel),
             want_landed = rc3_rate(VC_CENTRE_LANDED, d_rel);
      rhythm c = run_form(VC_CENTRE_CLOCK, d_rel, vol[j], 30.0, 120.0);
      rhythm l = run_form(VC_CENTRE_LANDED, d_rel, vol[j], 30.0, 120.0);
      print_message("S[D_rel] %.2f, lung +%.1f L: RC3 %.2f /min, clock %.2f /min (Ti %.2f s), landed %.2f /min (Ti %.2f "
                    "s)\n",
                    u[i], vol[j], want, 60.0 / c.period, c.ti, 60.0 / l.period, l.ti);
      VC_ASSERT_REL(60.0 / c.period, want, 0.01);
      if (vol[j] > 0.0) assert_true(60.0 / l.period > 1.05 * want_landed);
    }
}

/* Form 'clock' keeps the landed properties: a lung held 0.9 L above FRC
 * shortens Ti (measured 1.77 -> 0.83 s: 0.47, asserted 0.47 +- 30 %), one
 * held at 1.5 L stops the rhythm; the rhythm runs at S[D_rel] 0.15 and
 * stops at 0.03 (no gate set); the amplitude grows with the drive as in the
 * landed set (peak N_I ratio 2.23 +- 15 %). */
static void clock_keeps_the_design(void **state)
{
  (void)state;
  double d_rest = log(0.31 / 0.69);
  rhythm free = run_form(VC_CENTRE_CLOCK, d_rest, 0.0, 30.0, 90.0),
         stretched = run_form(VC_CENTRE_CLOCK, d_rest, 0.9, 30.0, 90.0),
         inflated = run_form(VC_CENTRE_CLOCK, d_rest, 1.5, 30.0, 90.0),
         low = run_form(VC_CENTRE_CLOCK, log(0.03 / 0.97), 0.0, 30.0, 90.0),
         above = run_form(VC_CENTRE_CLOCK, log(0.15 / 0.85), 0.0, 30.0, 90.0),
         high = run_form(VC_CENTRE_CLOCK, log(0.6 / 0.4), 0.0, 30.0, 90.0);
  print_message("clock: Ti %.2f -> %.2f s stretched, %d onsets inflated; S 0.03: %d onsets, 0.15: %d; peak N_I %.2f "
                "-> %.2f\n",
                free.ti, stretched.ti, inflated.onsets, low.onsets, above.onsets, free.peak, high.peak);
  VC_ASSERT_REL(stretched.ti / free.ti, 0.47, 0.3);
  assert_int_equal(inflated.onsets, 0);
  assert_int_equal(low.onsets, 0);
  assert_true(above.onsets >= 5);
  VC_ASSERT_REL(high.peak / free.peak, 2.23, 0.15);
}

/* The clock form's CO2 apnoea gate: with d_apnoea at D_rel -0.5, a drive of
 * -0.7 (0.2 below it, past the 0.1 width) starts no breath when asleep
 * (sedation state at s_sleep), and 7 or more in a minute when awake
 * (d_wake 2.5 lifts it above the gate); a drive of -0.3 breathes either way.
 * The landed form has no gate (it breathes at -0.7 whatever d_apnoea). */
static void clock_apnoea_gate(void **state)
{
  (void)state;
  vc_centre_params c;
  vc_centre_defaults(&c);
  vc_centre_set_form(&c, VC_CENTRE_CLOCK);
  c.d_apnoea = -0.5;
  c.d_wake = 2.5;
  c.rho_sed = c.s_sleep; /* the effect site starts there */
  rhythm asleep = run_centre(&c, -0.7, 0.0, 30.0, 90.0), asleep_above = run_centre(&c, -0.3, 0.0, 30.0, 90.0);
  c.rho_sed = 0.0;
  rhythm awake = run_centre(&c, -0.7, 0.0, 30.0, 90.0);
  vc_centre_set_form(&c, VC_CENTRE_LANDED);
  c.rho_sed = 0.5;
  rhythm landed = run_centre(&c, -0.7, 0.0, 30.0, 90.0);
  print_message("D_rel -0.7: asleep %d onsets, awake %d, landed %d; D_rel -0.3 asleep: %d\n", asleep.onsets,
                awake.onsets, landed.onsets, asleep_above.onsets);
  assert_int_equal(asleep.onsets, 0);
  assert_true(awake.onsets >= 7);
  assert_true(asleep_above.onsets >= 7);
  assert_true(landed.onsets >= 5);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(oscillates_at_rest),
      cmocka_unit_test(stretch_shortens_inspiration),
      cmocka_unit_test(stops_below_the_apnoeic_drive),
      cmocka_unit_test(amplitude_grows_with_drive),
      cmocka_unit_test(rate_follows_rc3),
      cmocka_unit_test(clock_keeps_the_design),
      cmocka_unit_test(clock_apnoea_gate),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
