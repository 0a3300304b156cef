#!/usr/bin/env bash
# Sets vbix up and runs every test (ctest).
#   ./test.sh             the release build
#   ./test.sh --sanitize  the whole suite under AddressSanitizer and UBSan
set -euo pipefail
cd "$(dirname "$0")"
dir=$(./setup.sh "$@" | tail -n 1)
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
cd "$dir"
ctest --output-on-failure -j "$(nproc)"
