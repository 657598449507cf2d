#!/usr/bin/env bash
# The whole `unwrap --atlas` process (read, segment, map every chart, pack, judge, write the OBJ)
# on the closed meshes of the shared set and on a closed mesh of about 1M faces (igea.off
# Loop-subdivided once by CGAL's Subdivision_method_3, through cgal_smp_unwrap: 1.07M faces; spot.obj
# subdivided three times, as this script did before, has only 375K): wall-clock
# time (best of REPS runs), and from the JSON report the charts (of the segmentation and of the
# atlas), the packing's utilization at 1024 texels with a 2-texel gutter, the L2 stretch of the
# whole atlas at its one texel density, and the judge's overlapping face pairs and flipped faces.
#
#   benchmark/Mesh_parameterization/atlas.sh [BUILD_DIR [REPS]]
#   MP_ATLAS_MESHES="bunny.off kitten.obj" MP_ATLAS_OPTIONS="--packing tetris" atlas.sh build 1
#
# BUILD_DIR is a build with -DMESH_PARAMETERIZATION_BUILD_BENCHMARKS=ON (unwrap and
# cgal_smp_unwrap built); MP_ATLAS_LARGE=0 leaves out the 1M-face mesh.
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
reps=${2:-3}
root=$(cd "$(dirname "$0")/../.." && pwd)
meshes=${MP_SHARED_MESHES:-$root/../shared/data/meshes}
unwrap=$build/tools/unwrap/unwrap
cgal=$build/benchmark/Mesh_parameterization/cgal_smp_unwrap
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

files=()
for m in ${MP_ATLAS_MESHES:-bunny.off cow.off spot.obj kitten.obj igea.off}; do files+=("$meshes/$m"); done
if [ "${MP_ATLAS_LARGE:-1}" != 0 ] && [ -x "$cgal" ]; then
  "$cgal" --loop-subdivide 1 "$meshes/igea.off" "$work/igea_1m.off"
  files+=("$work/igea_1m.off")
fi

echo "| mesh | faces | seconds | charts (segmentation) | utilization | L2 stretch | overlapping pairs | flipped | status |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---|"
for f in "${files[@]}"; do
  best=""
  for ((i = 0; i < reps; ++i)); do
    t0=$(date +%s%N)
    # shellcheck disable=SC2086
    "$unwrap" -q --atlas ${MP_ATLAS_OPTIONS:-} -o "$work/atlas.obj" --report "$work/report.json" "$f" \
      > /dev/null 2> "$work/stderr" || true
    t1=$(date +%s%N)
    t=$(echo "scale=3; ($t1 - $t0) / 1000000000" | bc)
    if [ -z "$best" ] || [ "$(echo "$t < $best" | bc)" = 1 ]; then best=$t; fi
  done
  if [ ! -s "$work/report.json" ]; then
    echo "| $(basename "$f") | | $best | | | | | | FAILED: $(tail -1 "$work/stderr") |"
    continue
  fi
  python3 - "$work/report.json" "$(basename "$f")" "$best" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
a, v = r["atlas"], r["validity"]
print(f"| {sys.argv[2]} | {r['input']['faces']} | {sys.argv[3]} | {a['number_of_charts']} ({a['segmentation_charts']}) "
      f"| {a['packing']['utilization']:.3f} | {a['l2_stretch']:.4f} | {v.get('overlapping_face_pairs')} "
      f"| {v.get('flipped_faces')} | {r['status']} |")
PY
  rm -f "$work/report.json"
done
