#!/usr/bin/env bash
# `cpack -G DEB` builds the Debian packages tiltsim and tiltsim-dev (cmake/packaging.cmake). They
# are extracted with `dpkg-deb -x` into a temporary root, never installed on this machine: the
# extracted /usr/bin/tiltsim runs the shipped scenario from an unrelated directory, the man page
# and the bash completion are there, and examples/consumer builds against ROOT/usr.
# Run by CTest as tests/install/deb_test.sh <path-to-tiltsim> <build-dir> <c++-compiler>;
# exits 77 (CTest: skipped) when dpkg-deb is missing.
set -u
if [[ $# -ne 3 ]]; then
  echo "usage: $0 <path-to-tiltsim> <build-dir> <c++-compiler>" >&2
  exit 2
fi
if ! command -v dpkg-deb >/dev/null; then
  echo "skipped: dpkg-deb not found (Debian package dpkg)"
  exit 77
fi
TILTSIM=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
BUILD=$2
CXX=$3
source "$(dirname "$0")/../support/lib.sh"
source "$(dirname "$0")/installed_checks.sh"

[[ -f "$BUILD/man/tiltsim.1.gz" ]] ||
  fatal "no man page in $BUILD/man: install help2man (scripts/install_deps.sh) and reconfigure"
reference_run "$TILTSIM"
expect_exit "cpack -G DEB builds the packages" 0 \
  cpack -G DEB --config "$BUILD/CPackConfig.cmake" -B "$WORK/deb"
[[ $code -eq 0 ]] || fatal "cpack failed: $(tail -c 600 "$WORK/out") $(head -c 300 "$WORK/err")"
arch=$(dpkg --print-architecture)
DEB="$WORK/deb/tiltsim_${VERSION}_$arch.deb"
DEV="$WORK/deb/tiltsim-dev_${VERSION}_$arch.deb"
check "it writes tiltsim_${VERSION}_$arch.deb" [ -f "$DEB" ]
check "it writes tiltsim-dev_${VERSION}_$arch.deb" [ -f "$DEV" ]
[[ -f $DEB && -f $DEV ]] || fatal "no packages in $WORK/deb: $(ls "$WORK/deb")"

field() { dpkg-deb -f "$1" "$2"; }  # DEB FIELD
check "tiltsim's maintainer is The tiltsim authors" [ "$(field "$DEB" Maintainer)" = "The tiltsim authors" ]
check "tiltsim has a description" [ -n "$(field "$DEB" Description)" ]
expect_exit "dpkg-deb -f tiltsim Depends" 0 field "$DEB" Depends
expect_in "tiltsim depends on the shared libraries it links (dpkg-shlibdeps)" "$WORK/out" "libyaml-cpp"
expect_in "tiltsim depends on libc6" "$WORK/out" "libc6"
expect_exit "dpkg-deb -f tiltsim-dev Depends" 0 field "$DEV" Depends
expect_in "tiltsim-dev depends on tiltsim of its version" "$WORK/out" "tiltsim (= $VERSION)"
expect_in "tiltsim-dev depends on Eigen's headers" "$WORK/out" "libeigen3-dev"

ROOT_FS=$WORK/root
check "dpkg-deb -x tiltsim into a temporary root" dpkg-deb -x "$DEB" "$ROOT_FS"
check "dpkg-deb -x tiltsim-dev into it" dpkg-deb -x "$DEV" "$ROOT_FS"
check "tiltsim holds nothing of tiltsim-dev (no headers)" \
  bash -c '! dpkg-deb -c "$1" | grep -q -e include/ -e "\.a$"' _ "$DEB"
for f in usr/bin/tiltsim usr/share/tiltsim/configs/gains.yaml usr/share/tiltsim/docs/model.md \
  usr/share/bash-completion/completions/tiltsim usr/include/tiltsim/core/version.hpp; do
  check "the packages install /$f" [ -f "$ROOT_FS/$f" ]
done
MAN=$ROOT_FS/usr/share/man/man1/tiltsim.1.gz
check "the packages install the man page /usr/share/man/man1/tiltsim.1.gz" [ -f "$MAN" ]
check "the man page is tiltsim(1), from its --help" \
  bash -c 'zcat "$1" | grep -q "^\.TH TILTSIM \"1\"" && zcat "$1" | grep -q "validate"' _ "$MAN"
check "the man page has every subcommand's --help (SUBCOMMANDS)" \
  bash -c 'zcat "$1" | grep -q "^\.SS \"tiltsim envelope\"" && zcat "$1" | grep -qF "\-\-dump\-config"' _ "$MAN"
check_installed_run "$ROOT_FS/usr"
check_consumer "$ROOT_FS/usr" "$CXX"
finish
