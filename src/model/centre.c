/* centre.c — the respiratory centre (seed RC1–RC8) and the respiratory
 * muscles; credibility/model/respiratory-centre.md gives every choice.
 *
 * Chemoreflexes (RC1), with the carotid blood gas (PaO2, PaCO2, pH_a at the
 * end of the lung → brain delay) and the medullary pH
 * pH_m = 6.1 + log10([HCO3−]_CSF / (0.0307·P_mCO2)) (P_mCO2 from GE9):
 *   τ_C·dD_C/dt   = G_C·(θ_pH,m − pH_m) − D_C
 *   τ_P·dD_O2/dt  = G_O2·[PaO2,th − PaO2]₊ − D_O2          (bounded below at 0)
 *   τ_P·dD_CO2/dt = G_CO2·(PaCO2 + ε_chem) + G_CO2,pH·(θ_pH,a − pH_a) − D_CO2
 * Total and relative drive (RC2): D_rel = a_ch·(D_C + D_O2 + D_CO2) + b_ch + ε_D.
 * Rate (RC3): RR = RR_base + exp(k_RR,sens·D_rel)·RR_amp, bounded softly by
 *   RR_max: form 'clock' RR/(1 + (RR/RR_max)⁸)^⅛, RR_max VC_CENTRE_RR_MAX;
 *   'landed' RR/(1 + (RR/RR_max)⁴)^¼, RR_max VC_CENTRE_RR_MAX_LANDED; K_RR = (RR − RR_off)/RR_sc scales the oscillator's time.
 * Reflexes: D_HB = S[K_PRS·(V − V_HB)] (RC4, V above FRC);
 *   D_insp = S[K_insp·[V']₊] − ½ (RC5); pharyngeal suction P_ua = R_ua·V'
 *   (the seed's "− Pmus" dropped, see the note) and D_neg = S[K_ua·[P_ua]₊] − ½
 *   (RC6); D_exp = S[K_exp·(R_ua − R_th)] (RC7,
 *   sign as argued in the note); τ_ua·dR_ua/dt = R_ua,0·(1 − 2·d_ua·D_neg) − R_ua.
 * Oscillator (RC8), S[x] = 1/(1 + e^−x), populations X ∈ {E, I, L, P, R}:
 *   τ_osc/K_RR · dN_X/dt = −a_X·N_X + Σ_Y W_XY·S[N_Y] + B_X + ext_X,
 *   ext_I = W_drive·(S[D_rel] + D_insp + D_neg), ext_L = W_HB·D_HB,
 *   ext_E = W_drive,E·S[D_rel] + W_exp·D_exp.
 * Muscles: P_max = K_I·N_I,rest/f_P,sub;
 *   P_I = (1 − ρ_resp)·P_max·tanh((1 − s)·K_I·[N_I]₊/P_max),
 *   P_E = (1 − ρ_resp)·(1 − s)·K_E·[N_E − E_exp]₊, Pmus = P_I − P_E;
 *   sedation at the effect site: τ_sed·ds/dt = ρ_sed − s.
 * Form 'clock' (c->form): a phase clock x + iy = r·e^{iφ} runs at the
 * oscillator's rate ω = 2π·K_RR·RR_sc (RC3):
 *   dx/dt = −ω·y + λ·(1 − r²)·x,  dy/dt = ω·x + λ·(1 − r²)·y  (λ = 1/s),
 * ext_P = w_clock·(x − c_clock − (1 − c_clock)·[d_apnoea − D_eff]₊/0.1)
 * (N_P fires once per cycle and N_R relays it: each cycle may start one
 * breath, so the rate is RC3's whatever sets Ti; no cycle fires once the
 * drive D_eff = D_rel + d_wake·[1 − s/s_sleep]₊ is 0.1 below d_apnoea);
 * the inspiratory muscles follow an activation A:
 *   τ_mus·dA/dt = K_I·[N_I]₊ − A,  P_I = (1 − ρ_resp)·P_max·tanh((1 − s)·A/P_max).
 * Neural inspiration is N_I > 0. The noises ε are σ·ε(t) of streams
 * VC_NOISE_CHEM and VC_NOISE_DRIVE of noise.c (seeded, counter-based, so
 * the RHS is a pure function of t): Gaussian nodes on the grid noise_grid,
 * linearly interpolated and renormalised to their SD at every instant.
 * Units: s, L, mmHg, exc (dimensionless excitation).
 */
#include <math.h>

#include "internal.h"

#define VC_S_CSF_CO2 0.0307     /* mmol/(L·mmHg), CO2 solubility in CSF as in plasma */
#define VC_CLOCK_RELAX 1.0      /* 1/s, return of the clock's amplitude to 1 (λ) */
#define VC_GATE_WIDTH 0.1       /* exc, drive below d_apnoea at which the clock's pulse is gone */
#define VC_TWO_PI 6.28318530717958647692

