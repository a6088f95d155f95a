#!/usr/bin/env bash
# Configures and builds periskin (Release, 2 parallel jobs) into ./build.
set -euo pipefail
cd "$(dirname "$0")/../.."
launcher=()
# ccache, when installed, makes rebuilds (and builds of several checkouts) fast.
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${launcher[@]}"
cmake --build build -j"${PERISKIN_JOBS:-2}"
