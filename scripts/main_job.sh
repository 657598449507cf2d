#!/usr/bin/env bash
# The main job: install what is missing, configure, build the unwrap tool and unwrap the bundled
# default mesh (data/nefertiti.off) into a textured OBJ, an SVG of the layout and a JSON report.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build --target unwrap -j"$(nproc)"
./build/tools/unwrap/unwrap data/nefertiti.off --output-dir out "$@"
