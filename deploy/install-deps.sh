#!/usr/bin/env bash
# Installs every Debian 12 package placegraph's build, tests, demo and benchmarks need.
# Non-interactive and idempotent: a no-op when all is installed (apt-get update runs only when
# something is missing). Run as root (or with sudo available).
set -euo pipefail

packages=(
  # toolchain and build
  g++ cmake ninja-build ccache pkg-config
  # DDS: Fast DDS (C++ types from fastddsgen) and Cyclone DDS (idlc)
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools cyclonedds-dev cyclonedds-tools
  # algorithms and storage
  libeigen3-dev libopencv-dev libprotobuf-dev protobuf-compiler libsqlite3-dev sqlite3
  zlib1g-dev  # placegraph-replay-carmen reads gzip'd CARMEN logs
  # tests: GoogleTest, network namespaces for the DDS tests, gdb for the stacks of a hung child,
  # Python 3 for the include-layer check (deploy/check-layers.py)
  googletest libgtest-dev libgmock-dev iproute2 gdb python3
  # export tests (client/export/): a JSON reader for the Nav2 GeoJSON check, Graphviz's dot for
  # the DOT check (both optional: the tests that need them skip without)
  nlohmann-json3-dev graphviz
  # deployment tests (tests/deploy/): podman with runc (crun refuses this kind of machine's cgroup
  # layout) and catatonit (the pod's pause process), nftables for packet loss between network
  # namespaces (no tc netem here), systemd-analyze for the service unit, strip (binutils)
  podman runc catatonit nftables systemd binutils
  # fuzzing (the fuzz preset, tests/fuzz/): clang 14 and its libFuzzer and sanitizer runtimes
  clang libclang-rt-14-dev
  # DDS Security tests: openssl makes the test PKI, tcpdump sniffs the namespace's lo
  openssl tcpdump
  # benchmarks only: bench/route compares its search with the Boost Graph Library's Dijkstra
  libboost-graph-dev
)

missing=()
for p in "${packages[@]}"; do
  if [ "$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null)" != "installed" ]; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages are installed"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: run as root (missing: ${missing[*]})" >&2; exit 1; }
  sudo_cmd=(sudo)
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
