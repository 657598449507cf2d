#!/usr/bin/env bash
# Regenerates the figures of the user manual (doc/Mesh_parameterization/fig/) with the unwrap
# tool, from the meshes in data/:
#   bash doc/Mesh_parameterization/make_figures.sh [path/to/unwrap]
# (default: build/tools/unwrap/unwrap; `cmake --build build --target unwrap` builds it).
# The meshes are small ones so that the pictures stay small files.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
unwrap=${1:-$root/build/tools/unwrap/unwrap}
data=$root/data
fig=$root/doc/Mesh_parameterization/fig
if [ ! -x "$unwrap" ]; then
  echo "make_figures.sh: no unwrap tool at $unwrap; build it or give its path" >&2
  exit 1
fi
mkdir -p "$fig"

# a figure of a valid map: the tool must succeed
valid() { "$unwrap" --quiet "$@"; }
# a figure of a map the judge refuses: the tool must exit with 5 (map not valid)
invalid() {
  local status=0
  "$unwrap" --quiet "$@" || status=$?
  if [ "$status" -ne 5 ]; then
    echo "make_figures.sh: expected an invalid map (exit 5), got exit $status: $*" >&2
    exit 1
  fi
}

valid --method mvc --border circle --svg "$fig/nefertiti_mvc_circle.svg" "$data/nefertiti.off"
valid --method lscm --svg "$fig/nefertiti_lscm.svg" "$data/nefertiti.off"
valid --method mips --svg "$fig/nefertiti_mips.svg" "$data/nefertiti.off"
valid --method abf++ --svg "$fig/nefertiti_abfpp.svg" "$data/nefertiti.off"
valid --method abf++ --cut tree --svg "$fig/double_torus_cut_abfpp.svg" \
      --png "$fig/double_torus_cut_abfpp_views.png" "$data/double-torus-example.off"
invalid --method lscm --cut tree --svg "$fig/double_torus_lscm_invalid.svg" \
        "$data/double-torus-example.off"
du -ch "$fig"/* | tail -n 1
