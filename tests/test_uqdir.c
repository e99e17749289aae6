/* test_uqdir.c — the measurement kind uq_directions (V-8, uqdirval.c) and
 * the interval it uses (vc_uq_bootstrap_interval): the shipped V-8
 * definition run on a tiny study in a temporary tree passes with right
 * expectations and fails with a flipped expected sign and with a model
 * fault (the dead space's effect on etCO2 removed); its files are laid out
 * as stated; bad expectation files and parameters are refused at
 * file:line:column.
 *
 * The tiny study: the healthy passive patient on pressure control 15/5
 * cmH2O, 120 s, outputs over 60-120 s, 12 LHS samples of E_L (CV 20 %) and
 * V_D (CV 40 %). At N = 12 the 90 % interval of rho half-spans about 0.45
 * (1.645 / sqrt(N - 1)), so only strong effects are determined: E_L -> VT
 * (a passive single-compartment lung on pressure control: VT = dP (1 -
 * exp(-Ti / tau)) / E) and V_D -> etCO2 (less alveolar ventilation). Runs take
 * a few seconds. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "vc_test.h"
#include "ventcred/csv.h"
#include "ventcred/registry.h"
#include "ventcred/uq.h"

static char repo[1024]; /* the working directory: the repository root */

static const char study_text[] =
    "ventcred: study\nname: tiny\nscenario: s.yaml\nwindow: {from: 60 s, to: 120 s}\ndesign: lhs\n"
    "samples: 50\nseed: 7\nbootstrap: 200\nparameters:\n"
    "  - {name: E_L, set: [mechanics.e_lung], distribution: lognormal, mean: 13, sd: 2.6, unit: mmHg/L, source: t}\n"
    "  - {name: V_D, set: [%s], distribution: lognormal, mean: 0.15, sd: 0.06, unit: %s, source: t}\n"
    "outputs:\n  - {name: VT, measure: vt_exp, unit: L}\n  - {name: etCO2, measure: etco2, unit: mmHg}\n";

/* The expectations of the tiny study; %s: the sign of E_L -> VT. */
static const char expected_text[] =
    "ventcred: expected-directions\nstudies:\n  - study: tiny\n    pairs:\n"
    "      - {parameter: E_L, output: VT, expected: \"%s\", basis: seed, sources: [a]}\n"
    "      - {parameter: V_D, output: etCO2, expected: \"+\", basis: seed, sources: [b, c]}\n"
    "      - {parameter: E_L, output: etCO2, expected: not stated, basis: none, sources: []}\n"
    "      - {parameter: V_D, output: VT, expected: not stated, basis: none, sources: []}\n"
    "      - {parameter: delta, output: VT, expected: not stated, basis: none, sources: []}\n";

static void write_fmt(const char *root, const char *name, const char *fmt, const char *a, const char *b)
{
  char text[4096], path[1200];
  snprintf(text, sizeof text, fmt, a, b);
  vc_test_write(root, name, text, path, sizeof path);
}

/* The shipped V-8.yaml with its parameters replaced by params, into root/validation/V-8.yaml. */
static void write_definition(const char *root, const char *params)
{
  FILE *f = fopen("validation/V-8.yaml", "rb");
  assert_non_null(f);
  static char buf[1 << 16], out[1 << 16];
  size_t n = fread(buf, 1, sizeof buf - 1, f);
  fclose(f);
  buf[n] = '\0';
  char *from = strstr(buf, "\nparameters:\n"), *to = strstr(buf, "\npopulation:");
  assert_true(from && to && from < to);
  snprintf(out, sizeof out, "%.*s\nparameters:\n%s%s", (int)(from - buf), buf, params, to);
  char path[1200];
  vc_test_write(root, "validation/V-8.yaml", out, path, sizeof path);
}

static const char params_ok[] = "  studies: \"study.yaml\"\n  expected: \"e.yaml\"\n  samples: 12\n  level: 0.90\n";

