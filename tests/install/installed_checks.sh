# Sourced by tests/install/install_test.sh and deb_test.sh (after tests/support/lib.sh): checks of
# an installed tiltsim under a prefix (a `cmake --install` prefix, or usr/ of an extracted .deb).
#   reference_run TILTSIM      the in-tree run of scenarios/paper_pitch18.yaml into $WORK/ref.csv
#   check_installed_run PREFIX  PREFIX/bin/tiltsim runs the installed paper_pitch18.yaml from an
#                               unrelated directory (its relative vehicle and gains paths resolve
#                               there) and writes the same CSV bytes as the in-tree run
#   check_consumer PREFIX CXX  examples/consumer configures (find_package(tiltsim 0.2)) and builds
#                               against PREFIX with compiler CXX, and runs the installed scenario
#                               from an unrelated directory: one line, tiltsim's version, as many
#                               rows and the same final position as the in-tree CSV
SCENARIO=share/tiltsim/scenarios/paper_pitch18.yaml
# The version's one source: project(tiltsim VERSION ...) in CMakeLists.txt.
VERSION=$(sed -n 's/^project(tiltsim VERSION \([0-9.]*\).*/\1/p' "$ROOT/CMakeLists.txt")

reference_run() {
  (cd "$ROOT" && "$1" run scenarios/paper_pitch18.yaml -q -o "$WORK/ref.csv") ||
    fatal "the in-tree run of scenarios/paper_pitch18.yaml failed"
}

check_installed_run() {
  local prefix=$1 away
  away=$(mktemp -d "$WORK/away.XXXXXX")
  check "$prefix/bin/tiltsim --version is tiltsim $VERSION" \
    [ "$("$prefix/bin/tiltsim" --version)" = "tiltsim $VERSION" ]
  expect_exit "the installed tiltsim runs the installed scenario from an unrelated directory" 0 \
    bash -c 'cd "$1" && "$2/bin/tiltsim" run "$2/$3" -q -o run.csv' _ "$away" "$prefix" "$SCENARIO"
  check "its CSV is byte-identical to the in-tree run's" cmp "$WORK/ref.csv" "$away/run.csv"
}

check_consumer() {
  local prefix=$1 cxx=$2 build away want
  build=$(mktemp -d "$WORK/consumer.XXXXXX")
  away=$(mktemp -d "$WORK/away.XXXXXX")
  expect_exit "examples/consumer configures against $prefix (find_package(tiltsim 0.2))" 0 \
    cmake -S "$ROOT/examples/consumer" -B "$build" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
  [[ $code -eq 0 ]] || return
  expect_in "it found tiltsim $VERSION under $prefix" "$build/CMakeCache.txt" \
    "tiltsim_DIR:PATH=$prefix/"
  expect_exit "examples/consumer builds (tiltsim::core)" 0 cmake --build "$build"
  [[ $code -eq 0 ]] || return
  expect_exit "the consumer runs the installed scenario from an unrelated directory" 0 \
    bash -c 'cd "$1" && "$2/consumer" "$3/$4"' _ "$away" "$build" "$prefix" "$SCENARIO"
  want=$(awk -F, -v v="$VERSION" 'END { printf "consumer: tiltsim %s: %d rows to t = %.3f s, final p_WB = [%.4f, %.4f, %.4f] m", v, NR - 1, $1, $2, $3, $4 }' "$WORK/ref.csv")
  check "it prints the version, the row count and the final position of the in-tree CSV" \
    [ "$(cat "$WORK/out")" = "$want" ]
}
