/* cohort.c — virtual cohorts (ventcred/uq.h; README "ventcred cohort"): N
 * members drawn from a cohort spec, screened, and written as patient files.
 *
 * A member's patient file holds every patient quantity of its scenario, by
 * the loaders' field table (vc_config_field_get): the mechanics (and flow
 * limitation when the base has it), the gas exchange and the respiratory
 * centre when the base patient has those blocks. Sampled values are written
 * in the spec's unit of their parameter, the others in the unit of their
 * range-file entry, each with the fewest digits (15-17) that read back as
 * the written double, so that loading gives the value back to the last bit
 * or two (the unit's factor is applied again). A base body block has already rescaled the values;
 * the files carry the rescaled values and no body block.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ventcred/atomic.h"
#include "ventcred/config.h"
#include "ventcred/files.h"
#include "ventcred/ranges.h"
#include "ventcred/uq.h"
#include "internal.h"

static int nomem(vc_error *err) { return vc_error_set(err, VC_ENOMEM, NULL, 0, 0, "out of memory"); }

int vc_cohort_create(const char *path, size_t members, const uint64_t *seed, size_t jobs, vc_cohort **out,
                     vc_error *err)
{
  vc_cohort *c = calloc(1, sizeof *c);
  *out = NULL;
  if (!c) return nomem(err);
  int rc = vc_uq_cohort_spec_load(path, &c->spec, err);
  if (!rc) {
    if (members) c->spec.samples = members;
    if (seed) c->spec.seed = *seed;
    c->x = malloc(c->spec.samples * c->spec.nparams * sizeof *c->x);
    c->member = calloc(c->spec.samples, sizeof *c->member);
    if (!c->x || !c->member) rc = nomem(err);
  }
  if (!rc) rc = vc_uq_sample_values(&c->spec, c->x, err);
  if (!rc && c->spec.nscreen) rc = vc_uq_run(&c->spec, c->x, jobs, NULL, c->member, NULL, NULL, NULL, err);
  for (size_t i = 0; !rc && i < c->spec.samples; i++) c->excluded += c->member[i].status != VC_UQ_OK;
  if (rc) vc_cohort_destroy(&c);
  *out = c;
  return rc;
}

void vc_cohort_destroy(vc_cohort **c)
{
  if (!c || !*c) return;
  free((*c)->member);
  free((*c)->x);
  free(*c);
  *c = NULL;
}

int vc_cohort_member(const vc_cohort *c, size_t i, vc_scenario *s, vc_error *err)
{
  if (i < c->spec.samples) *s = c->spec.scenario;
  return vc_cohort_apply(c, i, s, err);
}

int vc_cohort_apply(const vc_cohort *c, size_t i, vc_scenario *s, vc_error *err)
{
  const vc_uq_study *st = &c->spec;
  if (i >= st->samples)
    return vc_error_set(err, VC_EINVAL, NULL, 0, 0, "member %zu of a cohort of %zu", i, st->samples);
  for (size_t j = 0; j < st->nparams; j++)
    for (size_t k = 0; k < st->param[j].ntargets; k++)
      *(double *)((char *)s + st->param[j].target[k]) = c->x[i * st->nparams + j];
  s->seed = vc_uq_stream(st->seed, VC_UQ_TAG_MODEL, i);
  return 0;
}

/* ---- files ---------------------------------------------------------------------- */

/* The shortest %g (15 to 17 digits) that reads back as v. */
static void put_num(FILE *fp, double v)
{
  char b[32];
  for (int p = 15; p <= 17; p++) {
    snprintf(b, sizeof b, "%.*g", p, v);
    if (strtod(b, NULL) == v) break;
  }
  fputs(b, fp);
}

static int finish(vc_afile *f, vc_error *err)
{
  if (ferror(f->fp)) {
    vc_afile_abort(f);
    return vc_error_set(err, VC_EIO, f->path, 0, 0, "cannot write");
  }
  return vc_afile_commit(f, err);
}

static int open_in(vc_afile *f, const char *dir, const char *name, vc_error *err)
{
  char path[1024];
  if (snprintf(path, sizeof path, "%s/%s", dir, name) >= (int)sizeof path)
    return vc_error_set(err, VC_EIO, NULL, 0, 0, "the output path '%.60s...' is too long", dir);
  return vc_afile_open(f, path, err);
}

/* member-NNNN.yaml with at least 4 digits, as many as the last index needs. */
static void member_file(const vc_cohort *c, size_t i, char name[64])
{
  int w = snprintf(NULL, 0, "%zu", c->spec.samples - 1);
  snprintf(name, 64, "member-%0*zu.yaml", w < 4 ? 4 : w, i);
}

static const char *const status_word[] = {"ok", "failed", "implausible"};

/* What a member file is written from. */
typedef struct writer {
  const vc_cohort *c;
  const vc_scenario *s;
  const vc_range_table *t;
  FILE *fp;
  char src[VC_UQ_TEXT], base_src[VC_UQ_TEXT];
} writer;

