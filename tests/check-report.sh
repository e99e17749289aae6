#!/bin/sh
# tests/check-report.sh — the committed reports/ are current: `ventcred report --check` finds
# the code and every file that the manifests of reports/verification, reports/results and
# reports/ record unchanged, or names what changed. Counted: src/, include/,
# credibility/ranges.yaml and the build (compiler, flags, library versions) for the studies,
# src/report/ as well for the report, and every file each run read and wrote (for the report
# that includes tests/: its coverage and fuzz-replay records are judged against the digest of
# src, include and tests); nothing else (README.md, man/, scripts/ do not count).
#
# Then, on a copy of the tree: a changed README.md keeps it current, a changed comparator
# does not, and the message names the comparator.
set -u
cd "$(dirname "$0")/.." || exit 2
bin=build/ventcred
check() { # root
  "$bin" report --check --root "$1" --out-dir "$1/reports" --verification "$1/reports/verification" \
    --validation "$1/reports/results"
}
if ! check .; then
  echo "FAIL: reports/ no longer matches the code and inputs it records: run make report (and commit reports/)"
  exit 1
fi
tmp=$(mktemp -d) || exit 2
trap 'rm -rf "$tmp"' EXIT
cp -R Makefile src include tests validation comparators credibility reports README.md "$tmp/" || exit 2
echo "one more line" >>"$tmp/README.md"
check "$tmp" >"$tmp/out1" || { cat "$tmp/out1"; echo "FAIL: a change of README.md made reports/ stale"; exit 1; }
comparator=$(cd "$tmp" && ls comparators/*/*.csv | head -1)
echo "" >>"$tmp/$comparator"
if check "$tmp" >"$tmp/out2"; then
  cat "$tmp/out2"; echo "FAIL: a changed comparator ($comparator) left reports/ current"; exit 1
fi
grep -q "input $comparator changed" "$tmp/out2" || { cat "$tmp/out2"; echo "FAIL: the message does not name $comparator"; exit 1; }
grep -q 'run `make report`' "$tmp/out2" || { cat "$tmp/out2"; echo "FAIL: the message does not say to run make report"; exit 1; }
echo "== reports/ current; README.md does not count, $comparator does"