double vc_centre_pmus(const vc_model *m, const double *y, double *pmus_max, int *neural_insp)
{
  const vc_centre_params *c = &m->centre;
  const double *yc = y + m->ix_centre;
  double n_i = yc[VC_C_N0 + VC_POP_I], n_e = yc[VC_C_N0 + VC_POP_E];
  double drive = 1.0 - yc[VC_C_SED], strength = 1.0 - c->rho_resp;
  double p_max = c->k_i * c->n_i_rest / c->f_p_sub;
  double act = c->form == VC_CENTRE_CLOCK ? yc[VC_C_MUS] : c->k_i * vc_positive_part(n_i, m->sw.smooth, 0.05);
  double p_i = strength * p_max * tanh(drive * act / p_max);
  double p_e = strength * drive * c->k_e * vc_positive_part(n_e - c->e_exp, m->sw.smooth, 0.05);
  if (pmus_max) *pmus_max = strength * p_max;
  if (neural_insp) *neural_insp = n_i > 0.0;
  return p_i - p_e;
}

double vc_centre_r_ua(const vc_model *m, const double *y)
{
  return m->centre.enabled ? y[m->ix_centre + VC_C_RUA] : m->lung.r_ua;
}

/* Relative drive D_rel at t (with its noise) and the rate RC3 asks for. */
double vc_centre_rr_bound(const vc_centre_params *c, double r)
{
  if (c->form != VC_CENTRE_CLOCK) {
    double q = r / (VC_CENTRE_RR_MAX_LANDED / 60.0), q2 = q * q;
    return r / sqrt(sqrt(1.0 + q2 * q2));
  }
  double q = r / (VC_CENTRE_RR_MAX / 60.0), q2 = q * q, q4 = q2 * q2;
  return r / sqrt(sqrt(sqrt(1.0 + q4 * q4)));
}

static double relative_drive(const vc_model *m, double t, const double *yc, double *rr)
{
  const vc_centre_params *c = &m->centre;
  double noise =
      c->sigma_drive > 0.0 ? c->sigma_drive * vc_noise_at(m->seed, VC_NOISE_DRIVE, c->noise_grid, t, m->noise) : 0.0;
  double d_rel = c->a_ch * (yc[VC_C_DC] + yc[VC_C_DO2] + yc[VC_C_DCO2]) + c->b_ch + noise;
  double e = c->k_rr_sens * d_rel;
  double r = c->rr_base + exp(e < 50.0 ? e : 50.0) * c->rr_amp;
  *rr = vc_centre_rr_bound(c, r);
  return d_rel;
}

void vc_centre_rhs(const vc_model *m, double t, const double *y, const vc_outputs *o, double *ydot)
{
  const vc_centre_params *c = &m->centre;
  const double *yc = y + m->ix_centre;
  double *dc = ydot + m->ix_centre;
  /* RC1 */
  double ph_m = 6.1 + log10(c->hco3_csf * 1e3 / (VC_S_CSF_CO2 * o->pmed_co2));
  double chem =
      c->sigma_chem > 0.0 ? c->sigma_chem * vc_noise_at(m->seed, VC_NOISE_CHEM, c->noise_grid, t, m->noise) : 0.0;
  dc[VC_C_DC] = (c->g_c * (c->ph_m_set - ph_m) - yc[VC_C_DC]) / c->tau_c;
  dc[VC_C_DO2] = (c->g_o2 * vc_positive_part(c->pao2_th - o->pcar_o2, m->sw.smooth, 0.5) - yc[VC_C_DO2]) / c->tau_p;
  dc[VC_C_DCO2] = (c->g_co2 * (o->pcar_co2 + chem) + c->g_co2_ph * (c->ph_a_set - o->ph_car) - yc[VC_C_DCO2]) /
                  c->tau_p;
  /* RC2, RC3 */
  double rr;
  double d_rel = relative_drive(m, t, yc, &rr), u = vc_logistic(d_rel);
  double k_rr = (rr - c->rr_off) / c->rr_sc;
  /* RC4–RC7 */
  double r_ua = yc[VC_C_RUA];
  double d_hb = vc_logistic(c->k_prs * (y[VC_X_VOLUME] - c->v_hb));
  double d_insp = vc_logistic(c->k_insp * vc_positive_part(o->flow, m->sw.smooth, m->sw.width_q)) - 0.5;
  double suction = r_ua * o->flow;
  double d_neg = vc_logistic(c->k_ua * vc_positive_part(suction, m->sw.smooth, m->sw.width_p)) - 0.5;
  double d_exp = vc_logistic(c->k_exp * (r_ua - c->r_th));
  dc[VC_C_RUA] = (m->lung.r_ua * (1.0 - 2.0 * c->ua_dilation * d_neg) - r_ua) / c->tau_ua;
  /* RC8 */
  double s[VC_POP_COUNT], ext[VC_POP_COUNT] = {0};
  for (int j = 0; j < VC_POP_COUNT; j++) s[j] = vc_logistic(yc[VC_C_N0 + j]);
  ext[VC_POP_I] = c->w_drive * (u + d_insp + d_neg);
  ext[VC_POP_L] = c->w_stretch * d_hb;
  ext[VC_POP_E] = c->w_drive_e * u + c->w_exp_reflex * d_exp;
  if (c->form == VC_CENTRE_CLOCK) {
    double wake = c->d_wake * vc_positive_part(1.0 - yc[VC_C_SED] / c->s_sleep, m->sw.smooth, 0.02);
    double below = vc_positive_part(c->d_apnoea - d_rel - wake, m->sw.smooth, 0.01);
    ext[VC_POP_P] = c->w_clock * (yc[VC_C_CLK_X] - c->c_clock - (1.0 - c->c_clock) * below / VC_GATE_WIDTH);
  }
  double speed = k_rr / c->tau_osc;
  for (int i = 0; i < VC_POP_COUNT; i++) {
    double f = -c->a[i] * yc[VC_C_N0 + i] + c->bias[i] + ext[i];
    for (int j = 0; j < VC_POP_COUNT; j++) f += c->w[i][j] * s[j];
    dc[VC_C_N0 + i] = speed * f;
  }
  dc[VC_C_SED] = (m->sed_target - yc[VC_C_SED]) / c->tau_sed;
  if (c->form == VC_CENTRE_CLOCK) {
    double x = yc[VC_C_CLK_X], z = yc[VC_C_CLK_Y], omega = VC_TWO_PI * k_rr * c->rr_sc;
    double relax = VC_CLOCK_RELAX * (1.0 - x * x - z * z);
    dc[VC_C_CLK_X] = -omega * z + relax * x;
    dc[VC_C_CLK_Y] = omega * x + relax * z;
    double drive_i = c->k_i * vc_positive_part(yc[VC_C_N0 + VC_POP_I], m->sw.smooth, 0.05);
    dc[VC_C_MUS] = (drive_i - yc[VC_C_MUS]) / c->tau_mus;
  } else {
    dc[VC_C_CLK_X] = dc[VC_C_CLK_Y] = dc[VC_C_MUS] = 0.0;
  }
}

