#!/usr/bin/env bash
# tests/abi/dump_abi.sh LIB OUT — writes the C ABI of a shared libpamesh as
# abidw's XML: the exported pam_* functions and, from the DWARF of the C ABI's
# translation units (CMake compiles libpam/capi with -g, PAMESH_ABI_DEBUG_INFO),
# every type include/ declares. Used for the baseline (update_baseline.sh) and
# the built library (check_abi.sh), always with the same options, so the two
# differ only where the ABI does:
#   --exported-interfaces-only                    only what the exported pam_*
#       functions reach (not every inline C++ function of the core's headers)
#   --headers-dir include --drop-private-types   only the types of pam.h; the
#       handles' C++ definitions stay opaque
#   --no-show-locs --no-corpus-path              no line numbers or build paths,
#       so editing comments does not change the dump
#   --type-id-style hash --no-elf-needed         ids and content that do not
#       depend on the build
# and the compilation directories and source paths made relative to the
# repository, so nothing of the machine that built it is recorded.
set -euo pipefail

[ $# -eq 2 ] || { echo "usage: $0 path/to/libpamesh.so OUT.abi" >&2; exit 2; }
lib=$1
out=$2
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
command -v abidw >/dev/null || { echo "dump_abi: abidw not found (apt-get install abigail-tools)" >&2; exit 77; }
[ -f "$lib" ] || { echo "dump_abi: '$lib' is not a file" >&2; exit 2; }
if ! readelf -S "$lib" 2>/dev/null | grep -q '\.debug_info'; then
  echo "dump_abi: $lib has no DWARF: configure with -DPAMESH_ABI_DEBUG_INFO=ON (the default)" >&2
  exit 1
fi

tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
abidw --exported-interfaces-only --headers-dir "$repo/include" --drop-private-types --no-show-locs --no-corpus-path \
  --type-id-style hash --no-elf-needed --out-file "$tmp" "$lib"
# sed's | separator: neither appears in the paths it removes.
sed -e "s| comp-dir-path='[^']*'||" -e "s|path='$repo/|path='|" "$tmp" >"$out"
