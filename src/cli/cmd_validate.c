/* cmd_validate.c — `ventcred validate`: runs the validation test definitions
 * (validation/V-<n>.yaml, ventcred/vtest.h) through the registry
 * (ventcred/registry.h), prints their verdicts and records each test's code,
 * options and files in the output directory's manifest (cache.h); with
 * --cached a test whose record still matches is not run again. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "cache.h"
#include "cli.h"
#include "ventcred/csv.h"
#include "ventcred/files.h"
#include "ventcred/registry.h"
#include "ventcred/table.h"

static const char usage[] =
    "usage: ventcred validate [ID...] [--root DIR] [--out-dir DIR] [--jobs N] [--quick] [--cached]\n"
    "\n"
    "Runs the validation tests DIR/validation/V-<n>.yaml (all, or the IDs given)\n"
    "against the comparators of DIR/comparators and writes, into the output\n"
    "directory, <ID>.csv (verdicts and metrics per QoI and rule set),\n"
    "<ID>-points.csv, <ID>-domain.csv and the kind's detail tables, then\n"
    "summary.csv, summary.json and junit.xml, cache/<ID>.csv (the verdicts and\n"
    "metrics at full precision) and " VC_MANIFEST_FILE " (the SHA-256 of the code, the\n"
    "options and every file each test read and wrote). Prints one line per test\n"
    "with its verdict under the seed's rule and under ventcred's, and the tally.\n"
    "Exit status 1 when any verdict is FAIL, 2 for bad input.\n"
    "\n"
    "options:\n"
    "  --root DIR      tree root (default .)\n"
    "  --out-dir DIR   output directory (default DIR/reports/results)\n"
    "  --jobs N        tests run at once, 1..64 (default 1); results do not depend on it\n"
    "  --quick         shortened runs (for tests; the verdicts are those of the short runs)\n"
    "  --cached        run only the tests whose record in the manifest does not match\n"
    "                  the code, the options and the files now\n"
    "  --help          this text\n";

/* Splits the test IDs (arguments that are not options or their values) from argv. */
static int split(int argc, char **argv, char **opts, char **ids, int *nids)
{
  int n = 0;
  opts[n++] = argv[0];
  *nids = 0;
  for (int i = 1; i < argc; i++) {
    if (argv[i][0] == '-') {
      opts[n++] = argv[i];
      if ((!strcmp(argv[i], "--root") || !strcmp(argv[i], "--out-dir") || !strcmp(argv[i], "--jobs")) && i + 1 < argc)
        opts[n++] = argv[++i];
    } else
      ids[(*nids)++] = argv[i];
  }
  return n;
}

/* ---- a test's result at full precision (cache/<ID>.csv) -------------------- */

/* The fields of vc_vresult that the summaries and the verdict lines use. */
static const char *const rec_names[] = {"qoi", "rule_set", "verdict", "value", "branch", "reason", "n", "bias",
                                        "rmse", "mape", "max_error", "r2", "share_inside", "numerical_error",
                                        "npoints", "test_seed", "test_ventcred"};
#define REC_NCOL (sizeof rec_names / sizeof *rec_names)

static void record_path(const char *out, const vc_vtest *t, char *buf, size_t size)
{
  snprintf(buf, size, "%s/cache/%s.csv", out, t->id);
}

