#!/usr/bin/env bash
# End-to-end check of the pamesh command-line tool.
# usage: check_cli.sh PAMESH_EXE OUTDIR
# Runs `pamesh demo` into OUTDIR/demo, checks the files it writes, runs
# `pamesh info` on them and on bad input, runs `pamesh convert` on the
# built-in creature and on bad input, `pamesh rig`, `quads`, `subdivide`,
# `simplify` and `refit` on the converted creature (refit against the
# creature's triangle mesh that `demo` writes) and on bad input, and checks
# the exit codes (0 valid, 1 not a PAM or error, 2 bad usage). Reports every
# failed check and exits non-zero if there was one.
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
  expect "pamesh rig FILE OUTPUT"
  expect "pamesh quads FILE OUTPUT"
  expect "pamesh subdivide FILE OUTPUT [--levels N]"
  expect "pamesh simplify FILE OUTPUT [--faces N | --removals N]"
  expect "pamesh refit FILE SOURCE OUTPUT [--iterations N] [--step S]"
  expect "[--fit-rounds N] [--move-poles]"
}

# --- every command's help, generated from its option table -------------------------
# option_entry HELP OPTION: OPTION's entry in a command's --help (its lines
# joined by spaces); empty if the help does not list it.
option_entry() {
  awk -v opt="$2" '
    started && /^                        / { sub(/^ +/, ""); entry = entry " " $0; next }
    started { exit }
    index($0, "  " opt " ") == 1 || $0 == "  " opt { started = 1; entry = $0 }
    END { print entry }' <<<"$1"
}
# help_default HELP OPTION: the default OPTION's entry states (empty if none).
help_default() { option_entry "$1" "$2" | sed -nE 's/.*default: ([^)]*)\)$/\1/p'; }

# Each command's options: with a default the help must state, and without.
declare -A with_default=(
  [convert]="--legs --resolution --slices --edge --samples --field --uniform-levels --no-adaptive
             --no-fit --no-report --progress --quiet"
  [info]="--seed"
  [rig]="--root --angle --collapses --animation"
  [quads]="--levels --limit"
  [subdivide]="--levels"
  [simplify]="--faces --removals --no-regions --no-coregions"
  [refit]="--iterations --step --fit-rounds --move-poles"
  [render]="--width --height --elevation --azimuth --up --no-skeleton --no-poles"
  [demo]=""
)
declare -A without_default=(
  [convert]="--constraint --axis --skeleton --gltf --output-dir"
  [subdivide]="--gltf" [simplify]="--gltf" [refit]="--gltf"
)
declare -A help_text
for cmd in convert info rig quads subdivide simplify refit render demo; do
  run 0 "$cmd" --help || continue
  help_text[$cmd]=$out
  expect "usage: pamesh $cmd"
  expect "-h, --help"
  listed=0
  for opt in ${with_default[$cmd]} ${without_default[$cmd]:-}; do
    listed=$((listed + 1))
    [[ -n "$(option_entry "$out" "$opt")" ]] || fail "pamesh $cmd --help does not list $opt:"$'\n'"$out"
  done
  for opt in ${with_default[$cmd]}; do
    [[ -n "$(help_default "$out" "$opt")" ]] ||
      fail "pamesh $cmd --help states no default for $opt: '$(option_entry "$out" "$opt")'"
  done
  # Nothing listed that the test does not know (a new option needs its checks).
  n=$(grep -cE '^  --[a-z]' <<<"$out" || true)
  [[ $n -eq $listed ]] || fail "pamesh $cmd --help lists $n options, expected $listed:"$'\n'"$out"
  # The same help through `pamesh help CMD`, with -h, and before a bad option.
  run 0 help "$cmd" && [[ "$out" == "${help_text[$cmd]}" ]] || fail "pamesh help $cmd differs from --help"
  run 0 "$cmd" -h && [[ "$out" == "${help_text[$cmd]}" ]] || fail "pamesh $cmd -h differs from --help"
  run 0 "$cmd" --no-such-option --help
  # An unknown option: exit 2, naming the option and the command.
  run 2 "$cmd" --no-such-option && expect "$cmd: unknown option '--no-such-option'"
