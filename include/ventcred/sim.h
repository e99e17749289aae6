/* ventcred/sim.h — the CVODE driver, its events and its output sinks.
 *
 * Owns: vc_simulate (one SUNContext and one CVODE solver per call, so threads
 * never share), the event records passed to sinks, and the sink interface.
 * Output is streamed at the scenario's output rate; memory does not grow with
 * simulated time unless the sink itself keeps the records.
 */
#ifndef VENTCRED_SIM_H
#define VENTCRED_SIM_H

#include "ventcred/api.h"

#include <stddef.h>
#include "ventcred/model.h"
#include "ventcred/status.h"


typedef struct vc_event {
  double t;
  vc_event_kind kind;
  double value;      /* kind-specific: hold duration, new setting value */
  const double *y;   /* continuous state at the event (model n_states values) */
} vc_event;

/* One output sample: time, full state and algebraic outputs. Outputs are
 * right-continuous: when the ventilator switched at t, o is after the switch
 * and o_left before it (o_left == o otherwise), so quadratures can use the
 * correct one-sided limit. */
typedef struct vc_record {
  double t;
  const double *y;          /* model n_states values */
  const vc_outputs *o;
  const vc_outputs *o_left;
  vc_phase phase;
  const vc_model *model;    /* for vc_model_blood (blood gases on request) */
  vc_blood_seed *blood_seeds; /* with gas exchange, the driver's VC_SOLVES seeds of the blood solves
                                 of output rows: vc_record_row starts from them and leaves its own */
  double spo2_noise;        /* 1, seeded pulse-oximeter noise at t (0 without gas exchange) */
} vc_record;

/* A sink receives samples and events in time order. Any callback may be NULL;
 * a non-zero return stops the simulation with that status. */
typedef struct vc_sink {
  int (*sample)(void *ctx, const vc_record *r);
  int (*event)(void *ctx, const vc_event *e);
  void *ctx;
} vc_sink;

typedef struct vc_sim_stats {
  long steps, rhs_evals, jac_evals, reinits, root_returns;
  long count[VC_EV_COUNT];
  double t_end;
  /* The settle phase (params.h, VC_SETTLE_*): whether it ran, its simulated
   * time (s, stores scaled), windows, whether it converged, its solver steps
   * (not in steps above) and the last window-to-window changes (mmHg, mmHg, 1). */
  int settled, settle_converged, settle_windows;
  double settle_time;
  long settle_steps;
  double settle_dpco2, settle_dpo2, settle_dve;
} vc_sim_stats;

VC_API const char *vc_event_name(vc_event_kind k);

/* Runs the scenario from 0 to s->duration. sink may be NULL; stats may be NULL.
 * A solver failure (VC_ESOLVER) names the scenario, the time, the states that
 * are not finite and those with the largest weighted local errors.
 * GSL's error handler is process-wide: the first call in a process switches
 * GSL's default (aborting) handler off if the program has not installed one
 * of its own, once; a handler the program installs is never replaced. */
VC_API int vc_simulate(const vc_scenario *s, const vc_sink *sink, vc_sim_stats *stats, vc_error *err);

/* The settle phase of vc_simulate alone (params.h, VC_SETTLE_*): *out is s
 * with the settled state as its initial state (so vc_simulate of *out runs
 * exactly what vc_simulate of s runs after its settle phase); the phase's
 * figures go to stats (settled 0, and *out = *s, when s has no settle phase:
 * settle off, no gas exchange, or an initial state given). Lets a caller
 * choose its run from whether the phase converged; out may not alias s. */
VC_API int vc_settle(const vc_scenario *s, vc_scenario *out, vc_sim_stats *stats, vc_error *err);

/* Progress of a run: the simulated time t reached of t_end. */
typedef void (*vc_progress_fn)(void *ctx, double t, double t_end);
#define VC_PROGRESS_CALLS 1000 /* calls per run at most, about every 1/1000 of the duration, and one at the end */
/* vc_simulate that calls progress(progress_ctx, ...) as the run advances (progress may be NULL). */
VC_API int vc_simulate_progress(const vc_scenario *s, const vc_sink *sink, vc_progress_fn progress,
                                void *progress_ctx, vc_sim_stats *stats, vc_error *err);

/* The standard output columns: VC_RECORD_NCOL mechanics columns, followed by
 * VC_RECORD_NCOL_GAS blood-gas and sensor columns when gas exchange is on,
 * followed by VC_RECORD_NCOL_CENTRE respiratory-centre columns when the
 * centre drives the patient. Names and units are for the CSV header;
 * vc_record_row writes a row in those units and returns the number of values.
 * flags: VC_RECORD_GAS | VC_RECORD_CENTRE (vc_record_flags of the scenario). */
#define VC_RECORD_NCOL 11
#define VC_RECORD_NCOL_GAS 14
#define VC_RECORD_NCOL_CENTRE 4
#define VC_RECORD_NCOL_MAX (VC_RECORD_NCOL + VC_RECORD_NCOL_GAS + VC_RECORD_NCOL_CENTRE)
#define VC_RECORD_GAS 1
#define VC_RECORD_CENTRE 2
VC_API extern const char *const vc_record_names[VC_RECORD_NCOL_MAX];
VC_API extern const char *const vc_record_units[VC_RECORD_NCOL_MAX];
VC_API int vc_record_flags(const vc_scenario *s);
VC_API size_t vc_record_ncol(int flags);
VC_API size_t vc_record_row(const vc_record *r, double *row);

/* CSV sink: writes the standard columns of flags atomically to path. */
typedef struct vc_csv_sink vc_csv_sink;
VC_API int vc_csv_sink_create(vc_csv_sink **cs, const char *path, int flags, vc_sink *sink, vc_error *err);
/* Commits (status 0) or discards (status != 0) the file and frees *cs. */
VC_API int vc_csv_sink_finish(vc_csv_sink **cs, int status, vc_error *err);

#endif
