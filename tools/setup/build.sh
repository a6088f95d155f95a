#!/usr/bin/env bash
# Configures and builds periskin (Release, 2 parallel jobs) into ./build.
set -euo pipefail
cd "$(dirname "$0")/../.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"${PERISKIN_JOBS:-2}"