done
# The overview lists every command with its summary.
run 0 --help && for cmd in convert info rig quads subdivide simplify refit render demo; do
  grep -qE "^  $cmd +[a-z]" <<<"$out" || fail "pamesh --help has no summary line for $cmd"
done
run 2 help frobnicate && expect "unknown command 'frobnicate'"
# Values the help shows are the library's: numbers parse back as numbers.
for pair in "rig --angle" "rig --collapses" "refit --iterations" "refit --step" "refit --fit-rounds" \
  "quads --levels" "convert --slices"; do
  read -r cmd opt <<<"$pair"
  d=$(help_default "${help_text[$cmd]:-}" "$opt")
  [[ "$d" =~ ^[0-9]+(\.[0-9]+)?$ ]] || fail "pamesh $cmd --help: $opt's default '$d' is not a number"
done
slices_default=$(help_default "${help_text[convert]:-}" --slices)
# Flags: off by default (each flag changes a library default).
for pair in "convert --uniform-levels" "convert --no-fit" "quads --limit" "refit --move-poles" \
  "simplify --no-regions"; do
  read -r cmd opt <<<"$pair"
  [[ "$(help_default "${help_text[$cmd]:-}" "$opt")" == off ]] || fail "pamesh $cmd --help: $opt is not off by default"
done

# --- demo -------------------------------------------------------------------------
demo_out=""
if run 0 demo "$demo"; then
  demo_out=$out
  expect "wrote 19 files to"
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
# settings (the library's defaults, which `convert --help` shows) gives the
# same PAM as the demo.
if [[ -n "$demo_out" ]] &&
  run 0 convert "$demo/creature_input.obj" "$outdir/creature_again.obj" --slices "$slices_default" \
    --no-report; then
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
# The creature grown by scripted strokes (§6): head, tail, four legs, a
# mirrored pair of cloned legs and the cap where the horn was deleted.
if run 0 info "$demo/sculpted_creature.obj"; then
  expect "valid PAM"
  expect "poles: 9"
fi
if run 0 info "$demo/creature_pam.obj"; then
  expect "valid PAM"
  expect "poles: 6"
  # The skeleton file and the PAM describe the same skeleton.
  expect "skeleton nodes: $n_v "
  expect "skeleton arcs: $n_l"
fi
n_files=$( (find "$demo" -type f 2>/dev/null || true) | wc -l)
[[ $n_files -eq 19 ]] || fail "demo wrote $n_files files, expected 19"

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
  # The progress (plain lines here, stderr being a pipe): stage names and
  # percentages, ending at 100 %.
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
# Progress. Here stderr is a pipe, not a terminal: `auto` writes plain
# lines, one per stage (the stage, its percentage, its time), and no '\r'
# frame; `bar` forces the bar, `none` prints none.
small=(--resolution 24 --slices 30 --no-report)
if run 0 convert creature "$conv/lines.obj" "${small[@]}"; then
  [[ "$out" != *$'\r'* ]] || fail "convert wrote '\\r' progress frames to a pipe:"$'\n'"$out"
  for stage in "1/6 field" "2/6 embed" "3/6 front" "4/6 dual" "5/6 validate"; do
    grep -qE "^converting $stage +100%  [0-9.]+ s" <<<"$out" ||
      fail "no progress line for stage $stage:"$'\n'"$out"
  done
  run 0 convert creature "$conv/lines2.obj" "${small[@]}" --progress=lines &&
    [[ "$out" != *$'\r'* ]] && grep -q '^converting 1/6 field' <<<"$out" ||
    fail "convert --progress=lines:"$'\n'"$out"