/* The fields named prefix.<name> (no deeper key), indented by indent. */
static void write_fields(const writer *w, const char *prefix, int indent)
{
  const vc_uq_study *st = &w->c->spec;
  size_t len = strlen(prefix);
  vc_config_field fl;
  for (size_t k = 0; vc_config_field_get(k, &fl); k++) {
    if (strncmp(fl.key, prefix, len) || fl.key[len] != '.' || strchr(fl.key + len + 1, '.')) continue;
    const vc_param_range *r = vc_range_table_find(w->t, fl.key);
    double v = *(const double *)((const char *)w->s + fl.offset), scale = r->u.scale;
    const char *unit = r->unit, *source = w->base_src;
    for (size_t j = 0; j < st->nparams; j++)
      for (size_t q = 0; q < st->param[j].ntargets; q++)
        if (st->param[j].target[q] == fl.offset) {
          unit = st->param[j].unit;
          scale = st->param[j].to_internal;
          source = w->src;
        }
    fprintf(w->fp, "%*s%s: {value: ", indent, "", fl.key + len + 1);
    put_num(w->fp, v / scale);
    fputs(", unit: ", w->fp);
    vc_uq_put_quoted(w->fp, unit);
    fputs(", source: ", w->fp);
    vc_uq_put_quoted(w->fp, source);
    fputs("}\n", w->fp);
  }
}

static int write_member(const vc_cohort *c, size_t i, const char *dir, vc_error *err)
{
  /* as the loader reads them (src/config/load.c) */
  static const char *const co2_forms[] = {"product", "as_printed"}, *const buffers[] = {"in_vivo", "in_vitro"},
                           *const vo2_forms[] = {"supply_dependent", "fixed"}, *const forms[] = {"landed", "clock"};
  const vc_uq_study *st = &c->spec;
  vc_scenario *s = malloc(sizeof *s);
  writer w = {.c = c, .s = s};
  char name[64], title[sizeof st->name + 32];
  vc_afile f;
  int rc = s ? vc_ranges_builtin(&w.t, err) : nomem(err);
  if (!rc) rc = vc_cohort_member(c, i, s, err);
  member_file(c, i, name);
  if (!rc) rc = open_in(&f, dir, name, err);
  if (rc) {
    free(s);
    return rc;
  }
  w.fp = f.fp;
  snprintf(w.src, sizeof w.src, "cohort %s member %zu (seed %llu)", st->name, i, (unsigned long long)st->seed);
  snprintf(w.base_src, sizeof w.base_src, "cohort %.60s: the base patient's value (scenario '%.60s' of %.140s)",
           st->name, st->scenario.name, st->file);
  snprintf(title, sizeof title, "%s member %zu", st->name, i);
  fprintf(f.fp, "# Written by ventcred cohort from %s: member %zu (seed %llu).\n", st->file, i,
          (unsigned long long)st->seed);
  fputs("ventcred: patient\nname: ", f.fp);
  vc_uq_put_quoted(f.fp, title);
  fputs("\ndescription: ", f.fp);
  vc_uq_put_quoted(f.fp, st->population.description[0] ? st->population.description : st->name);
  fputs("\nmechanics:\n", f.fp);
  write_fields(&w, "mechanics", 2);
  if (s->lung.r2 > 0.0) {
    fputs("  efl:\n", f.fp);
    write_fields(&w, "mechanics.efl", 4);
  }
  if (s->gas.enabled) {
    fputs("gas_exchange:\n", f.fp);
    write_fields(&w, "gas_exchange", 2);
    fprintf(f.fp, "  co2_form: %s\n  acid_base: %s\n  vo2: %s\n", co2_forms[s->gas.co2_form],
            buffers[s->gas.acid_base], vo2_forms[s->gas.vo2_form]);
  }
  if (s->centre.in_patient) {
    fputs("respiratory_centre:\n", f.fp);
    fprintf(f.fp, "  form: %s\n", forms[s->centre.form]);
    write_fields(&w, "respiratory_centre", 2);
  }
  free(s);
  return finish(&f, err);
}

static int write_members_csv(const vc_cohort *c, const char *dir, vc_error *err)
{
  const vc_uq_study *st = &c->spec;
  vc_afile f;
  char name[64], cell[2 * VC_UQ_NAME + 4];
  int rc = open_in(&f, dir, "members.csv", err);
  if (rc) return rc;
  fputs("index,file,model_seed,status", f.fp);
  for (size_t j = 0; j < st->nparams; j++) {
    snprintf(cell, sizeof cell, "%s [%s]", st->param[j].name, st->param[j].unit);
    fputc(',', f.fp);
    vc_uq_put_cell(f.fp, cell);
  }
  fputs(",reason\n", f.fp);
  for (size_t i = 0; i < st->samples; i++) {
    member_file(c, i, name);
    fprintf(f.fp, "%zu,%s,%llu,%s", i, name, (unsigned long long)vc_uq_stream(st->seed, VC_UQ_TAG_MODEL, i),
            status_word[c->member[i].status]);
    for (size_t j = 0; j < st->nparams; j++) {
      fputc(',', f.fp);
      put_num(f.fp, c->x[i * st->nparams + j] / st->param[j].to_internal);
    }
    fputc(',', f.fp);
    vc_uq_put_cell(f.fp, c->member[i].reason);
    fputc('\n', f.fp);
  }
  return finish(&f, err);
}

