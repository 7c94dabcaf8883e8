#!/usr/bin/env bash
# Installs what pamesh needs and is missing (Debian packages through apt-get,
# Python packages through pip), then configures and builds into ./build.
# Sourced by scripts/demo.sh and scripts/test.sh; safe to run repeatedly.
set -euo pipefail

REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${PAMESH_BUILD_DIR:-$REPO/build}"

DEB_PACKAGES=(cmake ninja-build g++ pkg-config binutils libeigen3-dev libopenmesh-dev libosd-dev
  libtinygltf-dev nlohmann-json3-dev libstb-dev swig libgtest-dev python3-numpy libpam0g
  abigail-tools libcairo2-dev ccache)
PY_PACKAGES=(numpy pytest scikit-build-core pygltflib trimesh matplotlib tqdm nbclient nbformat
  ipykernel)

log() { printf '\033[1m[pamesh]\033[0m %s\n' "$*"; }

install_debian_packages() {
  local missing=()
  for p in "${DEB_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  if ((${#missing[@]} == 0)); then
    log "system packages: all present"
    return
  fi
  log "installing system packages: ${missing[*]}"
  local sudo=()
  if [[ $(id -u) -ne 0 ]]; then sudo=(sudo); fi
  "${sudo[@]}" apt-get update
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y "${missing[@]}"
}

PYTHON="${PYTHON:-$(command -v python3)}"
install_python_packages() {
  local missing=()
  for p in "${PY_PACKAGES[@]}"; do
    local mod="${p//-/_}"
    if ! "$PYTHON" -c "import $mod" 2>/dev/null; then missing+=("$p"); fi
  done
  if ((${#missing[@]} == 0)); then
    log "python packages: all present"
    return
  fi
  log "installing python packages: ${missing[*]}"
  "$PYTHON" -m pip install --quiet "${missing[@]}"
}

# Blender as a Python module, for the headless Blender tests (tests/python/
# test_blender.py, which skip, saying why, without it). Its wheels exist for
# one Python version per Blender release and pin numpy below 2, so it is
# installed without its dependencies (the glTF importer and the add-on run
# on the numpy installed above) and a failure only warns.
install_blender_module() {
  if "$PYTHON" -c "import bpy" 2>/dev/null; then return; fi
  log "installing bpy (Blender as a Python module, for the Blender tests)"
  "$PYTHON" -m pip install --quiet zstandard requests &&
    "$PYTHON" -m pip install --quiet --no-deps bpy ||
    log "bpy does not install for $("$PYTHON" --version 2>&1): the Blender tests will skip"
}

# ccache: the static library of the Swift tests (swift/scripts/build_static.sh)
# compiles the same core sources with the same flags as this build, so they
# come from the cache; a caller's own launcher setting wins.
use_compiler_cache() {
  if [[ -z "${CMAKE_CXX_COMPILER_LAUNCHER:-}" ]] && command -v ccache >/dev/null 2>&1; then
    export CMAKE_CXX_COMPILER_LAUNCHER=ccache CMAKE_C_COMPILER_LAUNCHER=ccache
  fi
}

build() {
  local jobs
  jobs="$(nproc 2>/dev/null || echo 2)"
  log "configuring and building in $BUILD ($jobs jobs)"
  cmake -S "$REPO" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DPython_EXECUTABLE="$PYTHON" >"$BUILD.cmake.log" 2>&1 || {
    cat "$BUILD.cmake.log"
    exit 1
  }
  ninja -C "$BUILD" -j "$jobs"
}

install_debian_packages
install_python_packages
install_blender_module
use_compiler_cache
build