static int record_write(const char *out, const vc_vresult *r, vc_error *err)
{
  static const char *const units[REC_NCOL] = {""};
  char dir[1300], path[1400];
  snprintf(dir, sizeof dir, "%s/cache", out);
  record_path(out, r->test, path, sizeof path);
  vc_table t = {.ncol = REC_NCOL};
  const vc_vtest *d = r->test;
  for (size_t q = 0; q < d->nqoi; q++)
    for (size_t j = 0; j < d->qoi[q].nset; j++) {
      const vc_vqoi_result *x = &r->q[q];
      const vc_outcome *o = &x->outcome[j];
      /* %.17g: every double reads back as itself */
      const double v[] = {o->value, x->metrics.bias, x->metrics.rmse, x->metrics.mape, x->metrics.max_err,
                          x->metrics.r2, x->metrics.share_inside, x->num_error};
      vc_table_add_row(&t);
      vc_table_text(&t, 0, d->qoi[q].name);
      vc_table_text(&t, 1, d->qoi[q].set[j].name);
      vc_table_text(&t, 2, vc_verdict_name(o->verdict));
      vc_table_num(&t, 3, v[0], VC_TABLE_SIG, 17);
      vc_table_int(&t, 4, o->branch);
      vc_table_text(&t, 5, o->reason);
      vc_table_int(&t, 6, (long long)x->metrics.n);
      for (size_t k = 1; k < 8; k++) vc_table_num(&t, 6 + k, v[k], VC_TABLE_SIG, 17);
      vc_table_int(&t, 14, (long long)x->npoints);
      vc_table_text(&t, 15, vc_verdict_name(r->seed));
      vc_table_text(&t, 16, vc_verdict_name(r->ventcred));
    }
  int rc = vc_make_dir(dir, err);
  vc_claim(path);
  if (!rc) rc = vc_table_write(&t, dir, strrchr(path, '/') + 1, rec_names, units, err);
  vc_table_free(&t);
  return rc;
}

static int verdict_of(const char *s, vc_verdict *v)
{
  for (int k = VC_VERDICT_PASS; k <= VC_VERDICT_FAIL; k++)
    if (!strcmp(s, vc_verdict_name((vc_verdict)k))) return *v = (vc_verdict)k, 1;
  return 0;
}

/* Reads back what record_write wrote for t; 0 when it does not fit t. */
static int record_read(const char *out, const vc_vtest *t, vc_vresult *r)
{
  char path[1400];
  record_path(out, t, path, sizeof path);
  vc_claim(path);
  vc_csv_text x;
  vc_error e;
  if (vc_csv_read_text(path, &x, &e)) return 0;
  memset(r, 0, sizeof *r);
  r->test = t;
  int ok = x.ncol == REC_NCOL;
  for (size_t c = 0; ok && c < REC_NCOL; c++) ok = !strcmp(x.header[c], rec_names[c]);
  size_t row = 0;
  for (size_t q = 0; ok && q < t->nqoi; q++)
    for (size_t j = 0; ok && j < t->qoi[q].nset; j++, row++) {
      char **c = &x.cells[row * REC_NCOL], *end;
      vc_vqoi_result *v = &r->q[q];
      double *num[] = {&v->outcome[j].value, &v->metrics.bias, &v->metrics.rmse, &v->metrics.mape,
                       &v->metrics.max_err, &v->metrics.r2, &v->metrics.share_inside, &v->num_error};
      ok = row < x.nrow && !strcmp(c[0], t->qoi[q].name) && !strcmp(c[1], t->qoi[q].set[j].name) &&
           verdict_of(c[2], &v->outcome[j].verdict) && verdict_of(c[15], &r->seed) && verdict_of(c[16], &r->ventcred) &&
           strlen(c[5]) < sizeof v->outcome[j].reason;
      for (size_t k = 0; ok && k < 8; k++) {
        *num[k] = strtod(c[k ? 6 + k : 3], &end);
        ok = !*end;
      }
      if (!ok) break;
      v->outcome[j].branch = (int)strtol(c[4], &end, 10);
      v->metrics.n = (size_t)strtoull(c[6], &end, 10);
      v->npoints = (size_t)strtoull(c[14], &end, 10);
      snprintf(v->outcome[j].reason, sizeof v->outcome[j].reason, "%s", c[5]);
    }
  ok = ok && row == x.nrow;
  vc_csv_text_free(&x);
  return ok;
}

/* ---- which test read and wrote each file -------------------------------- */

/* The test named by one path component [c, end): <ID>, <ID>.* or <ID>-*, or -1. */
static long test_named(const char *c, const char *end, vc_vtest *const *tests, size_t n)
{
  long best = -1;
  for (size_t i = 0; i < n; i++) {
    size_t len = strlen(tests[i]->id);
    if ((size_t)(end - c) >= len && !strncmp(c, tests[i]->id, len) &&
        (c + len == end || c[len] == '.' || c[len] == '-') && (best < 0 || len > strlen(tests[best]->id)))
      best = (long)i;
  }
  return best;
}

