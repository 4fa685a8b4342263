#!/usr/bin/env bash
# Set-up (scripts/setup.sh), then every test: C++ (GoogleTest), Python (pytest on Debian's
# python3) and headless Blender, all through ctest.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${HITMM_BUILD_DIR:-$here/build}
bash "$here/scripts/setup.sh"
cd "$build_dir"
# ctest runs two test processes at once on two cores: passive OpenMP waiting keeps their thread
# pools from spinning against each other (measured 4x faster for a CLI test under such load).
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-PASSIVE}
ctest --output-on-failure -j "$(nproc 2>/dev/null || echo 2)"
