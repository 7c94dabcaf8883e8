#!/usr/bin/env bash
# Every test: installs what is missing, builds, then runs the C++ (GoogleTest),
# C ABI, exported-symbol, CLI and Python (pytest) tests through ctest and the
# Swift tests through `swift test`, and the sanitizer builds (ASan + UBSan with
# the fuzzers, TSan) through scripts/sanitize.sh. Exits non-zero on any failure.
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$REPO/scripts/setup.sh"

status=0
log "C++, C ABI, symbols, CLI and Python tests (ctest)"
ctest --test-dir "$BUILD" --output-on-failure || status=1

# ASan + UBSan (C and C++ suites, bad-input corpus, fuzzers) and TSan
# (threads) builds; PAMESH_SKIP_SANITIZERS=1 skips them locally.
if [[ "${PAMESH_SKIP_SANITIZERS:-0}" == 1 ]]; then
  log "sanitizer builds skipped (PAMESH_SKIP_SANITIZERS=1)"
else
  log "sanitizer builds (scripts/sanitize.sh)"
  bash "$REPO/scripts/sanitize.sh" || status=1
fi

log "Swift tests (swift test)"
if command -v swift >/dev/null 2>&1; then
  bash "$REPO/swift/test.sh" "$BUILD" || status=1
else
  log "swift is not on PATH: the Swift tests cannot run (install a Swift 6.0+ toolchain)"
  status=1
fi

if ((status == 0)); then log "all test suites passed"; else log "SOME TEST SUITES FAILED"; fi
exit $status
