#!/usr/bin/env bash
# tests/abi/check_abi.sh LIB WORK_DIR — checks a built shared libpamesh against
# the released C ABI in tests/abi/libpamesh.abi with abigail-tools' abidiff.
#
# Passes when the ABI is unchanged or only grew: new pam_* functions, new
# enumerators, fields appended at the end of a struct_size struct (pam.h's
# versioning rule: the library reads and writes min(struct_size, sizeof)).
# Fails, printing abidiff's report, on anything else: a function removed or
# renamed, a parameter or return type changed, a struct member changed,
# inserted or removed before the released end, an enumerator's value changed.
# A break is allowed only with a SONAME bump (PAM_VERSION_MAJOR): the test
# then passes, prints the report and asks for a new baseline
# (tests/abi/update_baseline.sh). Exits 77 (skipped) without abigail-tools.
set -euo pipefail

[ $# -eq 2 ] || { echo "usage: $0 path/to/libpamesh.so WORK_DIR" >&2; exit 2; }
lib=$1
work=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
baseline="$here/libpamesh.abi"

for tool in abidw abidiff; do
  if ! command -v "$tool" >/dev/null; then
    echo "check_abi: SKIP: $tool not found (apt-get install abigail-tools)"
    exit 77
  fi
done
command -v python3 >/dev/null || { echo "check_abi: FAIL: python3 not found" >&2; exit 1; }
[ -f "$baseline" ] || { echo "check_abi: FAIL: no baseline $baseline (run update_baseline.sh)" >&2; exit 1; }
mkdir -p "$work"
current="$work/current.abi"
bash "$here/dump_abi.sh" "$lib" "$current"

soname_of() { sed -n "s/.*<abi-corpus [^>]* soname='\([^']*\)'.*/\1/p" "$1" | head -n 1; }
old_soname=$(soname_of "$baseline")
new_soname=$(soname_of "$current")
echo "check_abi: baseline $old_soname ($(grep -c '<elf-symbol ' "$baseline") symbols)," \
  "built $new_soname ($(grep -c '<elf-symbol ' "$current") symbols)"

# Everything that changed, additions included, for the log.
set +e
abidiff --no-default-suppression "$baseline" "$current" >"$work/full_report.txt" 2>&1
full=$?
set -e
if [ "$full" -eq 0 ]; then
  echo "check_abi: OK: the ABI is the baseline's"
  exit 0
fi
if [ $((full & 1)) -ne 0 ]; then
  cat "$work/full_report.txt" >&2
  echo "check_abi: FAIL: abidiff could not compare (exit $full)" >&2
  exit 1
fi

# The same without what the rule allows: added symbols, appended fields.
python3 "$here/abi_structs.py" suppressions "$baseline" >"$work/appended.suppr"
set +e
abidiff --no-default-suppression --no-added-syms --suppressions "$work/appended.suppr" \
  "$baseline" "$current" >"$work/report.txt" 2>&1
strict=$?
python3 "$here/abi_structs.py" check "$baseline" "$current" >"$work/structs.txt" 2>&1
structs=$?
set -e

echo "check_abi: abidiff's report (exit $full):"
sed 's/^/  /' "$work/full_report.txt"
if [ "$strict" -eq 0 ] && [ "$structs" -eq 0 ]; then
  cat "$work/structs.txt"
  echo "check_abi: OK: only additions (new functions, enumerators or appended struct fields)"
  exit 0
fi
if [ "$strict" -ne 0 ]; then
  echo "check_abi: incompatible changes (abidiff exit $strict, additions and appended fields left out):"
  sed 's/^/  /' "$work/report.txt"
fi
[ "$structs" -eq 0 ] || cat "$work/structs.txt"
if [ "$old_soname" != "$new_soname" ]; then
  echo "check_abi: OK: the SONAME changed ($old_soname -> $new_soname), so breaking changes are" \
    "allowed; regenerate the baseline with tests/abi/update_baseline.sh"
  exit 0
fi
echo "check_abi: FAIL: the ABI of $old_soname changed incompatibly without a SONAME bump" \
  "(raise PAM_VERSION_MAJOR and the version node in libpam/capi/exports.map, or keep the old ABI)" >&2
exit 1
