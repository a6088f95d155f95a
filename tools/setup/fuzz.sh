#!/usr/bin/env bash
# Builds the libFuzzer targets of the YARP wire library with clang (build-fuzz/) and runs
# each for a bounded time (FUZZ_SECONDS, default 30). Fails on any crash, leak or hang.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds="${FUZZ_SECONDS:-30}"
CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPERISKIN_FUZZ=ON -DPERISKIN_BUILD_TESTS=OFF > /dev/null
targets=(bottle_decoder handshake_decoder text_parser)
cmake --build build-fuzz -j"${PERISKIN_JOBS:-2}" \
  --target "${targets[@]/#/yarp_fuzz_}"
for t in "${targets[@]}"; do
  mkdir -p "build-fuzz/corpus/$t"
  echo "fuzzing $t for ${seconds} s"
  "build-fuzz/bin/yarp_fuzz_$t" -max_total_time="$seconds" -max_len=4096 -timeout=10 \
    -print_final_stats=1 "build-fuzz/corpus/$t" 2>&1 | tail -n 3
  # PIPESTATUS: the fuzzer's exit code, not tail's.
  [ "${PIPESTATUS[0]}" -eq 0 ] || { echo "fuzzer $t failed"; exit 1; }
done
