#!/usr/bin/env bash
# Builds the Debian package (CPack, DEB) of Contact Atlas and installs it: installs the build packages
# that are missing (common.sh), configures a packaging build without tests or benchmarks (they are
# not packaged), runs `cmake --build --target package`, then installs the .deb with apt-get (which
# pulls in its runtime dependencies). installer/README.md describes the package.
#   installer/package.sh            build and install
#   installer/package.sh --no-install   build only (the .deb path is printed)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
PKG_BUILD="${CATLAS_PACKAGE_BUILD:-$CATLAS_ROOT/build-package}"
catlas_install_missing
cmake -S "$CATLAS_ROOT" -B "$PKG_BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCATLAS_BUILD_TESTS=OFF -DCATLAS_BUILD_BENCH=OFF
cmake --build "$PKG_BUILD" -j "$(nproc 2>/dev/null || echo 2)" --target package
DEB="$(ls -t "$PKG_BUILD"/contact-atlas_*.deb | head -n 1)"
echo "[catlas] package: $DEB ($(du -h "$DEB" | cut -f1))"
if [ "${1:-}" = "--no-install" ]; then exit 0; fi
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "$DEB"
echo "[catlas] installed: $(command -v catlas) $(command -v contact-atlas)"