/* A tree (the seed's healthy patient: a fixture whose directions do not move with the shipped set) with the tiny study (V_D set on target, in unit) and expectations with sign el_vt. */
static void make_tree(char *root, size_t size, const char *target, const char *unit, const char *el_vt)
{
  vc_test_mkdtemp(root, size);
  char p[1200], scen[4096];
  snprintf(p, sizeof p, "%s/validation", root);
  assert_int_equal(mkdir(p, 0777), 0);
  snprintf(p, sizeof p, "%s/out", root);
  assert_int_equal(mkdir(p, 0777), 0);
  snprintf(scen, sizeof scen,
           "ventcred: scenario\nname: tiny\npatient: %s/validation/patients/seed/healthy.yaml\n"
           "ventilator: %s/validation/ventilators/pc15-peep5.yaml\nduration: 120 s\noutput:\n  rate: 50 Hz\nseed: 1\n",
           repo, repo);
  vc_test_write(root, "s.yaml", scen, p, sizeof p);
  write_fmt(root, "study.yaml", study_text, target, unit);
  write_fmt(root, "e.yaml", expected_text, el_vt, "");
  write_definition(root, params_ok);
}

/* Runs root's V-8 (quick or not) against the shipped comparators; *res filled. */
static int run_v8(const char *root, int quick, vc_vresult *res, vc_error *err)
{
  char path[1200], out[1200];
  snprintf(path, sizeof path, "%s/validation/V-8.yaml", root);
  snprintf(out, sizeof out, "%s/out", root);
  vc_vtest *t = NULL;
  vc_comparator_set *set = NULL;
  int rc = vc_vtest_load(path, &t, err);
  if (!rc) rc = vc_comparator_set_load("comparators", &set, err);
  if (!rc) rc = vc_vtest_run(t, root, set, out, quick, res, err);
  vc_comparator_set_destroy(&set);
  vc_vtest_destroy(&t);
  return rc;
}

/* Verdict column of the row (study, input, output) of root/out/V-8-pairs.csv. */
static void pair_verdict(const char *root, const char *input, const char *output, char *v, size_t size)
{
  char path[1200];
  snprintf(path, sizeof path, "%s/out/V-8-pairs.csv", root);
  vc_csv_text t;
  vc_error e;
  if (vc_csv_read_text(path, &t, &e)) fail_msg("%s", e.message);
  assert_int_equal(t.ncol, 11);
  assert_string_equal(t.header[4], "n [1]");
  assert_string_equal(t.header[10], "source");
  v[0] = '\0';
  for (size_t r = 0; r < t.nrow; r++)
    if (!strcmp(t.cells[r * t.ncol + 1], input) && !strcmp(t.cells[r * t.ncol + 2], output))
      snprintf(v, size, "%s", t.cells[r * t.ncol + 8]);
  vc_csv_text_free(&t);
}

static void right_expectations_pass_and_files_are_laid_out(void **state)
{
  (void)state;
  char root[512], v[64], p[1200];
  make_tree(root, sizeof root, "gas_exchange.v_dead", "L", "-");
  vc_vresult res;
  vc_error err;
  if (run_v8(root, 0, &res, &err)) fail_msg("%s", err.message);
  assert_int_equal(res.seed, VC_VERDICT_PASS);
  assert_int_equal(res.ventcred, VC_VERDICT_PASS);
  pair_verdict(root, "E_L", "VT", v, sizeof v);
  assert_string_equal(v, "confirmed");
  pair_verdict(root, "V_D", "etCO2", v, sizeof v);
  assert_string_equal(v, "confirmed");
  pair_verdict(root, "delta", "VT", v, sizeof v);
  assert_string_equal(v, "not judged");
  /* The study's directory holds vc_uq_write's files and nothing else. */
  snprintf(p, sizeof p, "%s/out/V-8/tiny", root);
  static const char *const files[] = {"design.csv",   "outputs.csv",  "failures.csv",    "summary.csv", "histogram.csv",
                                      "spearman.csv", "prcc.csv",     "convergence.csv", "summary.json"};
  for (size_t i = 0; i < sizeof files / sizeof *files; i++) assert_int_equal(vc_test_count(p, files[i]), 1);
  assert_int_equal(vc_test_count(p, "."), 11); /* the nine, "." and ".." */
  /* The sampled ranges are the exercised domain. */
  assert_int_equal(res.ndomain, 2);
  assert_string_equal(res.domain[0].name, "tiny E_L");
  assert_true(res.domain[0].min > 7.0 && res.domain[0].max < 22.0);
  vc_test_rmdir(root);
}