/* The test whose result file this is: named <ID>.* or <ID>-*, or inside a
 * directory <ID>/ (V-8's UQ studies); the nearest component decides; -1 if none. */
static long test_of(const char *path, vc_vtest *const *tests, size_t n)
{
  const char *end = path + strlen(path);
  while (end > path) {
    const char *c = end;
    while (c > path && c[-1] != '/') c--;
    long t = test_named(c, end, tests, n);
    if (t >= 0) return t;
    end = c > path ? c - 1 : path;
  }
  return -1;
}

/* owner[k]: the test of log entry k. An output belongs to the test it is
 * named after; an input to the test of the next output of the same thread
 * (vc_vtest_run reads its inputs, then writes its files, on one thread), or,
 * read by a worker thread that writes nothing (a cohort's members), to every
 * test of the run (OWNER_ALL): a change of it reruns them all, never none. */
#define OWNER_ALL (-2L)
static int attribute(const vc_runlog *l, vc_vtest *const *tests, size_t n, long *owner, vc_error *err)
{
  struct thread_next {
    pthread_t th;
    long next;
  } seen[65];
  size_t nseen = 0;
  for (size_t k = l->n; k-- > 0;) {
    const vc_runfile *f = &l->f[k];
    size_t s = 0;
    while (s < nseen && !pthread_equal(seen[s].th, f->thread)) s++;
    if (s == nseen && nseen < sizeof seen / sizeof *seen) seen[nseen++] = (struct thread_next){f->thread, -1};
    long next = s < nseen ? seen[s].next : -1;
    if (f->output) {
      next = test_of(f->path, tests, n);
      if (s < nseen) seen[s].next = next;
      if (next < 0)
        return vc_error_set(err, VC_EDATA, f->path, 0, 0, "cannot tell which validation test wrote this file");
    }
    owner[k] = next < 0 ? OWNER_ALL : next;
  }
  return 0;
}

/* Adds the rows of test t run now: its definition, its comparators and the
 * register (read before the run), the files it read and wrote (owner i),
 * and its record. */
static int add_test_rows(vc_manifest *m, const vc_vtest *t, long i, const char *root, const char *out,
                         const vc_comparator_set *set, const vc_runlog *l, const long *owner, const char *digest,
                         const char *options, vc_error *err)
{
  vc_runlog extra;
  vc_runlog_init(&extra, root);
  char path[1400];
  vc_runlog_add(&extra, t->path, 0);
  vc_runlog_add(&extra, set->reg->path, 0);
  for (size_t q = 0; q < t->nqoi; q++)
    for (size_t c = 0; c < t->qoi[q].ncomp; c++)
      for (size_t k = 0; k < set->n; k++)
        if (!strcmp(set->items[k]->id, t->qoi[q].comparator[c])) {
          vc_runlog_add(&extra, set->items[k]->path, 0);
          vc_runlog_add(&extra, set->items[k]->data_path, 0);
        }
  record_path(out, t, path, sizeof path);
  vc_runlog_add(&extra, path, 1);
  const vc_runfile **f = malloc((l->n + extra.n + 1) * sizeof *f);
  size_t nf = 0;
  int rc = extra.nomem || !f ? vc_error_set(err, VC_ENOMEM, NULL, 0, 0, "out of memory") : 0;
  for (size_t k = 0; !rc && k < l->n; k++)
    if (owner[k] == i || owner[k] == OWNER_ALL) f[nf++] = &l->f[k];
  for (size_t k = 0; !rc && k < extra.n; k++) f[nf++] = &extra.f[k];
  if (!rc) rc = vc_manifest_add_run(m, t->id, root, digest, options, f, nf, err);
  free(f);
  vc_runlog_free(&extra);
  return rc;
}

/* ---- the command ------------------------------------------------------------ */

