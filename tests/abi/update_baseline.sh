#!/usr/bin/env bash
# tests/abi/update_baseline.sh [LIB] — regenerates tests/abi/libpamesh.abi,
# the baseline check_abi.sh compares every build with.
#
# LIB defaults to build/lib/libpamesh.so (a shared build with the default
# PAMESH_ABI_DEBUG_INFO=ON). Run it when a release fixes the ABI, and when a
# deliberate break comes with a SONAME bump (PAM_VERSION_MAJOR, and the
# version node in libpam/capi/exports.map); commit the new baseline with the
# change. Appending pam_* functions or fields at the end of struct_size
# structs needs no new baseline (check_abi.sh accepts them), but refreshing
# it after a release records them. Needs abigail-tools (abidw).
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
lib=${1:-$repo/build/lib/libpamesh.so}
baseline="$repo/tests/abi/libpamesh.abi"
bash "$repo/tests/abi/dump_abi.sh" "$lib" "$baseline"
functions=$(grep -c '<elf-symbol ' "$baseline" || true)
soname=$(sed -n "s/.*<abi-corpus [^>]* soname='\([^']*\)'.*/\1/p" "$baseline" | head -n 1)
echo "update_baseline: wrote $baseline ($soname, $functions symbols)"
