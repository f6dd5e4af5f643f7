#!/usr/bin/env bash
# Installs the Debian 12 packages tiltsim needs to build and test, if any is missing.
#   scripts/install_deps.sh        what the Quick start needs (build and test)
#   scripts/install_deps.sh --ci   also what .ci/run needs: clang++ and libFuzzer (the
#                                  reproducibility check's clang builds and scripts/dev/fuzz.sh),
#                                  clang-format-14 (scripts/dev/check_format.sh)
#   scripts/install_deps.sh --cluster  also what tests/cluster/ needs: a single-node Slurm
#                                  (slurm-wlm, munge), an sshd (openssh-server), ss and ps
#                                  (iproute2, procps); the tests start their own daemons on
#                                  localhost and stop them
# Runs apt-get as root, or through sudo. Safe to run again: does nothing when all are present.
# `--bench` adds the optional tools of scripts/dev/bench.sh.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libyaml-cpp-dev libcli11-dev libfmt-dev catch2
  python3-matplotlib parallel bsdutils   # plots, sweeps (GNU parallel), script(1) for the tty test
  help2man dpkg-dev                      # the man page; cpack -G DEB's Depends (dpkg-shlibdeps)
  python3-jsonschema python3-yaml        # the schema test (tests/schema)
  procps                                 # pgrep: the batch tests find the workers of a batch
)
ci_packages=(clang-14 libfuzzer-14-dev libclang-rt-14-dev clang-format-14)
cluster_packages=(slurm-wlm munge openssh-server iproute2 procps)  # iproute2, procps: ss, ps
# Optional: what scripts/dev/bench.sh needs (Google Benchmark, hyperfine, GNU time), with --bench.
optional_bench=(libbenchmark-dev hyperfine time)
if [[ ${1:-} == --ci ]]; then
  packages+=("${ci_packages[@]}")
elif [[ ${1:-} == --cluster ]]; then
  packages+=("${cluster_packages[@]}")
elif [[ ${1:-} == --bench ]]; then
  packages+=("${optional_bench[@]}")
fi
if [[ "${TILTSIM_EXTRA_PACKAGES:-}" != "" ]]; then
  read -r -a extra <<<"${TILTSIM_EXTRA_PACKAGES}"
  packages+=("${extra[@]}")
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "install_deps: installing ${missing[*]}" >&2
sudo_cmd=()
[[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
"${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
"${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
