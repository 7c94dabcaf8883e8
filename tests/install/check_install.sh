#!/usr/bin/env bash
# tests/install/check_install.sh BUILD_DIR WORK_DIR [--static]
#
# Checks that an installed pamesh works where it lands (issue 11, item 7):
#  1. `cmake --install BUILD_DIR` into WORK_DIR/stage, then MOVES that prefix to
#     WORK_DIR/moved/prefix, so any absolute path written at install time breaks;
#  2. no installed file names the staging prefix, and the CLI's RUNPATH is
#     relative ($ORIGIN/...);
#  3. builds and runs tests/install/consumer (README's C snippet, with
#     #include <pamesh/pam.h>) as an external CMake project through
#     find_package(pamesh) / pamesh::pamesh, and with plain cc through
#     pkg-config;
#  4. runs the installed `pamesh --version` and converts the built-in creature.
#
# BUILD_DIR is a configured and built pamesh tree (library and CLI). With
# --static, BUILD_DIR is not installed: the library and CLI are configured and
# built as a static libpamesh.a (BUILD_SHARED_LIBS=OFF) in WORK_DIR/static-build
# from BUILD_DIR's sources, kept between runs so only the first run compiles,
# and that build goes through the same checks (pkg-config with --static).
# WORK_DIR is emptied except for that static build. Exits 0 when every check
# passes; prints what failed otherwise.
set -euo pipefail

