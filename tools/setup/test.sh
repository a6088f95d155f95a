#!/usr/bin/env bash
# Fresh Debian 12 machine -> the whole test suite (unit, integration and slow end-to-end
# tests; `ctest -L unit` alone for the fast ones). Fails when any test fails.
set -euo pipefail
cd "$(dirname "$0")/../.."
tools/setup/install-deps.sh
tools/setup/build.sh
ctest --test-dir build --output-on-failure -j"${PERISKIN_JOBS:-2}" --timeout 900
