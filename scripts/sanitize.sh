#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer and libFuzzer, in a build tree of their own:
# builds the reader-layer C++ tests (core, motion, text) and the fuzz targets with clang, runs the
# tests, then each fuzz target for a bounded time on the seed corpus made from the repository's
# files. Any sanitizer report, crash, or exception other than hitmm::Error fails the run.
#   bash scripts/sanitize.sh [--seconds N] [--build DIR]     (default: 60 s per target, build-sanitize)
# The test suite runs it with --seconds 15 (ctest: sanitizers). Findings land in DIR/findings/.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=60
build=$here/build-sanitize
while [ $# -gt 0 ]; do
  case $1 in
    --seconds) seconds=$2; shift 2 ;;
    --build) build=$2; shift 2 ;;
    *) echo "sanitize.sh: unknown option $1 (allowed: --seconds N, --build DIR)" >&2; exit 2 ;;
  esac
done
build=$(realpath -m "$build")
command -v clang++ >/dev/null || { echo "sanitize.sh: clang++ is missing (scripts/setup.sh installs clang)" >&2; exit 2; }

mkdir -p "$build"
free_mb() { df -Pm "$build" 2>/dev/null | awk 'NR==2 {print $4}' || true; }
echo "== sanitizer tree $build ($(free_mb) MB free on its disk)"
# Release at -O2; CMakeLists adds line tables (not full -g) under HITMM_SANITIZE.
cmake -S "$here" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" \
  -DHITMM_SANITIZE=ON -DHITMM_BUILD_PYTHON=OFF > "$build.configure.log" 2>&1 || { cat "$build.configure.log"; exit 1; }
jobs=$(nproc 2>/dev/null || echo 2)
cmake --build "$build" -j "$jobs" --target hitmm_motion_tests hitmm_text_tests fuzz_all \
  || { echo "sanitize.sh: the build failed; $(free_mb) MB free on the disk of $build" >&2; exit 1; }
echo "== built: $(du -sm "$build" | cut -f1) MB in $build"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:alloc_dealloc_mismatch=0:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export HITMM_NUM_THREADS=1
for t in hitmm_motion_tests hitmm_text_tests; do
  echo "== $t under ASan + UBSan"
  "$build/tests/$t" --gtest_brief=1
done

corpus=$build/corpus
findings=$build/findings
rm -rf "$corpus"
mkdir -p "$corpus"/{bvh,interaction_json,manifest,npy,vocabulary} "$findings"
cp "$here"/data/cmu/*.bvh "$corpus/bvh/"
cp "$here/models/default/manifest.json" "$corpus/manifest/"
for t in bvh interaction_json manifest npy vocabulary; do  # inputs that once found a problem
  [ -d "$here/fuzz/corpus/$t" ] && cp "$here/fuzz/corpus/$t"/* "$corpus/$t/"
done
find "$here/tests" "$here/examples" "$here/docs" -name '*.json' -size -2M -exec grep -l '"hitmm.interaction"' {} + 2>/dev/null \
  | head -20 | while read -r f; do cp "$f" "$corpus/interaction_json/"; done
printf '{"format":"hitmm.interaction","version":1,"fps":30,"persons":[]}' > "$corpus/interaction_json/empty.json"
/usr/bin/python3 - "$corpus" "$here" <<'PY'
import json, os, struct, sys
corpus, root = sys.argv[1], sys.argv[2]
header = "{'descr': '<f4', 'fortran_order': False, 'shape': (2, 3), }"
header += " " * (63 - len(header) % 64) + "\n"
with open(os.path.join(corpus, "npy", "small.npy"), "wb") as f:
    f.write(b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode() + struct.pack("<6f", *range(6)))
with open(os.path.join(corpus, "vocabulary", "small.json"), "w") as f:
    json.dump({"format": "hitmm.text_vocabulary", "version": 1, "special_tokens": ["[PAD]", "[UNK]", "[CLS]"],
               "words": ["two", "people", "shake", "hands"], "counts": [9, 9, 3, 3]}, f)
PY
status=0
for t in bvh interaction_json manifest npy vocabulary; do
  echo "== fuzz_$t for $seconds s"
  if ! (cd "$findings" && "$build/fuzz/fuzz_$t" -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=4096 \
        -print_final_stats=1 "$corpus/$t" > "$findings/fuzz_$t.log" 2>&1); then
    echo "fuzz_$t FOUND a problem: $findings/fuzz_$t.log"; tail -40 "$findings/fuzz_$t.log"; status=1
  else
    grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$findings/fuzz_$t.log" | tr '\n' ' '; echo
  fi
done
exit $status
