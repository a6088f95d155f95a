#!/usr/bin/env bash
# Fresh Debian 12 machine -> the main job: the paper's single-taxel Monte Carlo (Figs 2-3)
# run headless, with its plots; prints where the results are.
set -euo pipefail
cd "$(dirname "$0")/../.."
tools/setup/install-deps.sh
tools/setup/build.sh
./build/bin/periskin run worlds/single_taxel_montecarlo.yaml --out out/single_taxel_montecarlo
