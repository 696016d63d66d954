#!/usr/bin/env bash
# The layering check (run by ctest as `layering`): every project include of a
# library or program file must point to its own layer or one below it, and the
# graph of includes between folders must have no cycle.
# Usage: scripts/check-layers.sh [REPO_ROOT]
set -euo pipefail
cd "${1:-$(dirname "$0")/..}"

# The layers, lowest first (CMakeLists.txt states the same order).
layers="lib/core materials elements integrators contact lib/model lib/ground lib/analysis
        lib/recorders lib/scene lib/studies lib/io lib/batch apps/models apps/cli apps"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
git ls-files '*.hpp' '*.cpp' | grep -E '^(lib|materials|elements|integrators|contact|apps)/' \
  | xargs grep -Hn '^#include "' | sed -E 's/^([^:]+):([0-9]+):#include "([^"]+)".*/\1 \2 \3/' > "$work/includes"

# For each include: the layers (longest matching prefix) of the file and of its target.
awk -v layers="$layers" -v edges="$work/edges" '
  BEGIN { n = split(layers, L, /[ \n]+/) }
  function layer(path,   i, best, len) {
    best = 0; len = 0
    for (i = 1; i <= n; i++)
      if (index(path, L[i] "/") == 1 && length(L[i]) > len) { best = i; len = length(L[i]) }
    return best
  }
  {
    from = layer($1); to = layer($3)
    if (from == 0 || to == 0) next
    if (to > from) {
      printf "check-layers: %s:%s includes \"%s\" (layer %s), above its own layer %s\n", $1, $2, $3, L[to], L[from]
      bad = 1
    }
    if (to != from) print L[from], L[to] > edges
  }
  END { exit bad }' "$work/includes" || status=1

# A cycle between folders (tsort reports it on stderr).
touch "$work/edges"
sort -u "$work/edges" | tsort > /dev/null 2> "$work/loop" || true
if [ -s "$work/loop" ]; then
  echo "check-layers: the includes between folders form a cycle:"
  cat "$work/loop"
  status=1
fi
if [ "${status:-0}" -eq 0 ]; then
  echo "check-layers: $(wc -l < "$work/includes") includes in $(echo $layers | wc -w) layers, every one points down"
fi
exit "${status:-0}"
