#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install what is missing, build (Release), run.
# With a display ($DISPLAY or $WAYLAND_DISPLAY) it starts the desktop tool, contact-atlas, on Example 1
# (extra arguments go to it, e.g. --generate); without one it runs the CLI's `catlas inspect` on
# Example 1's scene.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
catlas_install_missing
catlas_build
EXAMPLE1="$CATLAS_ROOT/samples/example1/scene.yaml"
GUI="$CATLAS_BUILD/ui/contact-atlas"
if { [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; } && [ -x "$GUI" ]; then
  exec "$GUI" "$EXAMPLE1" "$@"
fi
exec "$CATLAS_BUILD/app/catlas" inspect "$EXAMPLE1" "$@"
