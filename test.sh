#!/usr/bin/env bash
# ./test.sh [ctest options...]
# Installs what is missing, builds everything, runs the whole CTest suite (fast and
# long labels) and exits non-zero on any failure.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
"$ROOT/scripts/setup.sh"
cd "$ROOT/build"
ctest --output-on-failure -j "${RISER_JOBS:-$(nproc)}" "$@"
