/* cache.c — manifests of result sets (see cache.h). */
#define _XOPEN_SOURCE 700 /* realpath */
#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <nettle/sha2.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <gsl/gsl_version.h>
#include <sundials/sundials_version.h>
#include <yaml.h>

#include "cache.h"
#include "ventcred/csv.h"
#include "ventcred/files.h"
#include "ventcred/sha256.h"
#include "ventcred/table.h"

/* The compile command of the library and the binary, from the Makefile. */
#ifndef VC_BUILD_FLAGS
#define VC_BUILD_FLAGS "unknown"
#endif

static char *dup_or_null(const char *s) { return s ? strdup(s) : NULL; }

void vc_root_path(const char *root, const char *file, char *buf, size_t size)
{
  if (file[0] == '/') snprintf(buf, size, "%s", file);
  else snprintf(buf, size, "%s/%s", root, file);
}

void vc_claim(const char *path)
{
  struct stat st;
  if (stat(path, &st) == 0) vc_output_note(&st, NULL);
}

static void hex_of(const uint8_t d[SHA256_DIGEST_SIZE], char hex[65])
{
  for (int i = 0; i < SHA256_DIGEST_SIZE; i++) sprintf(hex + 2 * i, "%02x", d[i]);
}

static void text_digest(const char *text, char hex[65])
{
  struct sha256_ctx c;
  uint8_t d[SHA256_DIGEST_SIZE];
  sha256_init(&c);
  sha256_update(&c, strlen(text), (const uint8_t *)text);
  sha256_digest(&c, SHA256_DIGEST_SIZE, d);
  hex_of(d, hex);
}

/* ---- rows ------------------------------------------------------------------- */

int vc_manifest_add(vc_manifest *m, const char *set, const char *role, const char *file, const char *sha,
                    vc_error *err)
{
  if (m->n == m->cap) {
    size_t cap = m->cap ? 2 * m->cap : 64;
    vc_mrow *r = realloc(m->row, cap * sizeof *r);
    if (!r) return vc_error_set(err, VC_ENOMEM, NULL, 0, 0, "out of memory");
    m->row = r;
    m->cap = cap;
  }
  vc_mrow *r = &m->row[m->n];
  r->set = dup_or_null(set);
  r->role = dup_or_null(role);
  r->file = dup_or_null(file);
  snprintf(r->sha, sizeof r->sha, "%s", sha);
  if (!r->set || !r->role || !r->file) {
    free(r->set);
    free(r->role);
    free(r->file);
    return vc_error_set(err, VC_ENOMEM, NULL, 0, 0, "out of memory");
  }
  m->n++;
  return 0;
}

void vc_manifest_free(vc_manifest *m)
{
  for (size_t i = 0; i < m->n; i++) {
    free(m->row[i].set);
    free(m->row[i].role);
    free(m->row[i].file);
  }
  free(m->row);
  *m = (vc_manifest){0};
}

static const char *const columns[] = {"set", "role", "file", "sha256"};

int vc_manifest_read(vc_manifest *m, const char *path, vc_error *err)
{
  struct stat st;
  if (stat(path, &st) != 0 && errno == ENOENT) return 0;
  vc_claim(path);
  vc_csv_text t;
  int rc = vc_csv_read_text(path, &t, err);
  if (rc) return rc;
  if (t.ncol != 4)
    rc = vc_error_set(err, VC_EDATA, path, 1, 1, "a manifest has the columns set,role,file,sha256");
  for (size_t c = 0; !rc && c < 4; c++)
    if (strcmp(t.header[c], columns[c]))
      rc = vc_error_set(err, VC_EDATA, path, 1, 1, "a manifest has the columns set,role,file,sha256");
  for (size_t i = 0; !rc && i < t.nrow; i++) {
    char **c = &t.cells[4 * i];
    rc = vc_manifest_add(m, c[0], c[1], c[2], c[3], err);
  }
  vc_csv_text_free(&t);
  return rc;
}

