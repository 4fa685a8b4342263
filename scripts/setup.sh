#!/usr/bin/env bash
# hitmm set-up for a fresh Debian 12 machine: installs the Debian packages the project needs,
# then configures and builds Release into build/. Idempotent: a second run skips what is done.
#   bash scripts/setup.sh            # as root, or as a user with sudo
# Environment: HITMM_BUILD_DIR (default build), HITMM_SKIP_APT=1 to skip the package step.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${HITMM_BUILD_DIR:-$here/build}

fail() { echo "hitmm setup: $*" >&2; exit 1; }
step() { echo "hitmm setup: $*"; }

packages=(
  build-essential cmake pkg-config
  libtorch-dev libopenblas0-openmp libgloo-dev
  pybind11-dev python3-dev python3-numpy python3-pytest
  nlohmann-json3-dev libgtest-dev libgmock-dev libcli11-dev
  wordnet-base  # the lexical front end reads its database (/usr/share/wordnet)
  blender
  xvfb xauth  # the Blender GUI tests (tests/blender/run_gui_tests.py) run Blender's window under xvfb-run
  clang libclang-rt-14-dev  # scripts/sanitize.sh: ASan/UBSan and libFuzzer (fuzz/)
)

as_root() {
  if [ "$(id -u)" = 0 ]; then "$@";
  elif command -v sudo >/dev/null; then sudo "$@";
  else fail "need root (or sudo) to run: $*"; fi
}

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ "${HITMM_SKIP_APT:-0}" != 1 ] && [ ${#missing[@]} -gt 0 ]; then
  step "installing Debian packages: ${missing[*]}"
  as_root apt-get update -q || fail "apt-get update failed: check the network and /etc/apt/sources.list"
  DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -q --no-install-recommends "${missing[@]}" \
    || fail "apt-get install failed for: ${missing[*]}"
else
  step "Debian packages: all present"
fi

# libtorch links libblas.so.3 through Debian's alternatives: make sure it is OpenBLAS (4 vs 45
# GFLOP/s on a 1024 matmul measured here), not the reference BLAS.
blas_alt=/usr/lib/x86_64-linux-gnu/openblas-openmp/libblas.so.3
if [ -e "$blas_alt" ] && command -v update-alternatives >/dev/null; then
  current=$(readlink -f /etc/alternatives/libblas.so.3-x86_64-linux-gnu 2>/dev/null || true)
  if [ "$current" != "$(readlink -f "$blas_alt")" ]; then
    step "selecting OpenBLAS (OpenMP) as libblas.so.3"
    as_root update-alternatives --set libblas.so.3-x86_64-linux-gnu "$blas_alt" \
      || fail "could not select OpenBLAS with update-alternatives"
  fi
fi

python=/usr/bin/python3
[ -x "$python" ] || fail "Debian's /usr/bin/python3 is missing (package python3)"
"$python" -c "import numpy" 2>/dev/null || fail "$python cannot import numpy (package python3-numpy)"

if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  step "configuring Release build in $build_dir"
  cmake -S "$here" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DPython_EXECUTABLE="$python" \
    || fail "cmake configure failed (see the messages above)"
fi
step "building (incremental)"
jobs=$(nproc 2>/dev/null || echo 2)
cmake --build "$build_dir" -j "$jobs" || fail "build failed (see the compiler messages above)"
step "done: $build_dir/hitmm"
