#!/usr/bin/env bash
# The sanitizer part of the test command (scripts/test.sh runs it):
#  1. an ASan + UBSan build (clang, -fno-sanitize-recover=all) of the library,
#     the C++ and C tests, the bad-input corpus check and the fuzzers
#     (tests/fuzz/CMakeLists.txt), in build-asan; it runs the C tests, the C++
#     tests (without the slowest, see ASAN_GTEST_FILTER), the corpus check,
#     the thread test, and each fuzzer over its generated seed corpus followed
#     by a short fuzzing run with a fixed seed;
#  2. a TSan build of the library and the thread test, in build-tsan, which
#     runs the thread test.
# `scripts/sanitize.sh --fuzz` builds and runs the fuzzers only (the long run:
# PAMESH_FUZZ_SECONDS=600 scripts/sanitize.sh --fuzz; see tests/fuzz/README.md).
# Environment: PAMESH_FUZZ_SECONDS (fuzzing time per fuzzer after its corpus,
# default 20), PAMESH_CLANG / PAMESH_CLANGXX (default: clang / clang++ on
# PATH, e.g. the Swift toolchain's), PAMESH_ASAN_BUILD_DIR,
# PAMESH_TSAN_BUILD_DIR. Exits non-zero on any failure or sanitizer report.
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ASAN_DIR="${PAMESH_ASAN_BUILD_DIR:-$REPO/build-asan}"
TSAN_DIR="${PAMESH_TSAN_BUILD_DIR:-$REPO/build-tsan}"
FUZZ_SECONDS="${PAMESH_FUZZ_SECONDS:-20}"
CC_BIN="${PAMESH_CLANG:-clang}"
CXX_BIN="${PAMESH_CLANGXX:-clang++}"
JOBS="$(nproc 2>/dev/null || echo 2)"
FUZZ_ONLY=0
if [[ "${1:-}" == --fuzz ]]; then FUZZ_ONLY=1; fi

log() { printf '\033[1m[pamesh sanitize]\033[0m %s\n' "$*"; }
now() { date +%s; }
T0=$(now)

# The C++ tests on the real meshes of ../shared/data (suites *SharedData*:
# whole conversions, refits, rigs and simplifications of 10^4-10^5-triangle
# models, the slowest of the suite) run in the normal build only; the other
# tests (about 150, 2-3 minutes under ASan on 2 cores) run here.
ASAN_GTEST_FILTER="${PAMESH_ASAN_GTEST_FILTER:--*SharedData*}"

# clang with libFuzzer and the sanitizer runtimes is required.
probe="$(mktemp -d)"
trap 'rm -rf "$probe"' EXIT
printf 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }\n' >"$probe/p.cpp"
if ! command -v "$CXX_BIN" >/dev/null 2>&1 ||
  ! "$CXX_BIN" -fsanitize=fuzzer,address,undefined "$probe/p.cpp" -o "$probe/p" >/dev/null 2>&1; then
  log "no clang++ with -fsanitize=fuzzer,address,undefined ($CXX_BIN): install clang (the Swift toolchain's works)"
  exit 1
fi
LINKER=()
if "$CXX_BIN" -fuse-ld=lld -fsanitize=fuzzer "$probe/p.cpp" -o "$probe/p" >/dev/null 2>&1; then
  LINKER=(-DCMAKE_EXE_LINKER_FLAGS=-fuse-ld=lld -DCMAKE_SHARED_LINKER_FLAGS=-fuse-ld=lld)
fi

configure() { # dir sanitizer
  # -O1: sanitizer builds run faster than -O0 and compile faster than -O2.
  cmake -S "$REPO/tests/fuzz" -B "$1" -G Ninja -DPAMESH_SANITIZE="$2" \
    -DCMAKE_C_COMPILER="$CC_BIN" -DCMAKE_CXX_COMPILER="$CXX_BIN" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_C_FLAGS_RELEASE="-O1 -DNDEBUG" -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" \
    -DPAMESH_BUILD_PYTHON=OFF -DPAMESH_BUILD_BENCH=OFF "${LINKER[@]}" >"$1.cmake.log" 2>&1 || {
    cat "$1.cmake.log"
    exit 1
  }
}

status=0
# Not strict_string_checks: it makes every strtod/strtol scan the whole
# rest of its buffer, so parsing a text file in place costs O(n^2) under it
# (the C suite took 243 s instead of 45 s, nearly all in reading back files).
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"

# ---- ASan + UBSan ------------------------------------------------------------
log "ASan + UBSan build in $ASAN_DIR ($JOBS jobs)"
configure "$ASAN_DIR" address
if ((FUZZ_ONLY)); then
  ninja -C "$ASAN_DIR" -j "$JOBS" fuzzers
else
  ninja -C "$ASAN_DIR" -j "$JOBS" pamesh_cpp_tests pamesh_c_tests pamesh_bad_input pamesh_thread_test fuzzers
fi
T1=$(now)

if ((!FUZZ_ONLY)); then
  log "ASan + UBSan: C tests, C++ tests (filter $ASAN_GTEST_FILTER), bad-input corpus, threads"
  GTEST_FILTER="$ASAN_GTEST_FILTER" ctest --test-dir "$ASAN_DIR" --output-on-failure \
    -R '^(cpp|c_abi|bad_input|threads)$' || status=1
fi
T2=$(now)

log "ASan + UBSan: the fuzzers on their seed corpora, then ${FUZZ_SECONDS} s of fuzzing each (seed 1)"
corpus="$ASAN_DIR/fuzz_corpus"
rm -rf "$corpus" "$ASAN_DIR/fuzz_work"
python3 "$REPO/tests/fuzz/make_corpus.py" "$corpus"
declare -A seeds=([fuzz_obj]=obj [fuzz_ply]=ply [fuzz_off]=off [fuzz_polygons]=polygons [fuzz_ops]=ops)
for f in fuzz_obj fuzz_ply fuzz_off fuzz_polygons fuzz_ops; do
  work="$ASAN_DIR/fuzz_work/$f"
  mkdir -p "$work"
  if ! "$ASAN_DIR/$f" -seed=1 -max_total_time="$FUZZ_SECONDS" -rss_limit_mb=2048 -timeout=60 \
    -print_final_stats=1 -artifact_prefix="$ASAN_DIR/fuzz_work/$f-" "$work" "$corpus/${seeds[$f]}" \
    >"$work.log" 2>&1; then
    tail -n 60 "$work.log"
    log "$f FAILED (input saved as $ASAN_DIR/fuzz_work/$f-*)"
    status=1
  else
    log "$f: $(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' "$work.log" | grep -o '[0-9]*$') executions, no failure"
  fi
done
T3=$(now)

if ((FUZZ_ONLY)); then
  log "fuzzers: $((T3 - T2)) s"
  exit $status
fi

# ---- TSan --------------------------------------------------------------------
log "TSan build in $TSAN_DIR: the library and the thread test"
configure "$TSAN_DIR" thread
ninja -C "$TSAN_DIR" -j "$JOBS" pamesh_thread_test
T4=$(now)
"$TSAN_DIR/pamesh_thread_test" 4 || status=1
T5=$(now)

log "times: ASan build $((T1 - T0)) s, ASan tests $((T2 - T1)) s, fuzzers $((T3 - T2)) s," \
  "TSan build $((T4 - T3)) s, TSan test $((T5 - T4)) s; total $((T5 - T0)) s"
if ((status == 0)); then log "sanitizer builds clean"; else log "SANITIZER RUNS FAILED"; fi
exit $status
