#!/usr/bin/env bash
# Shared by run.sh and test.sh: install the Debian packages Contact Atlas needs (only those missing),
# then configure and build in Release. Sourced, not executed.
set -euo pipefail

CATLAS_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
CATLAS_BUILD="${CATLAS_BUILD:-$CATLAS_ROOT/build}"

# One package per line; docs/DEPENDENCIES.md says why each is here.
CATLAS_PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libfcl-dev libassimp-dev libmuparser-dev libyaml-cpp-dev nlohmann-json3-dev
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev libqt6svg6-dev libgl-dev libquazip1-qt6-dev
  graphviz libgraphviz-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth
  clang libclang-rt-14-dev
)

catlas_install_missing() {
  local missing=()
  for p in "${CATLAS_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    echo "[catlas] all ${#CATLAS_PACKAGES[@]} packages present"
    return 0
  fi
  echo "[catlas] installing: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

catlas_build() {
  local jobs
  jobs="$(nproc 2>/dev/null || echo 2)"
  cmake -S "$CATLAS_ROOT" -B "$CATLAS_BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release
  cmake --build "$CATLAS_BUILD" -j "$jobs"
}
