#!/bin/sh
# scripts/deps.sh — make sure the Debian packages ventcred needs are installed.
#
#   scripts/deps.sh [build|test|report]     (default: build)
#
# Checks each package with dpkg-query. When all are installed it does nothing
# (a fast no-op). When some are missing: as root it runs "apt-get update" once
# and "apt-get install -y --no-install-recommends" on the missing ones; as any
# other user it prints the one command to run and exits 1.
#
# The package lists live here and only here. --no-install-recommends is enough:
# the SUNDIALS headers (/usr/include/cvode, ...) and the libsundials_*.so
# development links are in libsundials-dev itself; its heavy MPI/PETSc/hypre
# dependencies are hard Depends, so they come either way.
set -eu

# build: compile the library and the binary. gcc only Recommends libc6-dev,
# so it is named explicitly (with --no-install-recommends there would be no
# <stdio.h> on a minimal image otherwise). src/report uses nettle (SHA-256)
# and cmark-gfm with its extensions (Markdown to HTML), and PLplot for the
# report's figures (libplplot-dev; its svg driver is in libplplot17): the
# library links it, so it is a build package, not only a report one.
PKGS_BUILD="gcc libc6-dev make libsundials-dev libgsl-dev libyaml-dev
  nettle-dev libcmark-gfm-dev libcmark-gfm-extensions-dev libplplot-dev"
# test: unit tests (cmocka), valgrind, the clang warning check, libFuzzer, the
# optional MPI build of `ventcred uq` (OpenMPI; libsundials-dev pulls it in already)
# and headless Chromium for tests/check-html.sh. Chromium is the heavy one: on a
# Debian 12 image with GTK already present, 17 packages, 115 MB to download and
# 374 MB installed (apt-get, December 2026; without GTK more).
PKGS_TEST="libcmocka-dev valgrind clang-14 libclang-rt-14-dev libopenmpi-dev openmpi-bin chromium"
# report: what "make report" needs beyond build (the figures' PLplot is in build):
# clang's libFuzzer for the fuzz corpus replay (make fuzz-replay) when the code has
# changed since its committed record.
PKGS_REPORT="clang-14 libclang-rt-14-dev"

mode=${1:-build}
case $mode in
  build)  pkgs=$PKGS_BUILD ;;
  test)   pkgs="$PKGS_BUILD $PKGS_TEST" ;;
  report) pkgs="$PKGS_BUILD $PKGS_REPORT" ;;
  -h|--help)
    echo "usage: $0 [build|test|report]"
    exit 0 ;;
  *)
    echo "usage: $0 [build|test|report]" >&2
    exit 2 ;;
esac

if ! command -v dpkg-query >/dev/null 2>&1; then
  echo "deps.sh: not a Debian system (no dpkg-query); make sure these are installed: $pkgs" >&2
  exit 0
fi

# One dpkg-query for all packages: a line "<name> install ok installed" per installed one
# (unknown names only print to stderr).
# shellcheck disable=SC2086 # word splitting of the package list is intended
status=$(dpkg-query -W -f='${Package} ${Status}\n' $pkgs 2>/dev/null || true)
nl='
'
missing=
for p in $pkgs; do
  case "$nl$status$nl" in
    *"$nl$p install ok installed$nl"*) ;;
    *) missing="$missing $p" ;;
  esac
done
[ -z "$missing" ] && exit 0
missing=${missing# }

if [ "$(id -u)" -ne 0 ]; then
  echo "deps.sh: missing Debian packages for '$mode'; install them with:" >&2
  echo "sudo apt-get install --no-install-recommends $missing"
  exit 1
fi

echo "deps.sh: installing $missing"
export DEBIAN_FRONTEND=noninteractive
apt-get update
# shellcheck disable=SC2086 # word splitting of the package list is intended
apt-get install -y --no-install-recommends $missing