/* A planted fault in the expectations: E_L -> VT expected "+". */
static void flipped_sign_fails(void **state)
{
  (void)state;
  if (!vc_test_full()) skip(); /* a UQ study of minutes under valgrind; right_expectations_pass_and_files_are_laid_out runs there */
  char root[512], v[64];
  make_tree(root, sizeof root, "gas_exchange.v_dead", "L", "+");
  vc_vresult res;
  vc_error err;
  if (run_v8(root, 0, &res, &err)) fail_msg("%s", err.message);
  pair_verdict(root, "E_L", "VT", v, sizeof v);
  assert_string_equal(v, "contradicted");
  assert_int_equal(res.q[0].outcome[0].verdict, VC_VERDICT_FAIL); /* contradicted: 1 against 0 */
  assert_int_equal(res.seed, VC_VERDICT_FAIL);
  assert_int_equal(res.ventcred, VC_VERDICT_FAIL);
  vc_test_rmdir(root);
}

/* A planted model fault: the dead space no longer acts on etCO2 (the study's
 * V_D is drawn but set on rho_sed, which only the respiratory centre reads,
 * absent from the passive scenario): V_D -> etCO2 is undetermined, so not
 * confirmed. */
static void dead_space_effect_removed_fails(void **state)
{
  (void)state;
  if (!vc_test_full()) skip(); /* a UQ study of minutes under valgrind; right_expectations_pass_and_files_are_laid_out runs there */
  char root[512], v[64];
  make_tree(root, sizeof root, "respiratory_centre.rho_sed", "\"1\"", "-");
  vc_vresult res;
  vc_error err;
  if (run_v8(root, 0, &res, &err)) fail_msg("%s", err.message);
  pair_verdict(root, "V_D", "etCO2", v, sizeof v);
  assert_string_equal(v, "undetermined");
  VC_ASSERT_NEAR(res.q[1].outcome[0].value, 50.0, 1e-9); /* MAPE of a share of 1/2 against 1 */
  assert_int_equal(res.seed, VC_VERDICT_FAIL);
  assert_int_equal(res.ventcred, VC_VERDICT_FAIL);
  vc_test_rmdir(root);
}

/* The shipped V-8 in a quick run: every parameter and output of the shipped
 * studies has its shipped expectation (else an error). */
static void shipped_definition_runs_quick(void **state)
{
  (void)state;
  if (!vc_test_full()) skip();
  char out[512];
  vc_test_mkdtemp(out, sizeof out);
  vc_vtest *t = NULL;
  vc_comparator_set *set = NULL;
  vc_vresult res;
  vc_error err;
  assert_int_equal(vc_vtest_load("validation/V-8.yaml", &t, &err), 0);
  assert_int_equal(t->status, VC_VTEST_RUN);
  assert_int_equal(vc_comparator_set_load("comparators", &set, &err), 0);
  if (vc_vtest_run(t, ".", set, out, 1, &res, &err)) fail_msg("%s", err.message);
  assert_int_equal(res.q[0].npoints, 1);
  assert_true(res.seed != VC_VERDICT_NOT_RUN);
  char p[700];
  snprintf(p, sizeof p, "%s/V-8/lung-gas", out);
  assert_int_equal(vc_test_count(p, "."), 11);
  snprintf(p, sizeof p, "%s/V-8/centre", out);
  assert_int_equal(vc_test_count(p, "."), 11);
  vc_comparator_set_destroy(&set);
  vc_vtest_destroy(&t);
  vc_test_rmdir(out);
}

/* Runs root's V-8 after replacing the expectations or the parameters; the error must match. */
static void expect_error(const char *root, const char *expected, const char *params, int code, int line, int column,
                         const char *text)
{
  char p[1200];
  if (expected) vc_test_write(root, "e.yaml", expected, p, sizeof p);
  write_definition(root, params ? params : params_ok);
  vc_vresult res;
  vc_error err;
  VC_ASSERT_ERROR(run_v8(root, 1, &res, &err), &err, code, line, column, text);
}

