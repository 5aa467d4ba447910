#!/usr/bin/env bash
# Shared set-up of run.sh and test.sh: install missing Debian packages, configure and
# build Release into build/. Idempotent; fast when nothing changed.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${RISER_BUILD_DIR:-$ROOT/build}"

PACKAGES=(
  build-essential cmake pkg-config
  libeigen3-dev libfftw3-dev libhdf5-dev libgsl-dev libyaml-cpp-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev libspdlog-dev libfmt-dev librandom123-dev nlohmann-json3-dev
  python3 python3-numpy python3-matplotlib python3-h5py hdf5-tools
  slurm-wlm munge   # the localhost Slurm test of riser sweep --emit-slurm
  clang libclang-rt-14-dev libomp-14-dev llvm-14   # ./test.sh --sanitize: ASan/UBSan, libFuzzer, symbolizer
)
# The ParaView tests (label paraview) need ParaView and, without a display, Xvfb; CI asks for
# them (.ci/run sets RISER_WITH_PARAVIEW=1), elsewhere they skip when ParaView is absent.
if [[ ${RISER_WITH_PARAVIEW:-0} == 1 ]]; then
  PACKAGES+=(python3-paraview xvfb)
fi

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  if [[ $(id -u) -eq 0 ]]; then
    echo "setup: installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  elif command -v sudo >/dev/null && sudo -n true 2>/dev/null; then
    echo "setup: installing ${missing[*]}"
    sudo apt-get update -qq
    sudo DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  else
    echo "setup: missing Debian packages. Run:" >&2
    echo "  sudo apt-get install ${missing[*]}" >&2
    exit 1
  fi
fi

JOBS="${RISER_JOBS:-$(nproc)}"
# RISER_CMAKE_ARGS: extra configure options of this build directory (test.sh --sanitize).
read -ra CMAKE_ARGS <<<"${RISER_CMAKE_ARGS:-}"
if [[ ! -f "$BUILD_DIR/CMakeCache.txt" ]]; then
  cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release "${CMAKE_ARGS[@]}" >/dev/null
fi
cmake --build "$BUILD_DIR" -j "$JOBS" "$@"
