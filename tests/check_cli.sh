#!/usr/bin/env bash
# End-to-end check of the pamesh command-line tool.
# usage: check_cli.sh PAMESH_EXE OUTDIR
# Runs `pamesh demo` into OUTDIR/demo, checks the files it writes, runs
# `pamesh info` on them and on bad input, runs `pamesh convert` on the
# built-in creature and on bad input, and checks the exit codes (0 valid,
# 1 not a PAM or error, 2 bad usage). Reports every failed check and exits
# non-zero if there was one.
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

# expect_value NAME VALUE: $out has a report line "NAME: VALUE" (any
# indentation and alignment; VALUE is an extended regex, followed by a space
# or the end of the line).
expect_value() {
  if ! grep -qE -- "^ *$1: +$2( |\$)" <<<"$out"; then
    fail "expected a line '$1: $2' in the output:"$'\n'"$out"
  fi
}

# --- version and help ---------------------------------------------------------
run 0 --version && expect "pamesh 0."
run 0 help && {
  expect "usage: pamesh convert INPUT OUTPUT"
  expect "pamesh info FILE"
  expect "pamesh demo [OUTPUT_DIR]"
}

# --- demo -------------------------------------------------------------------------
demo_out=""
if run 0 demo "$demo"; then
  demo_out=$out
  expect "wrote 17 files to"
  expect "$(cd "$demo" && pwd)"
  expect "== creature"
  # The creature's quality report: a single genus-0 part with a pole per
  # tip (head, tail and 4 feet).
  expect_value "parts" 1
  expect_value "genus" 0
  expect_value "poles" 6
  expect "max distance:"
  expect "% of the bounding-box diagonal"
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
for f in creature_input.obj creature_pam.obj creature_skeleton.obj creature_pam.glb; do
  [[ -s "$demo/$f" ]] || fail "missing or empty: $demo/$f"
done
[[ "$(head -c 4 "$demo/creature_pam.glb" 2>/dev/null)" == "glTF" ]] ||
  fail "creature_pam.glb is not binary glTF"
# The input is the triangle mesh the conversion started from ...
grep -q '^f [0-9]* [0-9]* [0-9]*$' "$demo/creature_input.obj" ||
  fail "creature_input.obj has no triangles"
if grep -q '^f [0-9]* [0-9]* [0-9]* [0-9]*' "$demo/creature_input.obj"; then
  fail "creature_input.obj has a face with more than three corners"
fi
# ... written exactly (%.17g): converting the file again with the demo's
# settings gives the same PAM as the demo.
if [[ -n "$demo_out" ]] &&
  run 0 convert "$demo/creature_input.obj" "$outdir/creature_again.obj" --slices 100 --no-report; then
  for key in "triangles in:" "levels:" "faces out:" "poles:" "regions:" "skeleton nodes:"; do
    want=$(grep -m1 -F -- "  $key" <<<"$demo_out" || true)
    got=$(grep -m1 -F -- "  $key" <<<"$out" || true)
    [[ -n "$want" && "$want" == "$got" ]] ||
      fail "converting creature_input.obj: '$got' differs from the demo's '$want'"
  done
fi
# The skeleton: nodes as v lines, arcs as l lines joining existing nodes.
n_v=$(grep -c '^v ' "$demo/creature_skeleton.obj" || true)
n_l=$(grep -c '^l [0-9]* [0-9]*$' "$demo/creature_skeleton.obj" || true)
[[ $n_v -gt 6 && $n_l -gt 5 ]] || fail "creature_skeleton.obj has $n_v v and $n_l l lines"
bad_arcs=$(awk -v n="$n_v" '/^l /{ if ($2 < 1 || $2 > n || $3 < 1 || $3 > n) bad++ } END { print bad + 0 }' \
  "$demo/creature_skeleton.obj")
[[ $bad_arcs -eq 0 ]] || fail "creature_skeleton.obj: $bad_arcs arcs name nodes that do not exist"
if run 0 info "$demo/creature_pam.obj"; then
  expect "valid PAM"
  expect "poles: 6"
  # The skeleton file and the PAM describe the same skeleton.
  expect "skeleton nodes: $n_v "
  expect "skeleton arcs: $n_l"
fi
n_files=$( (find "$demo" -type f 2>/dev/null || true) | wc -l)
[[ $n_files -eq 17 ]] || fail "demo wrote $n_files files, expected 17"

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

# --- convert ----------------------------------------------------------------------
conv="$outdir/convert"
rm -rf -- "$conv"
mkdir -p "$conv"
# The built-in creature at a small size, with every output.
if run 0 convert creature "$conv/creature.obj" --resolution 32 --slices 40 \
  --skeleton "$conv/skeleton.obj" --gltf "$conv/creature.glb"; then
  expect "converted the built-in creature into $conv/creature.obj"
  expect "quality report:"
  for key in "triangles in" "levels" "faces out" "regions" "skeleton nodes"; do
    expect_value "$key" "[1-9][0-9]*"
  done
  expect_value "parts" 1
  expect_value "genus" 0
  expect_value "levels" "[0-9]+ \([0-9]+ inserted\)"
  expect_value "quads" "[0-9.]+ %"
  expect_value "poles" 6
  expect_value "max distance" "[0-9.]+ % of the bounding-box diagonal"
  expect_value "RMS distance" "[0-9.]+ % of the bounding-box diagonal"
  expect_value "field time" "[0-9.]+ s"
  expect_value "conversion time" "[0-9.]+ s"
  # The progress bar: stage names and percentages, ending at 100 %.
  expect "field"
  expect "100%"
  [[ -s "$conv/skeleton.obj" ]] && grep -q '^l ' "$conv/skeleton.obj" ||
    fail "convert --skeleton wrote no arcs"
  [[ "$(head -c 4 "$conv/creature.glb" 2>/dev/null)" == "glTF" ]] ||
    fail "convert --gltf did not write binary glTF"
  faces=$(grep -m1 -E '^ *faces out:' <<<"$out" | awk '{print $3}')
  if run 0 info "$conv/creature.obj"; then
    expect "valid PAM"
    expect "faces: $faces"
    expect "poles: 6"
  fi