fi
if run 0 convert creature "$conv/bar.obj" "${small[@]}" --progress bar; then
  [[ "$out" == *$'\r'"converting 1/6 field"* ]] || fail "convert --progress bar drew no bar:"$'\n'"$out"
fi
if run 0 convert creature "$conv/none.obj" "${small[@]}" --progress=none; then
  if grep -qF "converting" <<<"$out"; then fail "convert --progress=none printed progress:"$'\n'"$out"; fi
  expect "quality report:"
fi
run 2 convert creature "$conv/x.obj" --progress=sometimes && expect "'sometimes' is not auto, bar, lines or none"
# On a terminal (a pseudo-terminal through script(1), where available) auto draws the bar.
if command -v script >/dev/null && script -qec true /dev/null >/dev/null 2>&1; then
  tty_out=$(script -qec "$(printf '%q ' "$exe" convert creature "$conv/tty.obj" "${small[@]}")" /dev/null 2>&1 || true)
  [[ "$tty_out" == *$'\r'"converting 1/6 field"* ]] || fail "convert on a terminal drew no bar:"$'\n'"$tty_out"
else
  echo "check_cli: note: script(1) unavailable, the terminal progress bar was not checked" >&2
fi

# An output that cannot be written is found before any work: exit 1 at once,
# naming the file, with no progress line (nothing was built or converted)
# and no file left behind (the check creates nothing and truncates nothing).
unwritable() {
  expect "convert: cannot write '$1'"
  if grep -qF "converting" <<<"$out"; then fail "convert worked before refusing '$1':"$'\n'"$out"; fi
}
run 1 convert creature "$conv/no-such-dir/x.obj" --progress=lines && {
  unwritable "$conv/no-such-dir/x.obj"
  expect "No such file or directory"
}
touch "$conv/plain_file"
run 1 convert creature "$conv/x.obj" --progress=lines --skeleton "$conv/plain_file/skeleton.obj" &&
  unwritable "$conv/plain_file/skeleton.obj"
mkdir -p "$conv/folder.glb"
run 1 convert creature "$conv/x.obj" --progress=lines --gltf "$conv/folder.glb" && {
  unwritable "$conv/folder.glb"
  expect "is a directory"
}
# An existing output is neither truncated nor replaced when another output fails the check.
printf 'keep me\n' >"$conv/existing.obj"
run 1 convert creature "$conv/existing.obj" --progress=lines --gltf "$conv/no-such-dir/x.glb" &&
  unwritable "$conv/no-such-dir/x.glb"
[[ "$(cat "$conv/existing.obj")" == "keep me" ]] || fail "the write check changed an existing output"
[[ ! -e "$conv/x.obj" ]] || fail "a refused conversion wrote $conv/x.obj"
if compgen -G "$conv/.pamesh-write-check*" >/dev/null; then fail "the write check left a probe file"; fi
# A read-only folder (root may write anywhere, so only as another user).
if [[ $(id -u) -ne 0 ]]; then
  mkdir -p "$conv/read_only"
  chmod 555 "$conv/read_only"
  run 1 convert creature "$conv/read_only/x.obj" --progress=lines && {
    unwritable "$conv/read_only/x.obj"
    expect "Permission denied"
  }
  chmod 755 "$conv/read_only"
else
  echo "check_cli: note: running as root, the read-only folder case was not checked" >&2
fi
# The other commands check their outputs the same way, before reading the input.
run 1 subdivide "$outdir/does-not-exist.obj" "$conv/no-such-dir/x.obj" &&
  expect "subdivide: cannot write '$conv/no-such-dir/x.obj'"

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
run 2 convert creature "$conv/x.obj" --slices && expect "convert: --slices needs a value"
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

