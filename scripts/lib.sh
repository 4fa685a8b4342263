# Shared by scripts/generate.sh and scripts/edit.sh (sourced, not run).
# shellcheck shell=bash
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${HITMM_BUILD_DIR:-$here/build}
# shellcheck disable=SC2034  # used by the scripts that source this
hitmm="$build_dir/hitmm"
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-PASSIVE}   # 1 s instead of 9 s for hitmm on a busy CPU

fail() { echo "hitmm: $*" >&2; exit 1; }

setup() {
  if [ "${HITMM_SKIP_SETUP:-0}" = 1 ]; then echo "hitmm: set-up skipped (HITMM_SKIP_SETUP=1)"
  else bash "$here/scripts/setup.sh"; fi
  command -v blender >/dev/null || fail "blender is not installed (scripts/setup.sh installs it)"
}

# blender_scene JSON BLEND PNG [more scripts/blender_scene.py options]: the .blend with both
# characters animated and the filmstrip preview, in headless Blender (its log is kept on failure).
blender_scene() {
  local json=$1 blend=$2 png=$3 log
  shift 3
  log=$(mktemp)
  echo "hitmm: building ${blend##*/} and ${png##*/} in headless Blender"
  if ! PYTHONPATH="$build_dir/python${PYTHONPATH:+:$PYTHONPATH}" blender -b --factory-startup \
      --python-exit-code 1 --python "$here/scripts/blender_scene.py" -- \
      --interaction "$json" --blend "$blend" --preview "$png" "$@" >"$log" 2>&1; then
    mv "$log" "${blend%.blend}_blender.log"
    grep -v '^Fra:' "${blend%.blend}_blender.log" | tail -n 25 >&2
    fail "Blender failed (full log: ${blend%.blend}_blender.log)"
  fi
  rm -f "$log"
}
