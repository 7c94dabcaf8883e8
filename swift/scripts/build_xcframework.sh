#!/usr/bin/env bash
# The Apple half of the road to the iPad (macOS with Xcode only): builds
# libpamesh and its dependencies static for iOS devices, the iOS simulator
# and macOS (swift/scripts/build_static.sh with --deps-src), merges each
# platform's archives into one, packs them as CPAMesh.xcframework with the
# header and a module map, and writes a binary variant of the Swift package
# next to it:
#
#   swift/scripts/build_xcframework.sh DEPS_SRC OUT_DIR
#
# DEPS_SRC holds the dependency checkouts build_static.sh names (eigen, json,
# OpenMesh, OpenSubdiv, tinygltf; swift/README.md lists the versions).
# OUT_DIR/PAMeshBinary is then a package an app depends on instead of
# swift/ (same package, product and module names):
#
#   OUT_DIR/PAMeshBinary/Package.swift           .binaryTarget CPAMesh + target PAMesh
#   OUT_DIR/PAMeshBinary/CPAMesh.xcframework     ios-arm64, ios-arm64_x86_64-simulator, macos-arm64_x86_64
#   OUT_DIR/PAMeshBinary/Sources/PAMesh          a copy of swift/Sources/PAMesh
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
swift_dir="$(cd "$here/.." && pwd)"
repo="$(cd "$swift_dir/.." && pwd)"
[ $# -eq 2 ] || { echo "usage: $0 DEPS_SRC OUT_DIR" >&2; exit 2; }
deps_src="$(cd "$1" && pwd)"
mkdir -p "$2"
out="$(cd "$2" && pwd)"
if [ "$(uname)" != Darwin ] || ! command -v xcodebuild >/dev/null 2>&1; then
  echo "build_xcframework: needs macOS with Xcode (xcodebuild, libtool); on Linux run build_static.sh" >&2
  exit 2
fi
deployment_ios=16.0
deployment_macos=13.0

# name | CMake arguments of the platform
platforms=(
  "ios|-DCMAKE_SYSTEM_NAME=iOS -DCMAKE_OSX_SYSROOT=iphoneos -DCMAKE_OSX_ARCHITECTURES=arm64 -DCMAKE_OSX_DEPLOYMENT_TARGET=$deployment_ios"
  "ios-simulator|-DCMAKE_SYSTEM_NAME=iOS -DCMAKE_OSX_SYSROOT=iphonesimulator -DCMAKE_OSX_ARCHITECTURES=arm64;x86_64 -DCMAKE_OSX_DEPLOYMENT_TARGET=$deployment_ios"
  "macos|-DCMAKE_OSX_ARCHITECTURES=arm64;x86_64 -DCMAKE_OSX_DEPLOYMENT_TARGET=$deployment_macos"
)

xcf_args=()
for entry in "${platforms[@]}"; do
  name="${entry%%|*}"
  read -r -a args <<<"${entry#*|}"
  echo "[build_xcframework] $name"
  bash "$here/build_static.sh" "$out/$name" --deps-src "$deps_src" -- "${args[@]}"
  # One archive per platform: libpamesh.a with the dependencies' archives.
  mkdir -p "$out/$name/merged/headers/pamesh"
  libtool -static -o "$out/$name/merged/libpamesh.a" "$out/$name/prefix/lib/libpamesh.a" \
    "$out/$name/deps/lib/libOpenMeshCore.a" "$out/$name/deps/lib/libosdCPU.a" \
    "$(find "$out/$name/deps" -name 'libtinygltf.a' | head -n 1)"
  cp "$repo/include/pam.h" "$out/$name/merged/headers/pamesh/pam.h"
  cat >"$out/$name/merged/headers/module.modulemap" <<'MAP'
module CPAMesh [system] {
    header "pamesh/pam.h"
    link "c++"
    export *
}
MAP
  xcf_args+=(-library "$out/$name/merged/libpamesh.a" -headers "$out/$name/merged/headers")
done

binary="$out/PAMeshBinary"
rm -rf "$binary"
mkdir -p "$binary/Sources"
xcodebuild -create-xcframework "${xcf_args[@]}" -output "$binary/CPAMesh.xcframework"
cp -R "$swift_dir/Sources/PAMesh" "$binary/Sources/PAMesh"
cat >"$binary/Package.swift" <<'MANIFEST'
// swift-tools-version:6.0
// PAMesh with libpamesh prebuilt: CPAMesh is the XCFramework (static
// libpamesh and its dependencies, pam.h and the module map).
import PackageDescription

let package = Package(
    name: "PAMesh",
    platforms: [.macOS(.v13), .iOS(.v16)],
    products: [
        .library(name: "PAMesh", targets: ["PAMesh"]),
    ],
    targets: [
        .binaryTarget(name: "CPAMesh", path: "CPAMesh.xcframework"),
        .target(name: "PAMesh", dependencies: ["CPAMesh"], path: "Sources/PAMesh"),
    ]
)
MANIFEST
echo "[build_xcframework] wrote $binary"