# --- rig and quads (§5) -----------------------------------------------------------
pam_in="$conv/creature.obj"
rq="$outdir/rig_quads"
rm -rf -- "$rq"
mkdir -p "$rq"
if [[ -s "$pam_in" ]]; then
  pam_triangles=$("$exe" info "$pam_in" | awk '/^triangles:/{print $2}')
  # The centre root: every tip of the creature (head, tail, 4 feet) is a leaf.
  if run 0 rig "$pam_in" "$rq/rig.glb"; then
    expect_value joints "[1-9][0-9]*"
    expect_value leaves 6
    expect "wrote the skinned glTF to $rq/rig.glb"
    [[ "$(head -c 4 "$rq/rig.glb" 2>/dev/null)" == "glTF" ]] || fail "rig.glb is not binary glTF"
    for key in '"skins"' '"inverseBindMatrices"' '"JOINTS_0"' '"WEIGHTS_0"'; do
      grep -qaF -- "$key" "$rq/rig.glb" || fail "rig.glb has no $key"
    done
    joints=$(grep -m1 -E '^joints:' <<<"$out" | awk '{print $2}')
    # A straighter threshold keeps more joints.
    if run 0 rig "$pam_in" "$rq/rig.gltf" --angle 179.5 --collapses 0; then
      more=$(grep -m1 -E '^joints:' <<<"$out" | awk '{print $2}')
      [[ $more -gt $joints ]] || fail "rig --angle 179.5 kept $more joints, the default $joints"
      grep -qF '"skins"' "$rq/rig.gltf" || fail "rig.gltf has no skin"
    fi
  fi
  # Rooted at a pole: that tip is the root, the other five are leaves.
  pole=$("$exe" info "$pam_in" | sed -n 's/^poles: [0-9]* (vertices \([0-9]*\).*/\1/p')
  if [[ -n "$pole" ]] && run 0 rig "$pam_in" "$rq/rig_pole.glb" --root "$pole"; then
    expect_value leaves 5
  fi
  # Quads: pole quadrangulation leaves fewer triangles, Catmull-Clark none;
  # the file has the faces the report counts.
  if run 0 quads "$pam_in" "$rq/quads0.obj" --levels 0; then
    t0=$(grep -m1 -E '^triangles:' <<<"$out" | awk '{print $2}')
    [[ -n "$pam_triangles" && $t0 -lt $pam_triangles ]] ||
      fail "quads --levels 0 left $t0 triangles of the PAM's $pam_triangles"
    f0=$(grep -m1 -E '^faces:' <<<"$out" | awk '{print $2}')
    [[ $(grep -c '^f ' "$rq/quads0.obj") -eq $f0 ]] || fail "quads0.obj does not have $f0 faces"
  fi
  if run 0 quads "$pam_in" "$rq/quads.obj"; then
    expect_value triangles 0
    f1=$(grep -m1 -E '^faces:' <<<"$out" | awk '{print $2}')
    expect_value quads "$f1"
    [[ $(grep -c '^f ' "$rq/quads.obj") -eq $f1 ]] || fail "quads.obj does not have $f1 faces"
    if grep -q '^f [0-9]* [0-9]* [0-9]*$' "$rq/quads.obj"; then fail "quads.obj has a triangle"; fi
    if run 0 quads "$pam_in" "$rq/quads2.off" --levels 2 --limit; then
      expect_value triangles 0
      expect_value faces $((4 * f1))
      expect "limit positions"
      [[ "$(head -n 1 "$rq/quads2.off")" == "OFF" ]] || fail "quads2.off is not OFF"
    fi
  fi
  if run 0 quads "$pam_in" "$rq/quads.ply" --levels 1; then
    grep -qF "element face $f1" "$rq/quads.ply" || fail "quads.ply does not have $f1 faces"
  fi
  # Usage errors (exit 2, nothing written) and failures (exit 1).
  run 2 rig "$pam_in" && expect "missing OUTPUT"
  run 2 rig && expect "missing FILE and OUTPUT"
  run 2 rig "$pam_in" "$rq/x.obj" && expect ".glb or .gltf"
  run 2 rig "$pam_in" "$rq/x.glb" --angle 0 && expect "(0, 180]"
  run 2 rig "$pam_in" "$rq/x.glb" --angle 181 && expect "(0, 180]"
  run 2 rig "$pam_in" "$rq/x.glb" --root x && expect "vertex id"
  run 2 rig "$pam_in" "$rq/x.glb" --collapses -1 && expect "--collapses"
  run 2 rig "$pam_in" "$rq/x.glb" --root && expect "needs a value"
  run 2 rig "$pam_in" "$rq/x.glb" --bogus && expect "unknown option '--bogus'"
  run 2 rig "$pam_in" "$rq/x.glb" extra && expect "extra"
  run 2 quads "$pam_in" "$rq/x.obj" --levels 5 && expect "0..4"
  run 2 quads "$pam_in" "$rq/x.obj" --limit --levels 0 && expect "--limit"
  run 2 quads "$pam_in" "$rq/x.stl" && expect ".obj, .ply or .off"
  run 2 quads "$pam_in" && expect "missing OUTPUT"
  run 1 rig "$pam_in" "$rq/x.glb" --root 99999999 && {
    expect "PAM_ERR_OUT_OF_RANGE"
    expect "root_vertex"
  }
  run 1 rig "$outdir/does-not-exist.obj" "$rq/x.glb" && expect "PAM_ERR_IO"
  run 1 quads "$pyramid" "$rq/x.obj" && expect "PAM_RULE_FACE_DEGREE"
  [[ ! -e "$rq/x.glb" && ! -e "$rq/x.obj" && ! -e "$rq/x.stl" ]] || fail "a refused rig or quads call wrote a file"
