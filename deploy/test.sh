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
rc=0
run_confined ctest --preset default "$@" || rc=$?
# ctest reports a skipped test but not why; the deployment tests print "SKIPPED: <reason>".
grep -h "^SKIPPED: " build/default/Testing/Temporary/LastTest.log 2>/dev/null | sed 's|^|deploy/test.sh: |' || true
exit $rc
