#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install what is missing, build (Release), run.
# Until the desktop tool lands this is `catlas inspect` on Example 1's scene.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
catlas_install_missing
catlas_build
exec "$CATLAS_BUILD/app/catlas" inspect "$CATLAS_ROOT/samples/example1/scene.yaml" "$@"
