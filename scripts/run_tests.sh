#!/usr/bin/env bash
# The tests: install what is missing, configure, build everything and run the whole suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DMESH_PARAMETERIZATION_BUILD_TESTS=ON -DMESH_PARAMETERIZATION_BUILD_EXAMPLES=ON >/dev/null
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)"
