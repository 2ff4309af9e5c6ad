#!/usr/bin/env bash
# The test job on a fresh Debian 12 machine: install what is missing, build (Release), run every test.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
catlas_install_missing
catlas_build
cd "$CATLAS_BUILD"
ctest --output-on-failure -j "$(nproc 2>/dev/null || echo 2)"
# A short fuzz run of every loader (tests/fuzz/run.sh; the long runs are on demand, docs/RELIABILITY.md).
# It reports what it finds (input under build-fuzz/findings/) but does not fail the job: a random search
# finding something new is work to triage, not a flaky gate; the inputs found so far are replayed by
# ctest above (fuzz_regressions_*), and those do fail it. CATLAS_FUZZ_SECONDS=0 skips the run.
if [ "${CATLAS_FUZZ_SECONDS:-10}" -gt 0 ]; then
  bash "$CATLAS_ROOT/tests/fuzz/run.sh" "${CATLAS_FUZZ_SECONDS:-10}" ||
    echo "[catlas] the short fuzz run found something: see build-fuzz/findings/ and docs/RELIABILITY.md"
fi