else
  fail "no converted creature to rig ($pam_in)"
fi

# --- subdivide, simplify and refit (§5) ---------------------------------------------
ed="$outdir/edit"
rm -rf -- "$ed"
mkdir -p "$ed"
source_mesh="$demo/creature_input.obj"  # the creature's triangle mesh, written by demo
# count NAME [TEXT]: the first number after "NAME:" in TEXT (default $out).
count() { grep -m1 -E "^ *$1:" <<<"${2-$out}" | sed -E 's/^[^:]*: *([0-9]+).*/\1/'; }
# vertex_line FILE ID: the OBJ "v" line of vertex ID (0-based).
vertex_line() { grep '^v ' "$1" | sed -n "$(($2 + 1))p"; }
if [[ -s "$pam_in" && -s "$source_mesh" ]]; then
  info_in=$("$exe" info "$pam_in")
  f0=$(count faces "$info_in")
  v0=$(count vertices "$info_in")
  n0=$(count "skeleton nodes" "$info_in")
  a0=$(count "skeleton arcs" "$info_in")
  j0=$(grep -m1 '^skeleton nodes:' <<<"$info_in" | sed -E 's/.* ([0-9]+) junctions.*/\1/')
  pole=$(sed -n 's/^poles: [0-9]* (vertices \([0-9]*\).*/\1/p' <<<"$info_in")

  # Polar subdivision: 4x the faces per level, a new loop node in every arc
  # (arcs double, nodes gain one per arc), the same poles and junctions.
  if run 0 subdivide "$pam_in" "$ed/sub.obj"; then
    expect "subdivided $pam_in (1 level of polar subdivision)"
    expect_value faces "$f0 -> $((4 * f0))"
    expect_value vertices "$v0 -> [0-9]+"
    expect_value "skeleton nodes" "$n0 -> $((n0 + a0)) \(poles 6 -> 6, junctions $j0 -> $j0\)"
    expect_value "skeleton arcs" "$a0 -> $((2 * a0))"
    expect "skeleton topology kept"
    expect "wrote $ed/sub.obj"
    if run 0 info "$ed/sub.obj"; then
      expect "valid PAM"
      expect_value faces $((4 * f0))
      expect_value poles "6 .*"
      expect_value "skeleton nodes" "$((n0 + a0))"
    fi
  fi
  if run 0 subdivide "$pam_in" "$ed/sub2.ply" --levels 2 --gltf "$ed/sub2.glb"; then
    expect "2 levels of polar subdivision"
    expect_value faces "$f0 -> $((16 * f0))"
    expect "wrote glTF to $ed/sub2.glb"
    grep -qF "element face $((16 * f0))" "$ed/sub2.ply" || fail "sub2.ply does not have $((16 * f0)) faces"
    [[ "$(head -c 4 "$ed/sub2.glb" 2>/dev/null)" == "glTF" ]] || fail "subdivide --gltf wrote no binary glTF"
  fi

  # Simplification: at or below the face target, no pole lost, a valid PAM.
  target=$((f0 / 2))
  if run 0 simplify "$pam_in" "$ed/simple.obj" --faces "$target"; then
    expect "target: at most $target faces; regions and co-regions"
    f1=$(grep -m1 -E '^faces:' <<<"$out" | sed -E 's/.*-> ([0-9]+)$/\1/')
    [[ -n "$f1" && $f1 -le $target && $f1 -gt 0 ]] || fail "simplify --faces $target left $f1 faces"
    expect_value faces "$f0 -> $f1"
    expect_value contractions "[1-9][0-9]*"
    expect_value "skeleton nodes" "$n0 -> [0-9]+ \(poles 6 -> 6,"
    if run 0 info "$ed/simple.obj"; then
      expect "valid PAM"
      expect_value faces "$f1"
      expect_value poles "6 .*"
    fi
  fi
  if run 0 simplify "$pam_in" "$ed/simple3.off" --removals 3; then
    expect_value contractions 3
    f3=$(grep -m1 -E '^faces:' <<<"$out" | sed -E 's/.*-> ([0-9]+)$/\1/')
    [[ -n "$f3" && $f3 -lt $f0 ]] || fail "simplify --removals 3 left $f3 of $f0 faces"
    [[ "$(head -n 1 "$ed/simple3.off")" == "OFF" ]] || fail "simple3.off is not OFF"
  fi
  # Co-regions only: their ribs collapse, every rib loop (skeleton node) stays.
  if run 0 simplify "$pam_in" "$ed/corings.obj" --no-regions --removals 2; then
    expect "co-regions only"
    expect_value contractions 2
    expect_value "skeleton nodes" "$n0 -> $n0"
  fi
  # Regions only: each contraction merges two loops, one node fewer.
  if run 0 simplify "$pam_in" "$ed/rings.obj" --no-coregions --removals 2; then
    expect "regions only"
    expect_value "skeleton nodes" "$n0 -> $((n0 - 2))"
  fi
  # An unreachable target: as far as the PAM allows, and said so.
  if run 0 simplify "$pam_in" "$ed/least.obj" --faces 1; then
    expect "note: "
    expect "above the target of 1"
    expect_value "skeleton nodes" "$n0 -> [0-9]+ \(poles 6 -> 6, junctions $j0 -> $j0\)"
    run 0 info "$ed/least.obj" && expect "valid PAM"
  fi

  # Refit against the creature's triangle mesh: every free vertex moves,
  # poles stay bit for bit unless --move-poles, connectivity is untouched.
  if run 0 refit "$pam_in" "$source_mesh" "$ed/refit.obj"; then
    src_v=$(grep -c '^v ' "$source_mesh")
    src_f=$(grep -c '^f ' "$source_mesh")
    expect "refitted $pam_in to $source_mesh ($src_v vertices, $src_f triangles)"
    # The defaults the help shows are the ones the library used.
    expect_value iterations "$(help_default "${help_text[refit]:-}" --iterations)"
    expect_value step "$(help_default "${help_text[refit]:-}" --step)"
    expect_value "fit rounds" "$(help_default "${help_text[refit]:-}" --fit-rounds)"
    expect_value poles kept
    moved=$(count "vertices moved")
    [[ -n "$moved" && $moved -gt $((v0 / 2)) && $moved -le $((v0 - 6)) ]] ||
      fail "refit moved $moved of $v0 vertices (6 poles kept)"
    expect_value "vertices moved" "$moved of $v0"
    expect_value "largest move" "[0-9.]+ % of the source's bounding-box diagonal"
    [[ -n "$pole" && "$(vertex_line "$ed/refit.obj" "$pole")" == "$(vertex_line "$pam_in" "$pole")" ]] ||
      fail "refit moved pole $pole"
    cmp -s <(grep '^f ' "$ed/refit.obj") <(grep '^f ' "$pam_in") || fail "refit changed the faces"
    cmp -s "$ed/refit.obj" "$pam_in" && fail "refit wrote the input unchanged"
    run 0 info "$ed/refit.obj" && expect "valid PAM"
  fi
  if run 0 refit "$pam_in" "$source_mesh" "$ed/refit_poles.ply" --move-poles --iterations 2 --step 0.25 \
    --fit-rounds 0 --gltf "$ed/refit.gltf"; then
    expect_value iterations 2
    expect_value step 0.25
    expect_value "fit rounds" 0
    expect_value poles moved
    expect_value "vertices moved" "$v0 of $v0"
    grep -qF '"asset"' "$ed/refit.gltf" || fail "refit --gltf wrote no text glTF"
  fi
  # A simplified PAM back onto the PAM it came from (quads, split into
  # triangles as the source).
  if [[ -s "$ed/simple.obj" ]] && run 0 refit "$ed/simple.obj" "$pam_in" "$ed/refit_simple.obj"; then
    expect "($v0 vertices, $((2 * f0 - $(count triangles "$info_in"))) triangles)"
    run 0 info "$ed/refit_simple.obj" && expect "valid PAM"
  fi

  # Usage errors: exit 2, a message naming the problem, nothing written.
  run 2 subdivide && expect "missing FILE and OUTPUT"
  run 2 subdivide "$pam_in" && expect "missing OUTPUT"
  run 2 subdivide "$pam_in" "$ed/x.obj" extra && expect "got also 'extra'"
  run 2 subdivide "$pam_in" "$ed/x.obj" --levels 7 && expect "'7' is not a level count 1..6"
  run 2 subdivide "$pam_in" "$ed/x.obj" --levels 0 && expect "1..6"
  run 2 subdivide "$pam_in" "$ed/x.obj" --levels two && expect "--levels: 'two'"
  run 2 subdivide "$pam_in" "$ed/x.obj" --levels && expect "--levels needs a value"
  run 2 subdivide "$pam_in" "$ed/x.obj" --bogus && expect "subdivide: unknown option '--bogus'"
  run 2 subdivide "$pam_in" "$ed/x.stl" && expect "OUTPUT must end in .obj, .ply or .off"
  run 2 subdivide "$pam_in" "$ed/x.obj" --gltf "$ed/x.png" && expect ".glb or .gltf"
  run 2 simplify "$pam_in" "$ed/x.obj" --faces 0 && expect "--faces: '0' is not a positive face count"
  run 2 simplify "$pam_in" "$ed/x.obj" --faces -5 && expect "--faces: '-5'"
  run 2 simplify "$pam_in" "$ed/x.obj" --faces 1e3 && expect "--faces: '1e3'"
  run 2 simplify "$pam_in" "$ed/x.obj" --removals many && expect "--removals: 'many'"
  run 2 simplify "$pam_in" "$ed/x.obj" --faces 100 --removals 3 && expect "not both"
  run 2 simplify "$pam_in" "$ed/x.obj" --no-regions --no-coregions && expect "nothing to contract"
  run 2 simplify "$pam_in" "$ed/x.obj" --faces && expect "--faces needs a value"
  run 2 simplify "$pam_in" "$ed/x.obj" --no-poles && expect "simplify: unknown option '--no-poles'"
  run 2 simplify "$pam_in" && expect "missing OUTPUT"
  run 2 refit "$pam_in" "$ed/x.obj" && expect "refit: missing OUTPUT"
  run 2 refit "$pam_in" && expect "refit: missing SOURCE and OUTPUT"
  run 2 refit "$pam_in" "$source_mesh" "$ed/x.obj" more && expect "got also 'more'"
  run 2 refit "$pam_in" "$source_mesh" "$ed/x.obj" --step 0 && expect "--step: '0' is not a step in (0, 1]"
  run 2 refit "$pam_in" "$source_mesh" "$ed/x.obj" --step 1.5 && expect "(0, 1]"
  run 2 refit "$pam_in" "$source_mesh" "$ed/x.obj" --step half && expect "--step: 'half'"
  run 2 refit "$pam_in" "$source_mesh" "$ed/x.obj" --iterations -1 && expect "--iterations: '-1'"
  run 2 refit "$pam_in" "$source_mesh" "$ed/x.obj" --fit-rounds 10001 && expect "0..10000"
  run 2 refit "$pam_in" "$source_mesh" "$ed/x.obj" --iterations && expect "--iterations needs a value"
  run 2 refit "$pam_in" "$source_mesh" "$ed/x.obj" --keep-poles && expect "refit: unknown option '--keep-poles'"
  run 2 refit "$pam_in" "$source_mesh" "$ed/x.glb" && expect "OUTPUT must end in .obj, .ply or .off"
  # Failures: exit 1 with the reason, naming the file.
  run 1 subdivide "$outdir/does-not-exist.obj" "$ed/x.obj" && {
    expect "does-not-exist.obj"
    expect "PAM_ERR_IO"
  }
  run 1 simplify "$outdir/does-not-exist.obj" "$ed/x.obj" && expect "PAM_ERR_IO"
  run 1 subdivide "$pyramid" "$ed/x.obj" && expect "PAM_RULE_FACE_DEGREE"
  run 1 simplify "$pyramid" "$ed/x.obj" && expect "PAM_RULE_FACE_DEGREE"
  run 1 refit "$outdir/does-not-exist.obj" "$source_mesh" "$ed/x.obj" && expect "PAM_ERR_IO"
  run 1 refit "$pam_in" "$outdir/does-not-exist.obj" "$ed/x.obj" && {
    expect "refit: the source mesh: "
    expect "cannot read '$outdir/does-not-exist.obj'"
    expect "no such file"
  }
  run 1 refit "$pam_in" "$outdir/mesh.unknown" "$ed/x.obj" && expect "unsupported extension '.unknown'"
  run 1 refit "$pam_in" "$open_mesh" "$ed/x.obj" && {
    expect "PAM_ERR_INVALID_MESH"
    expect "the mesh is open"
  }
  bad_source="$ed/bad_source.obj"
  printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n' >"$bad_source"
  run 1 refit "$pam_in" "$bad_source" "$ed/x.obj" && expect "(line 4): face refers to vertex 4 but 3 vertices precede it"
  printf 'v 0 0 0\nv 1 zero 0\n' >"$bad_source"
  run 1 refit "$pam_in" "$bad_source" "$ed/x.obj" && expect "(line 2): bad coordinate 'zero'"
  bad_ply="$ed/bad_source.ply"
  printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n' >"$bad_ply"
  run 1 refit "$pam_in" "$bad_ply" "$ed/x.obj" && expect "face 0 has a bad vertex index"
  [[ ! -e "$ed/x.obj" && ! -e "$ed/x.stl" && ! -e "$ed/x.glb" && ! -e "$ed/x.png" ]] ||
    fail "a refused subdivide, simplify or refit call wrote a file"
else
  fail "no converted creature ($pam_in) or creature triangle mesh ($source_mesh) to edit"
fi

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
