#!/usr/bin/env bash
# Builds placegraph and runs the whole test suite (ctest), DDS tests confined to loopback.
# Extra arguments go to ctest (e.g. deploy/test.sh -R storage); without any it also builds and
# runs the fuzz targets (tests/fuzz/). .ci/run calls exactly this.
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
# The fuzz targets (clang, their own build in build/fuzz) a few seconds each, and every crash once
# found replayed (ctest label fuzz); only for the whole suite, not for a chosen part of it.
if [ $# -eq 0 ]; then
  cmake --preset fuzz
  cmake --build --preset fuzz
  ctest --preset fuzz || rc=$?
fi
# ctest reports a skipped test but not why; the deployment tests print "SKIPPED: <reason>".
grep -h "^SKIPPED: " build/default/Testing/Temporary/LastTest.log 2>/dev/null | sed 's|^|deploy/test.sh: |' || true
# The fuzz build's output comes after ctest's summary: name the failed tests again at the very end.
if [ -s build/default/Testing/Temporary/LastTestsFailed.log ] && [ $rc -ne 0 ]; then
  sed 's|^|deploy/test.sh: failed: |' build/default/Testing/Temporary/LastTestsFailed.log
fi
exit $rc