static void bad_expectations_and_parameters_refused(void **state)
{
  (void)state;
  char root[512], p[1200];
  make_tree(root, sizeof root, "gas_exchange.v_dead", "L", "-");
  static const char head[] = "ventcred: expected-directions\nstudies:\n  - study: tiny\n    pairs:\n";
  char buf[2048];
  const char *el_vt = "      - {parameter: E_L, output: VT, expected: \"-\", basis: seed, sources: [a]}\n";
  const char *rest = "      - {parameter: V_D, output: etCO2, expected: \"+\", basis: seed, sources: [b]}\n"
                     "      - {parameter: E_L, output: etCO2, expected: none, basis: x, sources: [c]}\n";
  /* A pair missing: (V_D, VT). */
  snprintf(buf, sizeof buf, "%s%s%s", head, el_vt, rest);
  expect_error(root, buf, NULL, VC_EKEY, 5, 7, "no expected direction for (V_D, VT)");
  /* A second pair. */
  snprintf(buf, sizeof buf, "%s%s%s%s", head, el_vt, el_vt, rest);
  expect_error(root, buf, NULL, VC_EKEY, 6, 9, "a second pair (E_L, VT)");
  /* A judged parameter the study does not vary; an unknown output; a sign that is none of the four. */
  snprintf(buf, sizeof buf, "%s      - {parameter: R, output: VT, expected: \"-\", basis: s, sources: [a]}\n", head);
  expect_error(root, buf, NULL, VC_EKEY, 5, 21, "'R' is no parameter of study tiny");
  snprintf(buf, sizeof buf, "%s      - {parameter: E_L, output: MV, expected: \"-\", basis: s, sources: [a]}\n", head);
  expect_error(root, buf, NULL, VC_EKEY, 5, 34, "'MV' is no output of study tiny");
  snprintf(buf, sizeof buf, "%s      - {parameter: E_L, output: VT, expected: up, basis: s, sources: [a]}\n", head);
  expect_error(root, buf, NULL, VC_ERANGE, 5, 48, "up");
  /* No sources; another file type; no entry for the study. */
  snprintf(buf, sizeof buf, "%s      - {parameter: E_L, output: VT, expected: \"-\", basis: s}\n", head);
  expect_error(root, buf, NULL, VC_EKEY, 5, 9, "sources");
  expect_error(root, "ventcred: study\nstudies: []\n", NULL, VC_EKEY, 1, 11, "expected-directions");
  expect_error(root, "ventcred: expected-directions\nstudies:\n  - study: other\n    pairs: []\n", NULL, VC_EKEY, 3,
               3, "no expected directions for study tiny");
  expect_error(root, "ventcred: expected-directions\nstudies:\n  - study: tiny\n", NULL, VC_EKEY, 3, 5, "pairs");
  expect_error(root, "ventcred: expected-directions\nstudies: 3\n", NULL, VC_ETYPE, 2, 10, "");
  snprintf(p, sizeof p, "%s/e.yaml", root);
  remove(p);
  expect_error(root, NULL, NULL, VC_EIO, 0, 0, "");
  /* Parameters: the definition's line of each (line 8: kind; line 9: parameters). */
  write_fmt(root, "e.yaml", expected_text, "-", "");
  expect_error(root, NULL, "  studies: \"study.yaml\"\n  expected: \"e.yaml\"\n  level: 1.5\n", VC_ERANGE, 12, 10,
               "a coverage in (0, 1)");
  expect_error(root, NULL, "  studies: \"study.yaml\"\n  expected: \"e.yaml\"\n  samples: 2.5\n", VC_ERANGE, 12, 12,
               "whole number");
  expect_error(root, NULL, "  studies: \"study.yaml\"\n  expected: \"e.yaml\"\n  quick_samples: 1\n", VC_ERANGE, 12,
               18, "whole number");
  expect_error(root, NULL, "  studies: \"a b c d e f g h i\"\n  expected: \"e.yaml\"\n", VC_ERANGE, 10, 12,
               "at most 8 paths");
  expect_error(root, NULL, "  expected: \"e.yaml\"\n", VC_EKEY, 8, 7, "'studies' and 'expected'");
  expect_error(root, NULL, "  studies: \"nothing.yaml\"\n  expected: \"e.yaml\"\n", VC_EIO, 0, 0, "study file");
  vc_test_rmdir(root);
}