int vc_manifest_write(const vc_manifest *m, const char *path, vc_error *err)
{
  char dir[4096];
  snprintf(dir, sizeof dir, "%s", path);
  char *slash = strrchr(dir, '/');
  const char *file = slash ? slash + 1 : path;
  if (slash) *slash = '\0';
  else snprintf(dir, sizeof dir, ".");
  static const char *const units[] = {"", "", "", ""};
  vc_table t = {.ncol = 4};
  for (size_t i = 0; i < m->n; i++) {
    vc_table_add_row(&t);
    vc_table_text(&t, 0, m->row[i].set);
    vc_table_text(&t, 1, m->row[i].role);
    vc_table_text(&t, 2, m->row[i].file);
    vc_table_text(&t, 3, m->row[i].sha);
  }
  vc_claim(path);
  int rc = vc_table_write(&t, dir, file, columns, units, err);
  vc_table_free(&t);
  return rc;
}

int vc_manifest_has(const vc_manifest *old, const char *set)
{
  for (size_t i = 0; i < old->n; i++)
    if (!strcmp(old->row[i].set, set)) return 1;
  return 0;
}

size_t vc_manifest_remove_outputs(const vc_manifest *old, const char *set, const char *root, const char *out)
{
  char dir[PATH_MAX], path[PATH_MAX + 8], real[PATH_MAX];
  if (!realpath(out, dir)) return 0;
  size_t n = strlen(dir), removed = 0;
  for (size_t i = 0; i < old->n; i++) {
    if (strcmp(old->row[i].set, set) || strcmp(old->row[i].role, "output")) continue;
    vc_root_path(root, old->row[i].file, path, sizeof path);
    if (realpath(path, real) && !strncmp(real, dir, n) && real[n] == '/' && !remove(real)) removed++;
  }
  return removed;
}

int vc_manifest_copy(vc_manifest *m, const vc_manifest *old, const char *set, vc_error *err)
{
  int rc = 0;
  for (size_t i = 0; !rc && i < old->n; i++)
    if (!strcmp(old->row[i].set, set))
      rc = vc_manifest_add(m, set, old->row[i].role, old->row[i].file, old->row[i].sha, err);
  return rc;
}

/* ---- code ------------------------------------------------------------------- */

static int visible(const struct dirent *e) { return e->d_name[0] != '.'; }
static int by_bytes(const struct dirent **a, const struct dirent **b) { return strcmp((*a)->d_name, (*b)->d_name); }

/* Adds a code row for every regular file under root/rel, sorted by path
 * (none when it does not exist). */
static int code_tree(vc_manifest *m, const char *root, const char *rel, int report, vc_error *err)
{
  char path[4096];
  vc_root_path(root, rel, path, sizeof path);
  struct stat st;
  if (stat(path, &st) != 0)
    return errno == ENOENT ? 0 : vc_error_set(err, VC_EIO, path, 0, 0, "cannot read: %s", strerror(errno));
  if (S_ISREG(st.st_mode)) {
    char hex[65];
    int rc = vc_sha256_file(path, hex, err);
    return rc ? rc : vc_manifest_add(m, "code", "code", rel, hex, err);
  }
  if (!S_ISDIR(st.st_mode) || (!report && !strcmp(rel, "src/report"))) return 0;
  struct dirent **list = NULL;
  int n = scandir(path, &list, visible, by_bytes), rc = 0;
  if (n < 0) return vc_error_set(err, VC_EIO, path, 0, 0, "cannot list: %s", strerror(errno));
  for (int i = 0; i < n; i++) {
    char child[4096];
    snprintf(child, sizeof child, "%s/%s", rel, list[i]->d_name);
    if (!rc) rc = code_tree(m, root, child, report, err);
    free(list[i]);
  }
  free(list);
  return rc;
}

/* Digest of the rows of set "code" of m ("file sha\n" each, in order). */
static void code_digest(const vc_manifest *m, char hex[65])
{
  struct sha256_ctx c;
  uint8_t d[SHA256_DIGEST_SIZE];
  sha256_init(&c);
  for (size_t i = 0; i < m->n; i++)
    if (!strcmp(m->row[i].set, "code")) {
      sha256_update(&c, strlen(m->row[i].file) + 1, (const uint8_t *)m->row[i].file);
      sha256_update(&c, 64, (const uint8_t *)m->row[i].sha);
    }
  sha256_digest(&c, SHA256_DIGEST_SIZE, d);
  hex_of(d, hex);
}

