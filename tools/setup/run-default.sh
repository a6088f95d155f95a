#!/usr/bin/env bash
# Fresh Debian 12 machine -> the default world run headless, results printed.
set -euo pipefail
cd "$(dirname "$0")/../.."
tools/setup/install-deps.sh
tools/setup/build.sh
./build/bin/periskin run worlds/drop.yaml --out out/drop
