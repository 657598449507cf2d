#!/usr/bin/env bash
# The tests: install what is missing, configure, build everything and run the whole suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DMESH_PARAMETERIZATION_BUILD_TESTS=ON -DMESH_PARAMETERIZATION_BUILD_EXAMPLES=ON >/dev/null
# ccache only costs here: a fresh clone starts with an empty cache, and with the precompiled
# headers a miss costs a preprocessing pass more (results.md); CCACHE_DISABLE=0 keeps it
CCACHE_DISABLE="${CCACHE_DISABLE:-1}" cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)"