int vc_manifest_code(vc_manifest *m, const char *root, int report, char digest[65], vc_error *err)
{
  char sundials[64] = "unknown", build[4096], hex[65];
  SUNDIALSGetVersion(sundials, (int)sizeof sundials);
  snprintf(build, sizeof build, "compiler %s\nflags %s\nSUNDIALS %s\nGSL %s\nlibyaml %s\n", __VERSION__,
           VC_BUILD_FLAGS, sundials, gsl_version, yaml_get_version_string());
  text_digest(build, hex);
  int rc = vc_manifest_add(m, "code", "code", "(build)", hex, err);
  static const char *const trees[] = {"credibility/ranges.yaml", "include", "src"};
  for (size_t i = 0; !rc && i < sizeof trees / sizeof *trees; i++) rc = code_tree(m, root, trees[i], report, err);
  if (!rc) code_digest(m, digest);
  return rc;
}

/* ---- comparing ---------------------------------------------------------------- */

/* SHA-256 of a recorded file now; 0 when it cannot be read. */
static int digest_now(const char *root, const vc_mrow *r, char hex[65])
{
  char path[4096];
  vc_error e;
  vc_root_path(root, r->file, path, sizeof path);
  if (!strcmp(r->role, "output")) vc_claim(path);
  return vc_sha256_file(path, hex, &e) == 0;
}

size_t vc_manifest_stale(const vc_manifest *old, const char *set, const char *root, const char *code_digest_now,
                         const char *options, FILE *fp)
{
  size_t bad = 0, rows = 0;
  int have_options = 0;
  for (size_t i = 0; i < old->n; i++) {
    const vc_mrow *r = &old->row[i];
    if (strcmp(r->set, set)) continue;
    rows++;
    const char *why = NULL;
    char hex[65];
    if (!strcmp(r->role, "code")) {
      if (strcmp(r->sha, code_digest_now)) why = "the code changed";
    } else if (!strcmp(r->role, "options")) {
      have_options = 1;
      if (options && strcmp(r->file, options)) why = "other options";
    } else if (!digest_now(root, r, hex)) {
      why = "missing";
    } else if (strcmp(hex, r->sha)) {
      why = "changed";
    }
    if (!why) continue;
    bad++;
    if (!fp) continue;
    if (!strcmp(r->role, "code") || !strcmp(r->role, "options")) fprintf(fp, "  %s: %s\n", set, why);
    else fprintf(fp, "  %s: %s %s %s\n", set, r->role, r->file, why);
  }
  if (!rows || (options && !have_options)) {
    bad++;
    if (fp) fprintf(fp, "  %s: no record\n", set);
  }
  return bad;
}

static const vc_mrow *code_row(const vc_manifest *m, const char *file)
{
  for (size_t i = 0; i < m->n; i++)
    if (!strcmp(m->row[i].set, "code") && !strcmp(m->row[i].file, file)) return &m->row[i];
  return NULL;
}

size_t vc_manifest_code_diff(const vc_manifest *old, const vc_manifest *now, FILE *fp)
{
  size_t n = 0;
  for (size_t i = 0; i < old->n; i++) {
    const vc_mrow *r = &old->row[i], *s;
    if (strcmp(r->set, "code")) continue;
    if (!(s = code_row(now, r->file))) fprintf(fp, "  code: %s removed\n", r->file), n++;
    else if (strcmp(s->sha, r->sha)) fprintf(fp, "  code: %s changed\n", r->file), n++;
  }
  for (size_t i = 0; i < now->n; i++)
    if (!strcmp(now->row[i].set, "code") && !code_row(old, now->row[i].file))
      fprintf(fp, "  code: %s new\n", now->row[i].file), n++;
  return n;
}

/* ---- the file log -------------------------------------------------------------- */