static int write_manifest(const vc_cohort *c, const char *dir, vc_error *err)
{
  static const char *const q[] = {"vt_insp", "vt_exp", "rr", "etco2"};
  const vc_uq_study *st = &c->spec;
  const vc_uq_population *p = &st->population;
  vc_afile f;
  char name[64];
  int rc = open_in(&f, dir, "cohort.yaml", err);
  if (rc) return rc;
  FILE *fp = f.fp;
  fputs("# Written by ventcred cohort: the cohort, the population it stands for, its screen.\nid: ", fp);
  vc_uq_put_quoted(fp, st->name);
  fputs("\nspec: ", fp);
  vc_uq_put_quoted(fp, st->file);
  fprintf(fp, "\nspec_sha256: %s\nseed: %llu\nmembers: %zu\n", st->digest, (unsigned long long)st->seed,
          st->samples);
  fputs("population:\n  description: ", fp);
  vc_uq_put_quoted(fp, p->description);
  fputs("\n  source: ", fp);
  vc_uq_put_quoted(fp, p->source);
  fputs("\n  characteristics:", fp);
  if (!p->ntraits) fputs(" []", fp);
  for (size_t k = 0; k < p->ntraits; k++) {
    fputs("\n    - {name: ", fp);
    vc_uq_put_quoted(fp, p->trait[k].name);
    fputs(", min: ", fp);
    put_num(fp, p->trait[k].min);
    fputs(", max: ", fp);
    put_num(fp, p->trait[k].max);
    fputs(", unit: ", fp);
    vc_uq_put_quoted(fp, p->trait[k].unit);
    fputs(", source: ", fp);
    vc_uq_put_quoted(fp, p->trait[k].source);
    fputc('}', fp);
  }
  fputs("\nparameters:", fp);
  for (size_t j = 0; j < st->nparams; j++) {
    const vc_uq_param *a = &st->param[j];
    static const char *const kinds[] = {"normal", "lognormal", "uniform"};
    fputs("\n  - {name: ", fp);
    vc_uq_put_quoted(fp, a->name);
    fprintf(fp, ", distribution: %s, mean: ", kinds[a->dist.kind]);
    put_num(fp, a->dist.mean / a->to_internal);
    fputs(", sd: ", fp);
    put_num(fp, a->dist.sd / a->to_internal);
    fputs(", lower: ", fp);
    put_num(fp, a->dist.lower / a->to_internal);
    fputs(", upper: ", fp);
    put_num(fp, a->dist.upper / a->to_internal);
    fputs(", unit: ", fp);
    vc_uq_put_quoted(fp, a->unit);
    fputs(", source: ", fp);
    vc_uq_put_quoted(fp, a->source);
    fputc('}', fp);
  }
  fputs("\nscreen:", fp);
  if (!st->nscreen) fputs(" []", fp);
  for (size_t k = 0; k < st->nscreen; k++) {
    const vc_uq_screen *r = &st->screen[k];
    fprintf(fp, "\n  - {measure: %s, min: ", q[r->kind]);
    put_num(fp, r->min / r->to_internal);
    fputs(", max: ", fp);
    put_num(fp, r->max / r->to_internal);
    fputs(", unit: ", fp);
    vc_uq_put_quoted(fp, r->unit);
    fputs(", source: ", fp);
    vc_uq_put_quoted(fp, r->source);
    fputc('}', fp);
  }
  fprintf(fp, "\nincluded: %zu\nexcluded: %zu\nexcluded_members:", st->samples - c->excluded, c->excluded);
  if (!c->excluded) fputs(" []", fp);
  for (size_t i = 0; i < st->samples; i++) {
    if (c->member[i].status == VC_UQ_OK) continue;
    member_file(c, i, name);
    fprintf(fp, "\n  - {member: %zu, file: %s, status: %s, reason: ", i, name, status_word[c->member[i].status]);
    vc_uq_put_quoted(fp, c->member[i].reason);
    fputc('}', fp);
  }
  fputc('\n', fp);
  return finish(&f, err);
}

int vc_cohort_write(const vc_cohort *c, const char *dir, vc_error *err)
{
  if (c->spec.scenario.lung.ards.enabled)
    return vc_error_set(err, VC_EDATA, c->spec.file, 0, 0,
                        "the base patient has an ARDS block, which cohort patient files do not carry");
  int rc = vc_make_dir(dir, err);
  for (size_t i = 0; !rc && i < c->spec.samples; i++) rc = write_member(c, i, dir, err);
  if (!rc) rc = write_members_csv(c, dir, err);
  if (!rc) rc = write_manifest(c, dir, err);
  return rc;
}
