#!/usr/bin/env bash
# Runs the Swift package's tests against a CMake build of libpamesh.
#
#   swift/test.sh [BUILD_DIR]
#
# BUILD_DIR is the CMake build folder (absolute, or relative to the current
# directory); it defaults to build/ at the repository root. The library must
# be built there already (target `pamesh`). Extra arguments after BUILD_DIR go
# to `swift test` (e.g. --filter JournalTests). Set SWIFT to choose the swift
# executable. Exits with swift test's status.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/.." && pwd)"
build_arg="${1:-$repo/build}"
if [ $# -gt 0 ]; then shift; fi

if [ ! -d "$build_arg" ]; then
  echo "test.sh: build folder '$build_arg' does not exist; configure and build pamesh there first" >&2
  exit 2
fi
build="$(cd "$build_arg" && pwd)"
lib="$build/lib"
pc="$build/pkgconfig"
if ! ls "$lib"/libpamesh.* >/dev/null 2>&1; then
  echo "test.sh: no libpamesh in $lib; run: ninja -C '$build' pamesh" >&2
  exit 2
fi
if [ ! -f "$pc/pamesh.pc" ]; then
  echo "test.sh: $pc/pamesh.pc is missing; re-run cmake for '$build'" >&2
  exit 2
fi

swift="${SWIFT:-swift}"
if ! command -v "$swift" >/dev/null 2>&1; then
  echo "test.sh: '$swift' not found; put the Swift toolchain on PATH or set SWIFT" >&2
  exit 2
fi

# CPAMesh takes -I and -L from the build tree's pamesh.pc. SwiftPM drops
# pkg-config's -Wl,-rpath (it warns "prohibited flag(s)"), so the run-time
# search path for the test bundle is passed here.
export PKG_CONFIG_PATH="$pc${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}"
cd "$here"
exec "$swift" test -Xlinker -rpath -Xlinker "$lib" "$@"