void vc_runlog_add(vc_runlog *l, const char *path, int output)
{
  char real[PATH_MAX];
  const char *p = realpath(path, real) ? real : path;
  size_t n = strlen(l->root);
  if (n && !strncmp(p, l->root, n) && p[n] == '/') p += n + 1;
  pthread_mutex_lock(&l->lock);
  if (l->n == l->cap) {
    size_t cap = l->cap ? 2 * l->cap : 256;
    vc_runfile *f = realloc(l->f, cap * sizeof *f);
    if (f) {
      l->f = f;
      l->cap = cap;
    }
  }
  char *copy = l->n < l->cap ? strdup(p) : NULL;
  if (copy) l->f[l->n++] = (vc_runfile){copy, output, pthread_self()};
  else l->nomem = 1;
  pthread_mutex_unlock(&l->lock);
}

static void log_file(void *ctx, const char *path, int output) { vc_runlog_add(ctx, path, output); }

void vc_runlog_init(vc_runlog *l, const char *root)
{
  memset(l, 0, sizeof *l);
  pthread_mutex_init(&l->lock, NULL);
  char real[PATH_MAX];
  if (realpath(root, real)) snprintf(l->root, sizeof l->root, "%s", strcmp(real, "/") ? real : "");
}

void vc_runlog_start(vc_runlog *l, const char *root)
{
  vc_runlog_init(l, root);
  vc_file_log_set(log_file, l);
}

int vc_runlog_stop(vc_runlog *l, vc_error *err)
{
  vc_file_log_set(NULL, NULL);
  return l->nomem ? vc_error_set(err, VC_ENOMEM, NULL, 0, 0, "out of memory recording the files of a run") : 0;
}

void vc_runlog_free(vc_runlog *l)
{
  for (size_t i = 0; i < l->n; i++) free(l->f[i].path);
  free(l->f);
  pthread_mutex_destroy(&l->lock);
  l->f = NULL;
  l->n = l->cap = 0;
}

/* ---- the rows of a run ------------------------------------------------------------ */

static int by_role_path(const void *a, const void *b)
{
  const vc_runfile *x = *(const vc_runfile *const *)a, *y = *(const vc_runfile *const *)b;
  return x->output != y->output ? x->output - y->output : strcmp(x->path, y->path);
}

int vc_manifest_add_run(vc_manifest *m, const char *set, const char *root, const char *code_digest_now,
                        const char *options, const vc_runfile *const *files, size_t n, vc_error *err)
{
  char hex[65];
  text_digest(options, hex);
  int rc = vc_manifest_add(m, set, "code", "code", code_digest_now, err);
  if (!rc) rc = vc_manifest_add(m, set, "options", options, hex, err);
  const vc_runfile **s = malloc((n ? n : 1) * sizeof *s);
  if (!rc && !s) rc = vc_error_set(err, VC_ENOMEM, NULL, 0, 0, "out of memory");
  if (!rc) {
    memcpy(s, files, n * sizeof *s);
    qsort(s, n, sizeof *s, by_role_path);
  }
  for (size_t i = 0; !rc && i < n; i++) {
    if (i && !by_role_path(&s[i - 1], &s[i])) continue;
    vc_mrow r = {.role = s[i]->output ? "output" : "input", .file = s[i]->path};
    if (!digest_now(root, &r, hex))
      rc = vc_error_set(err, VC_EIO, s[i]->path, 0, 0, "cannot read a file of the run to record its digest");
    else rc = vc_manifest_add(m, set, r.role, r.file, hex, err);
  }
  free(s);
  return rc;
}

int vc_manifest_add_log(vc_manifest *m, const char *set, const char *root, const char *code_digest_now,
                        const char *options, const vc_runlog *l, vc_error *err)
{
  const vc_runfile **p = malloc((l->n ? l->n : 1) * sizeof *p);
  if (!p) return vc_error_set(err, VC_ENOMEM, NULL, 0, 0, "out of memory");
  for (size_t i = 0; i < l->n; i++) p[i] = &l->f[i];
  int rc = vc_manifest_add_run(m, set, root, code_digest_now, options, p, l->n, err);
  free(p);
  return rc;
}
