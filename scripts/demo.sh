#!/usr/bin/env bash
# The main job on the built-in examples: installs what is missing, builds,
# then `pamesh demo` builds the Figure 4 PAMs, validates them, prints their
# skeletons and writes OBJ and glTF files into ./pamesh-demo (or $1).
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$REPO/scripts/setup.sh"
OUT="${1:-$REPO/pamesh-demo}"
"$BUILD/bin/pamesh" demo "$OUT"
