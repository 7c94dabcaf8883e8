#!/usr/bin/env bash
# Runs the Swift package's tests, the demo app and the static-library link
# test against a CMake build of libpamesh.
#
#   swift/test.sh [BUILD_DIR] [swift test arguments...]
#
# BUILD_DIR is the CMake build folder (absolute, or relative to the current
# directory); it defaults to build/ at the repository root. The library must
# be built there already (target `pamesh`). Set SWIFT to choose the swift
# executable. Steps, each failing the script on an error or on any warning:
#
#  1. the package's tests (`swift test`, Swift 6 language mode with complete
#     concurrency checking) with the build tree's pamesh.pc;
#  2. the demo app, Examples/SculptDemo, a separate package depending on this
#     one by path as an app does: built and run on its recorded session (and
#     on a scanned model from ../shared/data when that folder exists); the
#     glTF it writes is checked;
#  3. the static link: scripts/build_static.sh builds libpamesh.a
#     (BUILD_SHARED_LIBS=OFF) into BUILD_DIR/swift-static, and the demo is
#     built against that prefix alone — SwiftPM reads the prefix's
#     lib/pkgconfig-swiftpm/pamesh.pc itself (no pkg-config program, no
#     system .pc) — run, checked not to need libpamesh.so and to write the
#     same file as the shared build. The first run compiles the library again (minutes);
#     PAMESH_SKIP_SWIFT_STATIC=1 skips this step.
#
# With swift test arguments (e.g. --filter JournalTests) only step 1 runs.
# SwiftPM's scratch folders are BUILD_DIR/swiftpm, swiftpm-demo and
# swiftpm-static, so the source tree stays clean. Exits non-zero on failure.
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

log() { printf '[swift/test.sh] %s\n' "$*"; }

# Runs a build command, shows its output and fails on any warning (from the
# compiler or from SwiftPM, e.g. a pkg-config flag it refuses).
build_without_warnings() {
  local what="$1"; shift
  local out
  out="$(mktemp)"
  if ! "$@" >"$out" 2>&1; then
    cat "$out"; rm -f "$out"
    echo "test.sh: $what failed to build" >&2
    return 1
  fi
  cat "$out"
  if grep -q "warning:" "$out"; then
    rm -f "$out"
    echo "test.sh: $what built with warnings (see above); the package must build without any" >&2
    return 1
  fi
  rm -f "$out"
}

# 1. The package's tests. CPAMesh takes -I and -L from the build tree's
# pamesh.pc, which has no rpath (SwiftPM refuses -Wl,-rpath in a .pc), so the
# run-time search path is passed here.
export PKG_CONFIG_PATH="$pc${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}"
rpath=(-Xlinker -rpath -Xlinker "$lib")
cd "$here"
log "package tests"
build_without_warnings "the package and its tests" \
  "$swift" build --build-tests --scratch-path "$build/swiftpm" "${rpath[@]}"
"$swift" test --skip-build --scratch-path "$build/swiftpm" "${rpath[@]}" "$@"
if [ $# -gt 0 ]; then exit 0; fi

# 2. The demo app on its recording.
demo="$here/Examples/SculptDemo"
out="$build/swift-demo-output"
rm -rf "$out" && mkdir -p "$out"
log "demo app (Examples/SculptDemo) against the shared library"
build_without_warnings "the demo app" \
  "$swift" build --package-path "$demo" --scratch-path "$build/swiftpm-demo" "${rpath[@]}"
demo_bin="$("$swift" build --package-path "$demo" --scratch-path "$build/swiftpm-demo" "${rpath[@]}" --show-bin-path)/SculptDemo"
check_glb() {
  local file="$1"
  [ -s "$file" ] || { echo "test.sh: $file was not written" >&2; return 1; }
  [ "$(head -c 4 "$file")" = "glTF" ] || { echo "test.sh: $file is not a binary glTF" >&2; return 1; }
}
"$demo_bin" "$demo/Recordings/creature-session.json" "$out/creature-session.glb"
check_glb "$out/creature-session.glb"
# The same session on a real scanned model, when the shared test meshes are
# there (they are not part of the repository).
bunny="$repo/../shared/data/bunny_6966_libigl.off"
if [ -f "$bunny" ]; then
  log "demo app on $(basename "$bunny")"
  "$demo_bin" "$demo/Recordings/creature-session.json" "$out/bunny-session.glb" --model "$bunny"
  check_glb "$out/bunny-session.glb"
else
  log "demo app on a real mesh skipped: ../shared/data (the shared test meshes) is not beside the repository"
fi

# 3. The demo linked against a static libpamesh.a, found through the
# prefix's SwiftPM pamesh.pc alone.
if [[ "${PAMESH_SKIP_SWIFT_STATIC:-0}" == 1 ]]; then
  log "static-library link skipped (PAMESH_SKIP_SWIFT_STATIC=1)"
  exit 0
fi
static="$build/swift-static"
log "static libpamesh.a (scripts/build_static.sh)"
bash "$here/scripts/build_static.sh" "$static"
prefix="$static/prefix"
static_pc="$prefix/lib/pkgconfig-swiftpm"
if ls "$prefix"/lib/libpamesh.so* >/dev/null 2>&1; then
  echo "test.sh: $prefix holds a shared libpamesh; the static build must not" >&2
  exit 1
fi
log "demo app against the static library"
PKG_CONFIG_PATH="$static_pc" build_without_warnings "the demo app (static)" \
  "$swift" build --package-path "$demo" --scratch-path "$build/swiftpm-static"
static_bin="$(PKG_CONFIG_PATH="$static_pc" "$swift" build --package-path "$demo" \
  --scratch-path "$build/swiftpm-static" --show-bin-path)/SculptDemo"
if ldd "$static_bin" | grep -q "libpamesh"; then
  echo "test.sh: $static_bin still loads a shared libpamesh:" >&2
  ldd "$static_bin" >&2
  exit 1
fi
"$static_bin" "$demo/Recordings/creature-session.json" "$out/creature-session-static.glb"
check_glb "$out/creature-session-static.glb"
if ! cmp -s "$out/creature-session.glb" "$out/creature-session-static.glb"; then
  echo "test.sh: the static and shared builds of the demo wrote different files" >&2
  exit 1
fi
log "all Swift checks passed"
