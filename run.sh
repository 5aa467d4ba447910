#!/usr/bin/env bash
# ./run.sh [CONFIG] [riser run options...]
# Installs what is missing, builds, runs CONFIG (default inputs/quickstart.yaml) and its
# post-processing, and prints where the results are.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
"$ROOT/scripts/setup.sh" --target riser
CONFIG="${1:-$ROOT/inputs/quickstart.yaml}"
shift || true
name="$(basename "${CONFIG%.*}")"
OUT="${RISER_OUT:-$ROOT/runs/$name}"
"$ROOT/build/app/riser" run "$CONFIG" --out "$OUT" --overwrite "$@"
echo
echo "Results: $OUT (run.h5, run.xmf for ParaView, run.log, post/ with figures and summary.json)"