/* The whole expectations file is checked before any study runs: the shipped one passes; a bad pair
 * of a study listed after the one the definition runs is refused at its position (it was reached
 * only when that study ran, and never when no definition ran it). */
static void expectations_checked_before_any_run(void **state)
{
  (void)state;
  FILE *f = fopen("credibility/expected-directions.yaml", "rb");
  assert_non_null(f);
  static char shipped[1 << 17];
  size_t n = fread(shipped, 1, sizeof shipped, f);
  fclose(f);
  vc_error err;
  vc_error_clear(&err);
  assert_int_equal(vc_expected_directions_check_buffer("shipped", shipped, n, &err), 0);
  static const char later[] = "      - {parameter: E_L, output: VT, expected: down, basis: s, sources: [a]}\n";
  char buf[4096], tail[512];
  snprintf(tail, sizeof tail, "  - study: other\n    pairs:\n%s", later);
  snprintf(buf, sizeof buf, expected_text, "-");
  strncat(buf, tail, sizeof buf - strlen(buf) - 1);
  VC_ASSERT_ERROR(vc_expected_directions_check_buffer("e.yaml", buf, strlen(buf), &err), &err, VC_ERANGE, 12, 48,
                  "down");
  char root[512], p[1200];
  make_tree(root, sizeof root, "gas_exchange.v_dead", "L", "-");
  vc_test_write(root, "e.yaml", buf, p, sizeof p);
  write_definition(root, params_ok);
  vc_vresult res;
  VC_ASSERT_ERROR(run_v8(root, 1, &res, &err), &err, VC_ERANGE, 12, 48, "down");
  snprintf(p, sizeof p, "%s/out/V-8", root);
  assert_int_equal(access(p, F_OK), -1); /* refused before the first study ran */
  vc_test_rmdir(root);
}

/* The interval at any level: nested in the 95 % one, which is vc_uq_bootstrap_ci's. */
static void bootstrap_interval_levels(void **state)
{
  (void)state;
  double x[40], y[40], lo95, hi95, lo, hi, lo90, hi90;
  for (int i = 0; i < 40; i++) {
    x[i] = i;
    y[i] = 0.05 * i + sin(1.7 * i); /* a weak rising trend under noise */
  }
  vc_error err;
  assert_int_equal(vc_uq_bootstrap_ci(x, y, 40, 500, 3, 1, &lo95, &hi95, &err), 0);
  assert_int_equal(vc_uq_bootstrap_interval(x, y, 40, 500, 3, 1, 0.95, &lo, &hi, &err), 0);
  VC_ASSERT_NEAR(lo, lo95, 0.0);
  VC_ASSERT_NEAR(hi, hi95, 0.0);
  assert_int_equal(vc_uq_bootstrap_interval(x, y, 40, 500, 3, 1, 0.90, &lo90, &hi90, &err), 0);
  assert_true(lo95 < lo90 && lo90 < hi90 && hi90 < hi95);
  VC_ASSERT_ERROR(vc_uq_bootstrap_interval(x, y, 40, 500, 3, 1, 1.0, &lo, &hi, &err), &err, VC_EINVAL, 0, 0,
                  "level");
  assert_true(isnan(lo) && isnan(hi));
  VC_ASSERT_ERROR(vc_uq_bootstrap_interval(x, y, 40, 500, 3, 1, 0.0, &lo, &hi, &err), &err, VC_EINVAL, 0, 0,
                  "level");
}

int main(void)
{
  if (!getcwd(repo, sizeof repo)) return 1;
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(bootstrap_interval_levels),
      cmocka_unit_test(right_expectations_pass_and_files_are_laid_out),
      cmocka_unit_test(flipped_sign_fails),
      cmocka_unit_test(dead_space_effect_removed_fails),
      cmocka_unit_test(bad_expectations_and_parameters_refused),
      cmocka_unit_test(expectations_checked_before_any_run),
      cmocka_unit_test(shipped_definition_runs_quick),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
