#!/usr/bin/env bash
# `cmake --install` into a temporary prefix gives a working tiltsim and CMake package: the
# installed binary runs the installed scenarios from anywhere, and examples/consumer builds
# against the prefix with find_package(tiltsim 0.2 REQUIRED) and runs (installed_checks.sh).
# Run by CTest as tests/install/install_test.sh <path-to-tiltsim> <build-dir> <c++-compiler>.
set -u
if [[ $# -ne 3 ]]; then
  echo "usage: $0 <path-to-tiltsim> <build-dir> <c++-compiler>" >&2
  exit 2
fi
TILTSIM=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
BUILD=$2
CXX=$3
source "$(dirname "$0")/../support/lib.sh"
source "$(dirname "$0")/installed_checks.sh"

reference_run "$TILTSIM"
PREFIX=$WORK/prefix
expect_exit "cmake --install into a temporary prefix" 0 cmake --install "$BUILD" --prefix "$PREFIX"
[[ $code -eq 0 ]] || fatal "cmake --install failed: $(head -c 300 "$WORK/err")"
for f in bin/tiltsim include/tiltsim/core/version.hpp include/tiltsim/sim/simulation.hpp \
  share/tiltsim/configs/vehicle.yaml share/tiltsim/scenarios/paper_pitch18.yaml \
  share/tiltsim/docs/cli.md share/tiltsim/LICENSE share/bash-completion/completions/tiltsim; do
  check "installs $f" [ -f "$PREFIX/$f" ]
done
check "installs the static library and the CMake package" \
  bash -c 'ls "$1"/lib*/libtiltsim_core.a "$1"/lib*/cmake/tiltsim/tiltsimConfig{,Version}.cmake \
             "$1"/lib*/cmake/tiltsim/tiltsimTargets.cmake >/dev/null' _ "$PREFIX"
check "installs no private header (src/)" [ ! -e "$PREFIX/include/tiltsim/config/yaml_reader.hpp" ]
expect_in "the installed version header is generated from the project version" \
  "$PREFIX/include/tiltsim/core/version.hpp" "kVersion = \"$VERSION\""
check_installed_run "$PREFIX"
check_consumer "$PREFIX" "$CXX"
finish
