#!/usr/bin/env bash
# Every test: installs what is missing, builds, then runs the C++ (GoogleTest),
# C ABI, exported-symbol, CLI and Python (pytest) tests through ctest and the
# Swift tests through `swift test`. Exits non-zero on any failure.
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$REPO/scripts/setup.sh"

status=0
log "C++, C ABI, symbols, CLI and Python tests (ctest)"
ctest --test-dir "$BUILD" --output-on-failure || status=1

log "Swift tests (swift test)"
if command -v swift >/dev/null 2>&1; then
  bash "$REPO/swift/test.sh" "$BUILD" || status=1
else
  log "swift is not on PATH: the Swift tests cannot run (install a Swift 5.9+ toolchain)"
  status=1
fi

if ((status == 0)); then log "all test suites passed"; else log "SOME TEST SUITES FAILED"; fi
exit $status
