/* internal.h — helpers shared by the model's source files (not public). */
#ifndef VENTCRED_MODEL_INTERNAL_H
#define VENTCRED_MODEL_INTERNAL_H

#include "ventcred/model.h"
#include "noise.h"

/* Logistic function 1/(1+exp(-x)), overflow-safe. */
double vc_logistic(double x);
/* max(0, x) (exact) or w·log(1+exp(x/w)) (smooth). */
double vc_positive_part(double x, int smooth, double w);

/* Elastic recoil pressure Pel (mmHg) of the lung at volume v with hysteresis
 * state s and recruited fraction f (LM1, ARDS branches). */
double vc_lung_pel(const vc_lung_params *p, double v, double s, double f);
/* Recruited fraction from the unit trajectories of the ARDS block ards
 * (1 without recruitment). */
double vc_lung_recruited(const vc_lung_params *p, const double *ards);
/* Patient flow (L/s) through airways, upper airway and tube for the pressure
 * drop dp = Paw - Palv (mmHg) at volume v; *r_total gets dp/flow. */
double vc_lung_flow(const vc_model *m, double dp, double v, double r_ua, double *r_total);
/* ARDS hysteresis and recruitment derivatives into ydot. */
void vc_lung_ards_rhs(const vc_model *m, const double *y, double flow, double palv,
                      double *ydot);
/* Volume at which Pel equals p on the deflation branch (initial state). */
double vc_lung_volume_at(const vc_lung_params *p, double pressure, double f);

/* Ventilator (ventilator.c); it calls nothing of model.c. */
/* The circuit at t for the patient's alveolar pressure o->palv: Pset, Paw,
 * patient flow (through vc_lung_flow with upper-airway resistance r_ua),
 * valve flows and flow_vent into o; dPaw/dt and dI/dt into *d_paw, *d_int. */
void vc_vent_circuit(const vc_model *m, double t, const double *y, double r_ua, vc_outputs *o, double *d_paw,
                     double *d_int);
/* The sampled state machine at t for the measured flow q (L/s): switches
 * m->vs, writes the raised events to ev and returns their number. */
int vc_vent_step(vc_model *m, double t, double q, vc_vent_event *ev);
/* After a PEEP change at t: in expiration the reference steps to it. */
void vc_vent_peep_changed(vc_model *m, double t);

/* Respiratory centre (centre.c). */
/* Muscle pressure Pmus (mmHg) from the centre's states; the available
 * maximum and whether neural inspiration is on (either may be NULL). */
double vc_centre_pmus(const vc_model *m, const double *y, double *pmus_max, int *neural_insp);
/* Upper-airway resistance in force (the state, or the patient's constant). */
double vc_centre_r_ua(const vc_model *m, const double *y);
/* RC3's rate r (1/s) under the soft bound of c's form (params.h, VC_CENTRE_RR_MAX*). */
double vc_centre_rr_bound(const vc_centre_params *c, double r);
/* dy/dt of the centre block; o holds the flow, Pmus and the chemoreceptor inputs. */
void vc_centre_rhs(const vc_model *m, double t, const double *y, const vc_outputs *o, double *ydot);
/* D_rel and the RC3 rate into o. */
void vc_centre_outputs(const vc_model *m, double t, const double *y, vc_outputs *o);
void vc_centre_initial_state(const vc_model *m, double *y);
/* Jacobian diagonal of the centre block (linear decays, self-excitation). */
void vc_centre_jac_diag(const vc_model *m, double t, const double *y, double *diag);

/* Gas exchange (gas.c). */
/* s, time constant of the blood's bicarbonate equilibration with interstitial
 * fluid (assumed: small ions equilibrate between plasma and interstitial fluid
 * within minutes; credibility/model/blood.md, "Acid–base") */
#define VC_ECF_TAU 60.0
double vc_gas_k(const vc_gas_params *g);
/* The share φ in [0, 1] of the metabolic rate mr (mol/s of O2) that a
 * compartment perfused at q (L/s) with arterial O2 content c_o2 (mol/L)
 * consumes: supply-dependent below the critical delivery mr/er_crit, 1 with
 * vo2 = fixed (gas.c; used for the tissues). */
double vc_gas_vo2_factor(const vc_gas_params *g, double q, double c_o2, double mr);
double vc_gas_threshold(const vc_model *m);
void vc_gas_initial_state(const vc_model *m, double *y);
/* Dead-space state at the start of a run. */
void vc_gas_start(vc_model *m, const double *y);
/* A flow reversal at state y (inspiring = 1: flow now into the lung). */
void vc_gas_reversal(vc_model *m, const double *y, int inspiring);
/* dy/dt of the gas block and the gas outputs, for the patient flow; with a
 * respiratory centre also its inputs: carotid PO2, PCO2 and pH (arterial
 * blood at the end of the lung → brain delay) and medullary PCO2 (GE9). */
void vc_gas_rhs(const vc_model *m, const double *y, double flow, vc_outputs *o, double *ydot);

#endif
