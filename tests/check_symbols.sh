#!/usr/bin/env bash
# tests/check_symbols.sh LIB — checks the dynamic symbols a libpamesh build exports.
#
# libpamesh shares the pam_ prefix with Linux-PAM (libpam.so.0), so a program
# may load both: every exported symbol must start with pam_ (nothing from the
# C++ core or its dependencies may leak out), and none may also be defined by
# Linux-PAM, or one library's function would silently replace the other's.
# Fails, too, when LIB exports suspiciously few symbols (the wrong file).
#
# Linux-PAM is looked up with ldconfig, then in the usual library folders;
# set PAMESH_LINUX_PAM=/path/to/libpam.so.0 to name it explicitly.
set -euo pipefail

min_symbols=30

fail() {
  echo "check_symbols: FAIL: $*" >&2
  exit 1
}

[ $# -eq 1 ] || { echo "usage: $0 path/to/libpamesh.so" >&2; exit 2; }
lib=$1
[ -f "$lib" ] || fail "'$lib' is not a file"
command -v nm >/dev/null || fail "nm not found (install binutils)"

# Defined dynamic symbols, without version suffixes (name@@VERSION) and
# without version-node entries (type A, e.g. LIBPAM_1.0).
defined_symbols() {
  nm -D --defined-only "$1" | awk '$2 != "A" && NF >= 3 { print $3 }' | sed 's/@.*//' | LC_ALL=C sort -u
}

find_linux_pam() {
  if [ -n "${PAMESH_LINUX_PAM:-}" ]; then
    [ -f "$PAMESH_LINUX_PAM" ] && { echo "$PAMESH_LINUX_PAM"; return 0; }
    return 1
  fi
  local candidate
  if command -v ldconfig >/dev/null 2>&1 || [ -x /sbin/ldconfig ]; then
    candidate=$( (ldconfig -p 2>/dev/null || /sbin/ldconfig -p 2>/dev/null) |
      awk '$1 == "libpam.so.0" { print $NF; exit }')
    if [ -n "$candidate" ] && [ -f "$candidate" ]; then
      echo "$candidate"
      return 0
    fi
  fi
  for candidate in /lib/*/libpam.so.0 /usr/lib/*/libpam.so.0 /lib64/libpam.so.0 /usr/lib64/libpam.so.0 \
    /lib/libpam.so.0 /usr/lib/libpam.so.0; do
    if [ -f "$candidate" ]; then
      echo "$candidate"
      return 0
    fi
  done
  return 1
}

ours=$(defined_symbols "$lib")
count=$(printf '%s\n' "$ours" | grep -c . || true)
echo "check_symbols: $lib exports $count symbols"

if [ "$count" -lt "$min_symbols" ]; then
  fail "$lib exports only $count symbols (expected at least $min_symbols): is it libpamesh?"
fi

status=0
foreign=$(printf '%s\n' "$ours" | grep -v '^pam_' || true)
if [ -n "$foreign" ]; then
  echo "check_symbols: FAIL: exported symbols without the pam_ prefix:" >&2
  printf '  %s\n' $foreign >&2
  status=1
fi

linux_pam=$(find_linux_pam) ||
  fail "Linux-PAM's libpam.so.0 not found: install libpam0g (apt-get install libpam0g) or set PAMESH_LINUX_PAM"
theirs=$(defined_symbols "$linux_pam")
their_count=$(printf '%s\n' "$theirs" | grep -c . || true)
echo "check_symbols: $linux_pam (Linux-PAM) exports $their_count symbols"
[ "$their_count" -gt 0 ] || fail "no symbols read from $linux_pam"

clashes=$(LC_ALL=C comm -12 <(printf '%s\n' "$ours") <(printf '%s\n' "$theirs"))
if [ -n "$clashes" ]; then
  echo "check_symbols: FAIL: symbols also exported by Linux-PAM ($linux_pam):" >&2
  printf '  %s\n' $clashes >&2
  status=1
fi

if [ "$status" -eq 0 ]; then
  echo "check_symbols: OK: $count symbols, all pam_*, none shared with Linux-PAM"
fi
exit "$status"
