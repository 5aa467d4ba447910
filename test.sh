#!/usr/bin/env bash
# ./test.sh [ctest options...]
# Installs what is missing, builds everything, runs the whole CTest suite (fast and
# long labels) and exits non-zero on any failure.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
"$ROOT/scripts/setup.sh"
cd "$ROOT/build"
# ctest runs tests side by side on the same cores: OpenMP threads that spin at barriers
# would then steal each other's time (measured: 4x slower), so let them sleep instead.
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
ctest --output-on-failure -j "${RISER_JOBS:-$(nproc)}" "$@"
