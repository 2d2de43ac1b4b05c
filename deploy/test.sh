#!/usr/bin/env bash
# Builds placegraph and runs the whole test suite (ctest), DDS tests confined to loopback.
# Extra arguments go to ctest (e.g. deploy/test.sh -R storage). .ci/run calls exactly this.
set -euo pipefail
cd "$(dirname "$0")/.."
deploy/install-deps.sh
# ccache hits across clones (CI builds a fresh clone in another folder).
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
source deploy/loopback-netns.sh
cmake --preset default
cmake --build --preset default
run_confined ctest --preset default "$@"
