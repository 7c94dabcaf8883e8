#!/usr/bin/env bash
# End-to-end check of the pamesh command-line tool.
# usage: check_cli.sh PAMESH_EXE OUTDIR
# Runs `pamesh demo` into OUTDIR/demo, checks the files it writes, runs
# `pamesh info` on them and on bad input, and checks the exit codes
# (0 valid, 1 not a PAM or error, 2 bad usage). Exits non-zero on the first
# failure.
set -euo pipefail

if [[ $# -ne 2 ]]; then
  echo "usage: $0 PAMESH_EXE OUTDIR" >&2
  exit 2
fi
exe=$1
outdir=$2
demo="$outdir/demo"
mkdir -p "$outdir"
rm -rf -- "$demo"

failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}

# run EXPECTED_RC ARGS...: runs the tool, stores stdout+stderr in $out and
# checks the exit code.
run() {
  local expected=$1
  shift
  local rc=0
  out=$("$exe" "$@" 2>&1) || rc=$?
  if [[ $rc -ne $expected ]]; then
    fail "pamesh $* exited with $rc, expected $expected; output:"$'\n'"$out"
    return 1
  fi
  return 0
}

# expect TEXT: $out contains TEXT (fixed string, whole line match not needed).
expect() {
  if ! grep -qF -- "$1" <<<"$out"; then
    fail "expected '$1' in the output:"$'\n'"$out"
  fi
}

# --- version and help ---------------------------------------------------------
run 0 --version && expect "pamesh 0."
run 0 help && expect "usage: pamesh info FILE"

# --- demo -------------------------------------------------------------------------
if run 0 demo "$demo"; then
  expect "wrote 13 files to"
  expect "$(cd "$demo" && pwd)"
  expect "== capsule"
  expect "== junction"
  expect "junction at"
  expect "valid PAM"
  if grep -qF "not a PAM" <<<"$out"; then fail "demo reported an invalid fixture"; fi
fi
for name in capsule torus_tube_ribs torus_axis_ribs octahedron junction capsule_branch; do
  for ext in obj glb; do
    f="$demo/$name.$ext"
    [[ -s "$f" ]] || fail "missing or empty: $f"
  done
  [[ "$(head -c 4 "$demo/$name.glb" 2>/dev/null)" == "glTF" ]] || fail "$name.glb is not binary glTF"
done
[[ -s "$demo/capsule.gltf" ]] || fail "missing or empty: $demo/capsule.gltf"
grep -qF '"asset"' "$demo/capsule.gltf" || fail "capsule.gltf is not glTF JSON"
grep -qF 'data:application/octet-stream;base64,' "$demo/capsule.gltf" ||
  fail "capsule.gltf does not embed its buffer"
n_files=$( (find "$demo" -type f 2>/dev/null || true) | wc -l)
[[ $n_files -eq 13 ]] || fail "demo wrote $n_files files, expected 13"

# --- info on written files ------------------------------------------------------
# The default capsule: 4 rib loops of 8 vertices and two poles.
if run 0 info "$demo/capsule.obj"; then
  for line in "vertices: 34" "edges: 72" "faces: 40" "triangles: 16" "quads: 24" "valid PAM" \
    "poles: 2" "regions: 5 (2 polar, 3 annular)" "rib loops: 4" \
    "skeleton nodes: 6 (2 poles, 4 loops, 0 junctions)" "skeleton arcs: 5"; do
    expect "$line"
  done
fi

# A pure-quad torus is ambiguous without a seed edge ...
run 1 info "$demo/torus_tube_ribs.obj" && expect "--seed"
# ... and valid with one: the first two corners of the first face are adjacent.
read -r a b < <(awk '/^f /{print $2-1, $3-1; exit}' "$demo/torus_tube_ribs.obj") || true
if run 0 info "$demo/torus_tube_ribs.obj" --seed "$a" "$b" rib; then
  expect "valid PAM"
  expect "vertices: 128"
  expect "quads: 128"
  expect "triangles: 0"
fi

# --- failures ---------------------------------------------------------------------
run 1 info "$outdir/does-not-exist.obj" && {
  expect "does-not-exist.obj"
  expect "PAM_ERR_IO"
}

# A closed mesh with a pentagon is not a PAM: the rule is named.
pyramid="$outdir/pyramid.obj"
cat >"$pyramid" <<'EOF'
v 1 0 0
v 0.309017 0.951057 0
v -0.809017 0.587785 0
v -0.809017 -0.587785 0
v 0.309017 -0.951057 0
v 0 0 1
f 5 4 3 2 1
f 1 2 6
f 2 3 6
f 3 4 6
f 4 5 6
f 5 1 6
EOF
run 1 info "$pyramid" && expect "PAM_RULE_FACE_DEGREE"

run 1 info "$outdir/mesh.unknown" && expect "mesh.unknown"

# --- usage errors -----------------------------------------------------------------
run 2 || true
run 2 frobnicate && expect "unknown command"
run 2 info && expect "missing FILE"
run 2 info "$demo/capsule.obj" --seed 0 1 || true
run 2 info "$demo/capsule.obj" --seed 0 1 diagonal && expect "rib"
run 2 info "$demo/capsule.obj" --seed x 1 rib || true
run 2 info "$demo/capsule.obj" --bogus || true
run 2 demo "$demo" extra || true

if [[ $failures -ne 0 ]]; then
  echo "check_cli: $failures failure(s)" >&2
  exit 1
fi
echo "check_cli: all checks passed"
