/* cache.h — manifests of result sets, for `--cached` runs and `report --check` (src/cli only).
 *
 * A manifest is a CSV file (set,role,file,sha256) that records, per result
 * set (the verification studies, each validation test, the validation
 * summaries, the report), the SHA-256 of what produced it:
 *   role code     file "code": the digest of the rows of set "code", which
 *                 list the build (compiler, flags, library versions: file
 *                 "(build)") and every file of the counted code trees;
 *   role options  file: the run options that change results ("quick 0");
 *   role input    every file the run read, as the file log saw it;
 *   role output   every file the run wrote.
 * Paths are relative to the tree root (absolute outside it). A set is
 * current when every row matches what is there now.
 *
 * Counted code trees: src/, include/ and credibility/ranges.yaml (compiled
 * in), without src/report/ for the studies (the report's rendering cannot
 * change them; the report's own set counts it).
 */
#ifndef VENTCRED_CLI_CACHE_H
#define VENTCRED_CLI_CACHE_H

#include <pthread.h>
#include <stddef.h>
#include <stdio.h>

#include "ventcred/status.h"

#define VC_MANIFEST_FILE "manifest.csv"

typedef struct vc_mrow {
  char *set, *role, *file;
  char sha[65];
} vc_mrow;

typedef struct vc_manifest {
  size_t n, cap;
  vc_mrow *row;
} vc_manifest;

/* Reads the manifest at path into *m (empty when there is none; m starts
 * zeroed). The file is claimed as this command's own (ventcred/files.h), so
 * that reading it makes it no input and it may be rewritten. */
int vc_manifest_read(vc_manifest *m, const char *path, vc_error *err);
/* Writes m to path (atomically). */
int vc_manifest_write(const vc_manifest *m, const char *path, vc_error *err);
void vc_manifest_free(vc_manifest *m);
int vc_manifest_add(vc_manifest *m, const char *set, const char *role, const char *file, const char *sha,
                    vc_error *err);
/* Copies the rows of set from old into m. */
int vc_manifest_copy(vc_manifest *m, const vc_manifest *old, const char *set, vc_error *err);
/* 1 when old has rows for set. */
int vc_manifest_has(const vc_manifest *old, const char *set);
/* Removes the files old records as outputs of set that lie inside the
 * directory out (files a run of set no longer writes must not stay beside
 * its new ones); returns how many it removed. */
size_t vc_manifest_remove_outputs(const vc_manifest *old, const char *set, const char *root, const char *out);
/* Adds the rows of set "code" (the build, then the counted trees under root
 * sorted by path; src/report/ only when report) to m and their digest to
 * digest. */
int vc_manifest_code(vc_manifest *m, const char *root, int report, char digest[65], vc_error *err);
/* The rows of set in old that do not match now, one line each on fp
 * ("  SET: FILE changed", or missing, or the code or options changed);
 * a set without rows is one ("no record"). code_digest: of the code now;
 * options: the options text of this run (NULL: not compared). */
size_t vc_manifest_stale(const vc_manifest *old, const char *set, const char *root, const char *code_digest,
                         const char *options, FILE *fp);
/* The code files that differ between the rows of set "code" of old and
 * now, one line each on fp ("  code: FILE changed", new or removed). */
size_t vc_manifest_code_diff(const vc_manifest *old, const vc_manifest *now, FILE *fp);

/* The files a run read and wrote, as the file log (ventcred/files.h) saw
 * them, in order, with the thread that opened each. */
typedef struct vc_runfile {
  char *path; /* relative to the root given to vc_runlog_start */
  int output;
  pthread_t thread;
} vc_runfile;

typedef struct vc_runlog {
  pthread_mutex_t lock;
  char root[4096];
  size_t n, cap;
  vc_runfile *f;
  int nomem;
} vc_runlog;

/* Prepares l (zeroed here) for paths under root. */
void vc_runlog_init(vc_runlog *l, const char *root);
/* vc_runlog_init, then installs l as the file log. */
void vc_runlog_start(vc_runlog *l, const char *root);
/* Appends path (made relative to the root) as the file log does. */
void vc_runlog_add(vc_runlog *l, const char *path, int output);
/* Removes the file log; VC_ENOMEM when an entry was lost. */
int vc_runlog_stop(vc_runlog *l, vc_error *err);
void vc_runlog_free(vc_runlog *l);

/* Adds the rows of a set run now to m: the code digest, the options, and
 * each file of files[n] (inputs, then outputs, each sorted by path and
 * once) with its SHA-256 now. */
int vc_manifest_add_run(vc_manifest *m, const char *set, const char *root, const char *code_digest,
                        const char *options, const vc_runfile *const *files, size_t n, vc_error *err);
/* The same for every file of l. */
int vc_manifest_add_log(vc_manifest *m, const char *set, const char *root, const char *code_digest,
                        const char *options, const vc_runlog *l, vc_error *err);

/* Marks the file at path as written by this process (if it exists), so that
 * reading it back records no input and rewriting it is allowed. */
void vc_claim(const char *path);
/* root/file, or file when it is absolute, into buf. */
void vc_root_path(const char *root, const char *file, char *buf, size_t size);

#endif