usage() {
  echo "usage: $0 BUILD_DIR WORK_DIR [--static]" >&2
  exit 2
}
[ $# -ge 2 ] && [ $# -le 3 ] || usage
static=0
if [ $# -eq 3 ]; then
  [ "$3" = "--static" ] || usage
  static=1
fi
[ -f "$1/CMakeCache.txt" ] || { echo "check_install: '$1' is not a configured build folder" >&2; exit 2; }
build=$(cd "$1" && pwd)
mkdir -p "$2"
work=$(cd "$2" && pwd)
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source_dir=$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$build/CMakeCache.txt")
generator=$(sed -n 's/^CMAKE_GENERATOR:INTERNAL=//p' "$build/CMakeCache.txt")
status=0

fail() {
  echo "check_install: FAIL: $*" >&2
  status=1
}
step() { echo "check_install: $*"; }
# Runs a command quietly, printing its output only when it fails.
quiet() {
  local log
  log=$(mktemp)
  if "$@" >"$log" 2>&1; then
    rm -f "$log"
    return 0
  fi
  cat "$log" >&2
  rm -f "$log"
  return 1
}

for tool in cmake pkg-config cc readelf; do
  command -v "$tool" >/dev/null || { echo "check_install: '$tool' not found" >&2; exit 1; }
done

if [ "$static" -eq 1 ]; then
  label="static"
  lib_build="$work/static-build"
  step "configuring and building a static libpamesh in $lib_build"
  start=$SECONDS
  quiet cmake -S "$source_dir" -B "$lib_build" -G "$generator" -DCMAKE_BUILD_TYPE=Release \
    -DBUILD_SHARED_LIBS=OFF -DPAMESH_BUILD_TESTS=OFF -DPAMESH_BUILD_BENCH=OFF \
    -DPAMESH_BUILD_PYTHON=OFF -DPAMESH_BUILD_CLI=ON || { echo "check_install: FAIL: configure" >&2; exit 1; }
  quiet cmake --build "$lib_build" --target pamesh pamesh_cli -- ${PAMESH_INSTALL_TEST_JOBS:+-j"$PAMESH_INSTALL_TEST_JOBS"} ||
    { echo "check_install: FAIL: static build" >&2; exit 1; }
  step "static build ready in $((SECONDS - start)) s"
  pkg_static=(--static)
else
  label="shared"
  lib_build="$build"
  pkg_static=()
fi

# --- 1. install, then move the prefix ------------------------------------------
stage="$work/stage"
moved="$work/moved/prefix"
rm -rf "$stage" "$work/moved" "$work/cmake-consumer" "$work/pc-consumer" "$work/cli"
step "installing the $label build into $stage"
quiet cmake --install "$lib_build" --prefix "$stage" || { echo "check_install: FAIL: cmake --install" >&2; exit 1; }
mkdir -p "$(dirname "$moved")"
mv "$stage" "$moved"
step "moved the prefix to $moved"

# --- 2. nothing installed remembers where it was installed ----------------------
[ -f "$moved/include/pamesh/pam.h" ] || fail "no include/pamesh/pam.h in the install"
remembering=$(grep -rl -- "$stage" "$moved" || true)
[ -z "$remembering" ] || fail "installed files name the staging prefix $stage:"$'\n'"$remembering"
cli="$moved/bin/pamesh"
[ -x "$cli" ] || fail "no executable bin/pamesh in the install"
if [ "$static" -eq 0 ]; then
  runpath=$(readelf -d "$cli" | sed -n 's/.*(RUNPATH).*\[\(.*\)\]/\1/p')
  case "$runpath" in
  '$ORIGIN'/*) step "bin/pamesh RUNPATH $runpath" ;;
  *) fail "bin/pamesh's RUNPATH is '$runpath', not relative to \$ORIGIN" ;;
  esac
else
  if readelf -d "$cli" | grep -q 'NEEDED.*libpamesh'; then
    fail "the static build's bin/pamesh needs a shared libpamesh"
  fi
fi

# --- 3a. an external CMake project: find_package(pamesh), pamesh::pamesh ------
step "building the CMake consumer"
if quiet cmake -S "$here/consumer" -B "$work/cmake-consumer" -G "$generator" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$moved" &&
  quiet cmake --build "$work/cmake-consumer"; then
  if out=$(env -u LD_LIBRARY_PATH "$work/cmake-consumer/consumer" 2>&1); then
    step "CMake consumer: $out"
  else
    fail "the CMake consumer failed: $out"
  fi
else
  fail "the CMake consumer did not build against $moved"
fi

# --- 3b. plain cc through pkg-config --------------------------------------------
step "building the pkg-config consumer"
export PKG_CONFIG_PATH="$moved/lib/pkgconfig"
unset PKG_CONFIG_LIBDIR PKG_CONFIG_SYSROOT_DIR
prefix_seen=$(pkg-config --variable=prefix pamesh) || fail "pkg-config cannot read $PKG_CONFIG_PATH/pamesh.pc"
# ${pcfiledir}/../.. must lead to the moved prefix, whatever the spelling.
if [ "$(cd "$prefix_seen" 2>/dev/null && pwd -P)" != "$(cd "$moved" && pwd -P)" ]; then
  fail "pamesh.pc's prefix is '$prefix_seen', not the moved prefix $moved"
fi
version=$(pkg-config --modversion pamesh)
read -r -a cflags <<<"$(pkg-config "${pkg_static[@]}" --cflags pamesh)"
read -r -a libs <<<"$(pkg-config "${pkg_static[@]}" --libs pamesh)"
libdir=$(pkg-config --variable=libdir pamesh)
mkdir -p "$work/pc-consumer"
if quiet cc -std=c11 -Wall -Wextra -Werror -pedantic "${cflags[@]}" "$here/consumer/main.c" \
  -o "$work/pc-consumer/consumer" "${libs[@]}" -Wl,-rpath,"$libdir"; then
  if out=$(env -u LD_LIBRARY_PATH "$work/pc-consumer/consumer" 2>&1); then
    step "pkg-config consumer: $out"
  else
    fail "the pkg-config consumer failed: $out"
  fi
else
  fail "cc with pkg-config's flags (${cflags[*]} ${libs[*]}) did not build the consumer"
fi

# --- 4. the installed CLI -------------------------------------------------------
if [ -x "$cli" ]; then
  if [ "$static" -eq 0 ]; then
    loaded=$(env -u LD_LIBRARY_PATH ldd "$cli" | awk '/libpamesh/ { print $3 }')
    [ "$(dirname "$loaded" 2>/dev/null)" -ef "$moved/lib" ] ||
      fail "bin/pamesh loads libpamesh from '$loaded', not from $moved/lib"
  fi
  if out=$(env -u LD_LIBRARY_PATH "$cli" --version 2>&1); then
    case "$out" in
    "pamesh $version"*) step "bin/pamesh --version: $out" ;;
    *) fail "bin/pamesh --version printed '$out', expected 'pamesh $version'" ;;
    esac
  else
    fail "bin/pamesh --version failed: $out"
  fi
  mkdir -p "$work/cli"
  obj="$work/cli/creature.obj"
  if out=$(env -u LD_LIBRARY_PATH "$cli" convert creature "$obj" --resolution 24 --slices 30 2>&1); then
    vertices=$(grep -c '^v ' "$obj" || true)
    faces=$(grep -c '^f ' "$obj" || true)
    if [ "$vertices" -gt 0 ] && [ "$faces" -gt 0 ]; then
      step "bin/pamesh convert creature: $vertices vertices, $faces faces"
    else
      fail "bin/pamesh convert creature wrote $vertices vertices and $faces faces"
    fi
  else
    fail "bin/pamesh convert creature failed: $out"
  fi
fi

if [ "$status" -eq 0 ]; then
  step "OK: the moved $label install works (CMake, pkg-config, CLI)"
fi
exit "$status"
