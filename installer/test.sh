#!/usr/bin/env bash
# The test job on a fresh Debian 12 machine: install what is missing, build (Release), run every test.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
catlas_install_missing
catlas_build
cd "$CATLAS_BUILD"
ctest --output-on-failure -j "$(nproc 2>/dev/null || echo 2)"
# A short fuzz run of every loader (tests/fuzz/run.sh; the long runs are on demand, docs/RELIABILITY.md).
# CATLAS_FUZZ_SECONDS=0 skips it.
if [ "${CATLAS_FUZZ_SECONDS:-10}" -gt 0 ]; then
  bash "$CATLAS_ROOT/tests/fuzz/run.sh" "${CATLAS_FUZZ_SECONDS:-10}"
fi
