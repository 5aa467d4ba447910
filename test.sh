#!/usr/bin/env bash
# ./test.sh [--sanitize] [ctest options...]
# Installs what is missing, builds everything, runs the whole CTest suite (fast and
# long labels) and exits non-zero on any failure.
# --sanitize: instead, the fast labels and the fuzz label (60 + 20 s of libFuzzer) under
# AddressSanitizer + UndefinedBehaviorSanitizer, built with clang in build-asan/; the first
# sanitizer report fails its test.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
if [[ "${1:-}" == "--sanitize" ]]; then
  shift
  export RISER_BUILD_DIR="$ROOT/build-asan"
  export RISER_CMAKE_ARGS="-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DRISER_FUZZ=ON -DRISER_BUILD_BENCH=OFF"
  # Stop at the first report (also set at compile time: -fno-sanitize-recover=all), with
  # leak checking and symbolised stacks; the riser processes the tests start inherit these.
  export ASAN_OPTIONS="${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1:strict_init_order=1}"
  export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$ROOT/tests/lsan.supp:print_suppressions=0}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
  export ASAN_SYMBOLIZER_PATH="${ASAN_SYMBOLIZER_PATH:-/usr/lib/llvm-14/bin/llvm-symbolizer}"
  set -- -LE long "$@"
fi
"$ROOT/scripts/setup.sh"
cd "${RISER_BUILD_DIR:-$ROOT/build}"
# ctest runs tests side by side on the same cores: OpenMP threads that spin at barriers
# would then steal each other's time (measured: 4x slower), so let them sleep instead.
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
ctest --output-on-failure -j "${RISER_JOBS:-$(nproc)}" "$@"
