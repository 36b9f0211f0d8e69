#!/usr/bin/env bash
# Static analysis, sanitizers and fuzzing in one command (CI runs it after
# the tests, from scripts/run_tests.sh):
#   1. cppcheck over cpp/ app/ fuzz/ tests_cpp/: zero findings, suppressions
#      only in scripts/cppcheck_suppressions.txt or inline, each with a why;
#   2. one clang build (Debian's clang) of the core, plug-ins, C++ tests and
#      fuzz targets with AddressSanitizer + UndefinedBehaviorSanitizer,
#      -Werror and libFuzzer coverage, in build-clang/; then ctest there
#      (the C++ tests and the file-reader suite);
#   3. the stress suite (tests_py/test_stress.py: random concurrent loads,
#      jobs, cancels, undo, renders, picks) against that build's Python
#      module, the interpreter running with the sanitizer runtime preloaded;
#   4. each libFuzzer target (fuzz/, one per file reader) for SECONDS,
#      seeded from ../shared/data; a crash, hang or memory blow-up fails the
#      run and leaves the input in build-clang/fuzz-artifacts/.
# Usage: bash scripts/run_checks.sh [SECONDS]   (seconds per fuzz target,
# default $OF_FUZZ_SECONDS or 20; 0 skips fuzzing). OF_CHECKS="cppcheck
# build stress fuzz" picks steps (stress and fuzz need build). Idempotent and incremental:
# the build folder, ccache and the grown fuzz corpora are kept.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
secs=${1:-${OF_FUZZ_SECONDS:-20}}
steps=${OF_CHECKS:-cppcheck build stress fuzz}
build=$root/build-clang
data=$root/../shared/data
jobs=$(nproc)
cd "$root"

has_step() { [[ " $steps " == *" $1 "* ]]; }
stamp() { date +%s; }
t0=$(stamp)

if has_step cppcheck; then
  echo "== cppcheck"
  # Sources include each other as "openflipper/<module>/...": point that at cpp/.
  inc=$(mktemp -d)
  trap 'rm -rf "$inc"' EXIT
  ln -s "$root/cpp" "$inc/openflipper"
  dirs=(cpp fuzz tests_cpp)
  [ -d app ] && dirs+=(app)
  # Per-file results, so unchanged files are not re-analysed; keyed on this
  # script and the .cfg (cppcheck does not notice when its options change).
  key=$(cat "$0" scripts/cppcheck.cfg | md5sum | cut -c1-12)
  mkdir -p "$build"
  find "$build" -maxdepth 1 -name 'cppcheck-*' ! -name "cppcheck-$key" -exec rm -rf {} +
  mkdir -p "$build/cppcheck-$key"
  cppcheck -j "$jobs" --quiet --std=c++20 --language=c++ --library=googletest --library=scripts/cppcheck.cfg \
    --enable=warning,performance,portability,style \
    --inline-suppr --suppressions-list=scripts/cppcheck_suppressions.txt --cppcheck-build-dir="$build/cppcheck-$key" \
    --error-exitcode=1 -I "$inc" --template='{file}:{line}: {severity}: {message} [{id}]' "${dirs[@]}"
  echo "cppcheck: no findings ($(($(stamp) - t0)) s)"
fi

if has_step build; then
  t=$(stamp)
  echo "== clang + ASan + UBSan build in $build"
  # -O1 with line tables and assertions on: reports name file:line, every
  # assert (ours and OpenMesh's headers') is armed for the tests and
  # fuzzers, and full debug info is not built (the longest step of CI).
  # -O0 halves the compile but runs the smoother and file-reader tests
  # over 3x slower, more than it saves.
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" \
    -DOF_BUILD_TESTS=ON -DOF_BUILD_FUZZERS=ON -DOF_BUILD_PYTHON=ON "-DPython_EXECUTABLE=$(command -v python3)" -DOF_BUILD_APP=OFF -DOF_WERROR=ON >/dev/null
  cmake --build "$build" -j "$jobs"
  echo "build: $(($(stamp) - t)) s"
  t=$(stamp)
  echo "== ctest under ASan + UBSan"
  ASAN_OPTIONS=strict_string_checks=1:detect_stack_use_after_return=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir "$build" --output-on-failure -j "$jobs"
  echo "ctest: $(($(stamp) - t)) s"
fi

