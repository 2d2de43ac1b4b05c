#!/usr/bin/env bash
# The main job, end to end: installs and builds what it needs, starts placegraphd on a fresh
# SQLite file, drives 3 simulated robots through a generated building over DDS, prints the map
# summary and its places with the CLI, draws the map over the building (build/demo/map.png), and
# stops everything cleanly. Confined to loopback (deploy/dds/).
#   deploy/demo.sh [--robots N] [--seed S]
set -euo pipefail
cd "$(dirname "$0")/.."
robots=3
seed=7
while [ $# -gt 0 ]; do
  case "$1" in
    --robots) robots="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    *) echo "usage: deploy/demo.sh [--robots N] [--seed S]" >&2; exit 2 ;;
  esac
done

deploy/install-deps.sh
# ccache hits across clones (CI builds a fresh clone in another folder).
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
cmake --preset default >/dev/null
cmake --build --preset default --target placegraphd placegraph placegraph-sim

source deploy/loopback-netns.sh
bin=build/default
work=build/demo
mkdir -p "$work"
rm -f "$work"/map.db "$work"/map.db-wal "$work"/map.db-shm

demo_body() {
  local domain=42 map=demo-building daemon_pid rc=0
  "$bin"/service/daemon/placegraphd --db "$work/map.db" --domain "$domain" --loopback-only \
      2> "$work/placegraphd.log" &
  daemon_pid=$!
  trap 'kill -TERM $daemon_pid 2>/dev/null || true' EXIT
  echo "== placegraphd started (pid $daemon_pid, database $work/map.db, log $work/placegraphd.log)"
  "$bin"/client/cli/placegraph map create "$map" --domain "$domain" --timeout 15000
  echo "== $robots simulated robots touring a generated building (seed $seed, realistic SLAM and sensor errors)"
  "$bin"/client/sim/placegraph-sim --robots "$robots" --seed "$seed" --map "$map" --profile realistic \
      --domain "$domain" --world-out "$work/building" || rc=$?
  echo "== map summary"
  "$bin"/client/cli/placegraph maps --domain "$domain" || rc=$?
  "$bin"/client/cli/placegraph status --domain "$domain" || rc=$?
  echo "== places"
  "$bin"/client/cli/placegraph places --map "$map" --domain "$domain" || rc=$?
  "$bin"/client/cli/placegraph render --map "$map" --png "$work/map.png" --floorplan "$work/building.yaml" \
      --domain "$domain" || rc=$?
  echo "== stopping placegraphd"
  kill -TERM "$daemon_pid"
  wait "$daemon_pid" || rc=$?
  trap - EXIT
  echo "== done (exit $rc); the map is in $work/map.db (drawn in $work/map.png), the building in $work/building.yaml"
  return $rc
}
export -f demo_body
export bin work robots seed
run_confined bash -c demo_body