fi
# --quiet: no progress bar and no report, only the file.
if run 0 convert creature "$conv/quiet.off" --resolution 24 --slices 30 --no-report --quiet; then
  [[ -z "$out" ]] || fail "convert --quiet printed:"$'\n'"$out"
  run 0 info "$conv/quiet.off" && expect "valid PAM"
fi
# A coordinate field and the options that change the slicing.
if run 0 convert creature "$conv/axis.ply" --resolution 32 --slices 30 --field axis --axis 1,0,0 \
  --uniform-levels --no-adaptive --no-fit --no-report; then
  expect_value "max distance" "not measured"
  run 0 info "$conv/axis.ply" && expect "valid PAM"
fi
# A harmonic field from hand constraints (vertex ids of the written input).
if run 0 convert "$demo/creature_input.obj" "$conv/harmonic.obj" --slices 40 --no-report \
  --field harmonic --constraint 0=0 --constraint 5000=1 --edge 0.05; then
  expect_value "parts" 1
  expect_value "poles" 2
  run 0 info "$conv/harmonic.obj" && expect "poles: 2"
fi

# Usage errors: exit 2 with a message naming the problem, nothing written.
run 2 convert && expect "missing INPUT and OUTPUT"
run 2 convert creature && expect "missing OUTPUT"
run 2 convert creature "$conv/x.obj" extra && expect "extra"
run 2 convert creature "$conv/x.obj" --bogus && expect "unknown option '--bogus'"
run 2 convert creature "$conv/x.obj" --field axis && expect "--axis"
run 2 convert creature "$conv/x.obj" --field axis --axis 1,0 && expect "X,Y,Z"
run 2 convert creature "$conv/x.obj" --field axis --axis 0,0,0 && expect "not all zero"
run 2 convert creature "$conv/x.obj" --axis 1,0,0 && expect "--field axis"
run 2 convert creature "$conv/x.obj" --field harmonic && expect "--constraint"
run 2 convert creature "$conv/x.obj" --field harmonic --constraint 3 && expect "V=VALUE"
run 2 convert creature "$conv/x.obj" --field harmonic --constraint x=1 && expect "V=VALUE"
run 2 convert creature "$conv/x.obj" --field harmonic --constraint 3=nan && expect "V=VALUE"
run 2 convert creature "$conv/x.obj" --field harmonic --constraint -3=1 && expect "V=VALUE"
run 2 convert creature "$conv/x.obj" --constraint 0=0 --constraint 1=1 && expect "--field harmonic"
run 2 convert creature "$conv/x.obj" --field spherical && expect "spherical"
run 2 convert creature "$conv/x.obj" --slices 1 && expect "--slices"
run 2 convert creature "$conv/x.obj" --slices ten && expect "ten"
run 2 convert creature "$conv/x.obj" --edge -1 && expect "--edge"
run 2 convert creature "$conv/x.obj" --slices && expect "needs a number"
run 2 convert creature "$conv/x.obj" --legs 9 && expect "legs"
run 2 convert creature "$conv/x.obj" --resolution 4 && expect "resolution"
run 2 convert "$demo/creature_input.obj" "$conv/x.obj" --legs 3 && expect "creature"
run 2 convert creature "$conv/x.stl" && expect ".obj, .ply or .off"
run 2 convert creature "$conv/x.obj" --gltf "$conv/x.png" && expect ".glb or .gltf"
[[ ! -e "$conv/x.obj" ]] || fail "a usage error wrote $conv/x.obj"

# Failures: exit 1 with the library's reason.
run 1 convert "$outdir/does-not-exist.obj" "$conv/x.obj" && {
  expect "does-not-exist.obj"
  expect "PAM_ERR_IO"
}
# One triangle: an open mesh.
open_mesh="$outdir/one_triangle.obj"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >"$open_mesh"
run 1 convert "$open_mesh" "$conv/x.obj" && {
  expect "PAM_ERR_INVALID_MESH"
  expect "the mesh is open"
}
# A constraint on a vertex the mesh does not have.
run 1 convert creature "$conv/x.obj" --resolution 24 --field harmonic --constraint 0=0 \
  --constraint 99999999=1 && {
  expect "PAM_ERR_INVALID_ARGUMENT"
  expect "99999999"
  expect "out of range"
}
# One value only: the field would be constant.
run 1 convert creature "$conv/x.obj" --resolution 24 --field harmonic --constraint 0=1 \
  --constraint 1=1 && expect "constant"
[[ ! -e "$conv/x.obj" ]] || fail "a failed conversion wrote $conv/x.obj"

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