if has_step stress; then
  t=$(stamp)
  echo "== stress suite under ASan + UBSan"
  [ -d "$build/pkg/openflipper" ] || { echo "no Python module in $build: run the build step" >&2; exit 1; }
  bash scripts/dev_link.sh "$build" >/dev/null
  # The interpreter is not instrumented: the runtime must be loaded first.
  # Leaks are not checked (CPython keeps its objects until exit).
  LD_PRELOAD=$(clang -print-file-name=libclang_rt.asan-x86_64.so) \
  ASAN_OPTIONS=detect_leaks=0:strict_string_checks=1 UBSAN_OPTIONS=print_stacktrace=1 PYTHONPATH="$build/pydev" \
    python3 -m pytest -q -p no:cacheprovider -p no:xdist tests_py/test_stress.py
  echo "stress: $(($(stamp) - t)) s"
fi

if has_step fuzz && [ "$secs" -gt 0 ]; then
  t=$(stamp)
  echo "== fuzzing each reader for $secs s"
  [ -x "$build/fuzz/of_make_seeds" ] || { echo "no fuzz targets in $build: run the build step" >&2; exit 1; }
  # Seeds from the shared data, rebuilt each run (small files and their
  # conversions into every format); the corpora grow across runs.
  seeds=$build/fuzz-seeds
  rm -rf "$seeds"
  mapfile -t files < <({ find "$data/meshes" "$data/malformed" "$data/pointclouds" "$data/volume" -type f -size -64k;
                        find "$data/animation" -type f -name '*.bvh'; } | sort)  # captures: seeds of a few frames
  mkdir -p "$build/fuzz-logs"
  "$build/fuzz/of_make_seeds" "$seeds" 32768 "${files[@]}" >"$build/fuzz-logs/make_seeds.log" 2>&1 || {
    echo "of_make_seeds failed, the end of $build/fuzz-logs/make_seeds.log:" >&2
    tail -n 5 "$build/fuzz-logs/make_seeds.log" >&2
    exit 1
  }
  tail -n 1 "$build/fuzz-logs/make_seeds.log"
  mkdir -p "$seeds/bspline_json" "$seeds/bezier_patches"
  cp "$data"/nurbs/*.json "$seeds/bspline_json/"
  cp "$data"/nurbs/teapot "$data"/nurbs/teacup "$data"/nurbs/teaspoon "$seeds/bezier_patches/"
  mkdir -p "$build/fuzz-artifacts"
  fuzz_one() {
    local name=$1 corpus=$build/fuzz-corpus/$1 dict=()
    [ -f "fuzz/dicts/$name.dict" ] && dict=("-dict=fuzz/dicts/$name.dict")
    # A corpus past 3000 inputs slows every start: begin again from the seeds.
    [ -d "$corpus" ] && [ "$(find "$corpus" -type f | wc -l)" -gt 3000 ] && rm -rf "$corpus"
    mkdir -p "$corpus" "$seeds/$name"
    if "$build/fuzz/fuzz_$name" -max_total_time="$secs" -max_len=32768 -timeout=10 -rss_limit_mb=2048 \
         "${dict[@]}" -artifact_prefix="$build/fuzz-artifacts/$name-" "$corpus" "$seeds/$name" \
         >"$build/fuzz-logs/$name.log" 2>&1; then
      echo "fuzz_$name: $(grep -o 'Done [0-9]* runs' "$build/fuzz-logs/$name.log" | tail -n 1), no crash"
    else
      echo "fuzz_$name: FAILED, log $build/fuzz-logs/$name.log:" >&2
      grep -E 'ERROR|runtime error|SUMMARY|Test unit written' "$build/fuzz-logs/$name.log" | head -n 8 >&2
      echo "reproduce: $build/fuzz/fuzz_$name <the input named above>" >&2
      return 1
    fi
  }
  failed=0
  pids=()
  for name in obj off ply stl om xyz pts mesh msh vtk ovm ovmb hedra inp bspline_json bezier_patches bvh; do
    fuzz_one "$name" &
    pids+=($!)
    if [ ${#pids[@]} -ge "$jobs" ]; then
      wait "${pids[0]}" || failed=1
      pids=("${pids[@]:1}")
    fi
  done
  for p in "${pids[@]}"; do wait "$p" || failed=1; done
  echo "fuzzing: $(($(stamp) - t)) s"
  [ "$failed" -eq 0 ] || { echo "a fuzz target found a crash: add the input to tests_cpp/fuzz_regressions/ and fix the reader" >&2; exit 1; }
fi
echo "checks passed in $(($(stamp) - t0)) s"
