/* internal.h — helpers shared by the files of src/uq (not installed). */
#ifndef VC_UQ_INTERNAL_H
#define VC_UQ_INTERNAL_H

#include <stddef.h>
#include <stdio.h>

#include "ventcred/status.h"

/* A value with its row, for sorting: ties broken by row (deterministic). */
typedef struct vc_uq_keyed {
  double v;
  size_t i;
} vc_uq_keyed;

/* qsort comparator of vc_uq_keyed: by value, then by row. */
int vc_uq_by_value(const void *a, const void *b);

/* Gaussian copula on u[n*d] (row-major, in (0, 1)): each row becomes
 * Φ(L·Φ⁻¹(u)), L the lower Cholesky factor of the normal-score matrix
 * 2·sin(π·ρ/6) of the target Spearman rho[d*d]; rows stay independent.
 * VC_EDATA when that matrix is not positive definite. */
int vc_uq_copula(double *u, size_t n, size_t d, const double *rho, vc_error *err);

/* s as a CSV cell: quoted (quotes doubled) when it holds a comma, quote or newline. */
void vc_uq_put_cell(FILE *fp, const char *s);

/* s double-quoted, with '"', '\\' and control characters escaped (\\uXXXX):
 * a JSON string and a YAML double-quoted scalar alike. */
void vc_uq_put_quoted(FILE *fp, const char *s);

#endif
