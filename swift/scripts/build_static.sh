#!/usr/bin/env bash
# Builds libpamesh as a static library (BUILD_SHARED_LIBS=OFF) and installs
# it, with its header, pamesh.pc and CMake package, into OUT_DIR/prefix, plus
# a pamesh.pc for SwiftPM in OUT_DIR/prefix/lib/pkgconfig-swiftpm.
#
#   swift/scripts/build_static.sh OUT_DIR [--deps-src DIR] [-- CMAKE_ARGS...]
#
# OUT_DIR/build is the CMake build (kept, so a second run only rebuilds what
# changed), OUT_DIR/prefix the install. CMAKE_ARGS go to every CMake
# configure (a cross build passes its toolchain here, e.g.
# -DCMAKE_TOOLCHAIN_FILE=... or CMake's own -DCMAKE_SYSTEM_NAME=iOS
# -DCMAKE_OSX_SYSROOT=iphoneos -DCMAKE_OSX_ARCHITECTURES=arm64).
#
# Dependencies: by default the ones the system provides (Debian's packages,
# see scripts/setup.sh). With --deps-src DIR, where nothing of the target
# platform is installed (iOS), they are built first, static, from source
# checkouts DIR/eigen, DIR/json (nlohmann), DIR/OpenMesh, DIR/OpenSubdiv and
# DIR/tinygltf into OUT_DIR/deps, which the library's configure then
# searches; swift/README.md ("The road to the iPad") lists the versions.
#
# SwiftPM reads a .pc file itself and takes only -I, -L and -l from it: it
# ignores Libs.private (which a static library's dependencies are in) and
# warns about the static pamesh.pc's -DPAM_STATIC (which only matters to
# Windows DLL users). So the SwiftPM file lists the dependencies in Libs and
# has -I alone; point PKG_CONFIG_PATH at its folder. Exits non-zero on any
# failure.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"

usage() {
  echo "usage: $0 OUT_DIR [--deps-src DIR] [-- CMAKE_ARGS...]" >&2
  exit 2
}
[ $# -ge 1 ] || usage
out="$1"; shift
deps_src=""
while [ $# -gt 0 ]; do
  case "$1" in
    --deps-src) [ $# -ge 2 ] || usage; deps_src="$(cd "$2" && pwd)"; shift 2 ;;
    --) shift; break ;;
    *) usage ;;
  esac
done
cmake_args=("$@")
mkdir -p "$out"
out="$(cd "$out" && pwd)"
generator=()
if command -v ninja >/dev/null 2>&1; then generator=(-G Ninja); fi
jobs="${PAMESH_JOBS:-2}"

log() { printf '[build_static] %s\n' "$*"; }

# One dependency from source: configure, build and install static into deps/.
build_dep() {
  local name="$1"; shift
  local src="$deps_src/$name"
  [ -d "$src" ] || { echo "build_static: $src is missing (see swift/README.md for the checkouts)" >&2; exit 1; }
  log "dependency $name"
  cmake -S "$src" -B "$out/deps-build/$name" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_INSTALL_PREFIX="$out/deps" -DCMAKE_PREFIX_PATH="$out/deps" -DBUILD_SHARED_LIBS=OFF \
    -DCMAKE_POSITION_INDEPENDENT_CODE=ON "${cmake_args[@]}" "$@" >"$out/deps-build/$name.log" 2>&1 ||
    { cat "$out/deps-build/$name.log"; exit 1; }
  cmake --build "$out/deps-build/$name" --parallel "$jobs" >>"$out/deps-build/$name.log" 2>&1 ||
    { tail -50 "$out/deps-build/$name.log"; exit 1; }
  cmake --install "$out/deps-build/$name" >>"$out/deps-build/$name.log" 2>&1 ||
    { tail -50 "$out/deps-build/$name.log"; exit 1; }
}

find_args=()
if [ -n "$deps_src" ]; then
  mkdir -p "$out/deps-build"
  build_dep eigen -DBUILD_TESTING=OFF -DEIGEN_BUILD_DOC=OFF -DEIGEN_BUILD_PKGCONFIG=OFF
  build_dep json -DJSON_BuildTests=OFF -DJSON_Install=ON
  build_dep OpenMesh -DBUILD_APPS=OFF -DOPENMESH_BUILD_SHARED=OFF -DOPENMESH_DOCS=OFF
  build_dep OpenSubdiv -DNO_EXAMPLES=ON -DNO_TUTORIALS=ON -DNO_REGRESSION=ON -DNO_TESTS=ON -DNO_DOC=ON \
    -DNO_OPENGL=ON -DNO_GLFW=ON -DNO_METAL=ON -DNO_CUDA=ON -DNO_OPENCL=ON -DNO_DX=ON -DNO_TBB=ON -DNO_OMP=ON \
    -DNO_PTEX=ON -DNO_CLEW=ON -DNO_GLEW=ON
  build_dep tinygltf -DTINYGLTF_BUILD_LOADER_EXAMPLE=OFF -DTINYGLTF_HEADER_ONLY=OFF -DTINYGLTF_INSTALL=ON
  # Cross builds search only their sysroot unless told: the deps' prefix too.
  find_args=(-DCMAKE_PREFIX_PATH="$out/deps" -DCMAKE_FIND_ROOT_PATH="$out/deps")
fi

log "libpamesh.a in $out/build"
cmake -S "$repo" -B "$out/build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=OFF \
  -DPAMESH_BUILD_TESTS=OFF -DPAMESH_BUILD_BENCH=OFF -DPAMESH_BUILD_PYTHON=OFF -DPAMESH_BUILD_CLI=OFF \
  -DCMAKE_INSTALL_PREFIX="$out/prefix" -DCMAKE_INSTALL_LIBDIR=lib -DCMAKE_INSTALL_INCLUDEDIR=include \
  "${find_args[@]}" "${cmake_args[@]}" >"$out/configure.log" 2>&1 ||
  { cat "$out/configure.log"; exit 1; }
nice -n 5 cmake --build "$out/build" --target pamesh --parallel "$jobs"
rm -rf "$out/prefix"
cmake --install "$out/build" >"$out/install.log" 2>&1 || { cat "$out/install.log"; exit 1; }
archive="$out/prefix/lib/libpamesh.a"
pc="$out/prefix/lib/pkgconfig/pamesh.pc"
for f in "$archive" "$pc" "$out/prefix/include/pamesh/pam.h"; do
  [ -f "$f" ] || { echo "build_static: $f was not installed" >&2; exit 1; }
done
private_libs="$(sed -n 's/^Libs.private:[[:space:]]*//p' "$pc")"
version="$(sed -n 's/^Version:[[:space:]]*//p' "$pc")"
mkdir -p "$out/prefix/lib/pkgconfig-swiftpm"
cat >"$out/prefix/lib/pkgconfig-swiftpm/pamesh.pc" <<PC
# pamesh, static, for SwiftPM (written by swift/scripts/build_static.sh): the
# dependencies of libpamesh.a in Libs, only -I in Cflags. Relocatable.
libdir=\${pcfiledir}/..
includedir=\${pcfiledir}/../../include

Name: pamesh
Description: Polar-Annular Meshes (static, for SwiftPM)
Version: $version
Libs: -L\${libdir} -lpamesh $private_libs
Cflags: -I\${includedir}
PC
log "installed $archive; SwiftPM's pamesh.pc is in $out/prefix/lib/pkgconfig-swiftpm"
