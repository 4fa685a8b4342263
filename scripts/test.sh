#!/usr/bin/env bash
# Set-up (scripts/setup.sh), then every test: C++ (GoogleTest), Python (pytest on Debian's
# python3) and headless Blender, all through ctest.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${HITMM_BUILD_DIR:-$here/build}
bash "$here/scripts/setup.sh"
cd "$build_dir"
ctest --output-on-failure -j "$(nproc 2>/dev/null || echo 2)"