int vc_cmd_validate(int argc, char **argv)
{
  const char *root = ".", *out = NULL, *jobs_text = "1";
  int quick = 0, cached = 0;
  vc_error err;
  vc_error_clear(&err);
  char **opts = calloc((size_t)argc + 1, sizeof *opts), **ids = calloc((size_t)argc + 1, sizeof *ids);
  if (!opts || !ids) {
    free(opts);
    free(ids);
    vc_error_set(&err, VC_ENOMEM, NULL, 0, 0, "out of memory");
    return vc_cli_fail(&err);
  }
  int nids, nopt = split(argc, argv, opts, ids, &nids);
  const vc_arg_opt o[] = {{"--root", &root, NULL},   {"--out-dir", &out, NULL}, {"--jobs", &jobs_text, NULL},
                          {"--quick", NULL, &quick}, {"--cached", NULL, &cached}};
  int status = vc_args_parse(nopt, opts, "validate", o, sizeof o / sizeof *o, usage);
  char outbuf[1200], cdir[1200], mpath[1300], digest[65], options[16], *sum_options = NULL;
  double jobs = 1;
  vc_vtest **all = NULL;
  size_t n = 0, nrun = 0, nstale = 0;
  vc_comparator_set *set = NULL;
  vc_vresult *res = NULL, *fresh = NULL;
  vc_vtest **run = NULL, **stale = NULL;
  vc_manifest old = {0}, now = {0};
  vc_runlog log = {.n = 0};
  long *owner = NULL;
  int rc = 0, logging = 0;
  if (status < 0) {
    rc = vc_arg_number("--jobs", jobs_text, 0.0, &jobs, &err);
    if (!rc && (jobs != (int)jobs || jobs > 64)) rc = vc_error_set(&err, VC_EINVAL, NULL, 0, 0, "--jobs must be a whole number in 1..64");
    if (!out) {
      snprintf(outbuf, sizeof outbuf, "%s/reports/results", root);
      out = outbuf;
    }
    snprintf(cdir, sizeof cdir, "%s/comparators", root);
    snprintf(mpath, sizeof mpath, "%s/" VC_MANIFEST_FILE, out);
    snprintf(options, sizeof options, "quick %d", quick);
    if (!rc) rc = vc_vtest_load_all(root, &all, &n, &err);
    if (!rc) rc = vc_comparator_set_load(cdir, &set, &err);
    run = calloc(n ? n : 1, sizeof *run);
    stale = calloc(n ? n : 1, sizeof *stale);
    res = calloc(n ? n : 1, sizeof *res);
    fresh = calloc(n ? n : 1, sizeof *fresh);
    size_t len = sizeof "tests";
    for (size_t i = 0; i < n; i++) len += strlen(all[i]->id) + 1;
    sum_options = calloc(len, 1);
    if (!rc && (!run || !stale || !res || !fresh || !sum_options))
      rc = vc_error_set(&err, VC_ENOMEM, NULL, 0, 0, "out of memory");
    for (int k = 0; !rc && k < nids; k++) {
      size_t i = 0;
      while (i < n && strcmp(all[i]->id, ids[k])) i++;
      if (i == n) rc = vc_error_set(&err, VC_EINVAL, NULL, 0, 0, "no test %s in %s/validation", ids[k], root);
    }
    for (size_t i = 0; !rc && i < n; i++) {
      int want = !nids;
      for (int k = 0; k < nids; k++) want |= !strcmp(all[i]->id, ids[k]);
      if (want) run[nrun++] = all[i];
    }
    if (!rc) rc = vc_make_dir(out, &err);
    if (!rc) rc = vc_manifest_read(&old, mpath, &err);
    if (!rc) rc = vc_manifest_code(&now, root, 0, digest, &err);
    /* A test is cached when its record matches and its full-precision result reads back. */
    for (size_t i = 0; !rc && i < nrun; i++) {
      int reuse = cached && !vc_manifest_stale(&old, run[i]->id, root, digest, options, NULL) &&
                  record_read(out, run[i], &res[i]);
      if (reuse) printf("%s: cached (code, options and files unchanged)\n", run[i]->id);
      else {
        if (cached) vc_manifest_stale(&old, run[i]->id, root, digest, options, stdout);
        stale[nstale++] = run[i];
      }
      strcat(strcat(sum_options, i ? " " : "tests "), run[i]->id);
    }
    /* what a test's last run wrote and this one may not (a table the kind no longer writes) goes first */
    for (size_t k = 0; !rc && k < nstale; k++) vc_manifest_remove_outputs(&old, stale[k]->id, root, out);
    if (!rc && nstale) {
      vc_runlog_start(&log, root);
      logging = 1;
      rc = vc_vtest_run_all(stale, nstale, root, set, out, quick, (int)jobs, fresh, &err);
      int lrc = vc_runlog_stop(&log, &err);
      if (!rc) rc = lrc;
      owner = malloc((log.n ? log.n : 1) * sizeof *owner);
      if (!rc && !owner) rc = vc_error_set(&err, VC_ENOMEM, NULL, 0, 0, "out of memory");
      if (!rc) rc = attribute(&log, stale, nstale, owner, &err);
      for (size_t i = 0, k = 0; !rc && i < nrun; i++)
        if (k < nstale && run[i] == stale[k]) {
          res[i] = fresh[k++];
          rc = record_write(out, &res[i], &err);
        }
    }
    /* The manifest: the code, then each test (rows of this run, or as recorded), then the summaries. */
    for (size_t i = 0, k = 0; !rc && i < n; i++) {
      if (k < nstale && all[i] == stale[k])
        rc = add_test_rows(&now, all[i], (long)k++, root, out, set, &log, owner, digest, options, &err);
      else rc = vc_manifest_copy(&now, &old, all[i]->id, &err);
    }
    if (!rc && (nstale || vc_manifest_stale(&old, "summary", root, digest, sum_options, cached ? stdout : NULL))) {
      vc_runlog sum;
      vc_runlog_start(&sum, root);
      rc = vc_validate_summaries(res, nrun, out, &err);
      int lrc = vc_runlog_stop(&sum, &err);
      if (!rc) rc = lrc;
      for (size_t i = 0; !rc && i < nrun; i++) {
        char path[1400];
        record_path(out, run[i], path, sizeof path);
        vc_runlog_add(&sum, path, 0);
      }
      if (!rc) rc = vc_manifest_add_log(&now, "summary", root, digest, sum_options, &sum, &err);
      vc_runlog_free(&sum);
    } else if (!rc) {
      printf("summaries: cached\n");
      rc = vc_manifest_copy(&now, &old, "summary", &err);
    }
    if (!rc) rc = vc_manifest_write(&now, mpath, &err);
  }
  size_t tally[5] = {0};
  if (status < 0 && !rc) {
    printf("%-6s %-15s %-15s %s\n", "test", "seed's rule", "ventcred's rule", "title");
    for (size_t i = 0; i < nrun; i++) {
      printf("%-6s %-15s %-15s %s\n", run[i]->id, vc_verdict_name(res[i].seed), vc_verdict_name(res[i].ventcred),
             run[i]->title);
      for (size_t q = 0; q < run[i]->nqoi; q++)
        for (size_t j = 0; j < run[i]->qoi[q].nset; j++) tally[res[i].q[q].outcome[j].verdict]++;
    }
    printf("verdicts (QoI x rule set): %zu PASS, %zu JUSTIFIED, %zu NOT RUN, %zu NOT COMPARABLE, %zu FAIL; results in %s\n",
           tally[VC_VERDICT_PASS], tally[VC_VERDICT_JUSTIFIED], tally[VC_VERDICT_NOT_RUN],
           tally[VC_VERDICT_NOT_COMPARABLE], tally[VC_VERDICT_FAIL], out);
  }
  if (logging) vc_runlog_free(&log);
  for (size_t i = 0; i < n; i++) vc_vtest_destroy(&all[i]);
  free(all);
  free(run);
  free(stale);
  free(res);
  free(fresh);
  free(owner);
  free(sum_options);
  vc_manifest_free(&old);
  vc_manifest_free(&now);
  vc_comparator_set_destroy(&set);
  free(opts);
  free(ids);
  if (status >= 0) return status;
  if (rc) return vc_cli_fail(&err);
  return tally[VC_VERDICT_FAIL] ? VC_EXIT_FAIL : VC_EXIT_OK;
}