void vc_centre_outputs(const vc_model *m, double t, const double *y, vc_outputs *o)
{
  double rr;
  o->d_rel = relative_drive(m, t, y + m->ix_centre, &rr);
  o->rr_drive = rr;
}

void vc_centre_initial_state(const vc_model *m, double *y)
{
  const vc_centre_params *c = &m->centre;
  double *yc = y + m->ix_centre;
  /* Resting drives at PaCO2 40 mmHg, pH on its set points, no hypoxia. */
  yc[VC_C_DC] = 0.0;
  yc[VC_C_DO2] = 0.0;
  yc[VC_C_DCO2] = c->g_co2 * 40.0;
  /* Early expiration: E on, the others off. */
  yc[VC_C_N0 + VC_POP_E] = 3.0;
  yc[VC_C_N0 + VC_POP_I] = -5.0;
  yc[VC_C_N0 + VC_POP_L] = -8.0;
  yc[VC_C_N0 + VC_POP_P] = -3.0;
  yc[VC_C_N0 + VC_POP_R] = -4.0;
  yc[VC_C_RUA] = m->lung.r_ua;
  yc[VC_C_SED] = c->rho_sed;
  /* The clock half a cycle before its pulse; the muscles relaxed. */
  yc[VC_C_CLK_X] = -1.0;
  yc[VC_C_CLK_Y] = 0.0;
  yc[VC_C_MUS] = 0.0;
}

void vc_centre_jac_diag(const vc_model *m, double t, const double *y, double *diag)
{
  const vc_centre_params *c = &m->centre;
  const double *yc = y + m->ix_centre;
  double *dg = diag + m->ix_centre;
  double rr;
  relative_drive(m, t, yc, &rr);
  double speed = (rr - c->rr_off) / c->rr_sc / c->tau_osc;
  dg[VC_C_DC] = -1.0 / c->tau_c;
  dg[VC_C_DO2] = dg[VC_C_DCO2] = -1.0 / c->tau_p;
  for (int i = 0; i < VC_POP_COUNT; i++) {
    double s = vc_logistic(yc[VC_C_N0 + i]);
    dg[VC_C_N0 + i] = speed * (-c->a[i] + c->w[i][i] * s * (1.0 - s));
  }
  dg[VC_C_RUA] = -1.0 / c->tau_ua;
  dg[VC_C_SED] = -1.0 / c->tau_sed;
  int clock = c->form == VC_CENTRE_CLOCK;
  dg[VC_C_CLK_X] = dg[VC_C_CLK_Y] = clock ? -VC_CLOCK_RELAX : 0.0;
  dg[VC_C_MUS] = clock ? -1.0 / c->tau_mus : 0.0;
}
