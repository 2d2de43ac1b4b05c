#!/usr/bin/env bash
# Runs every libFuzzer target of the fuzz preset (tests/fuzz/) for a fixed number of executions
# (--runs N, default 100000) or seconds (--seconds S; with --runs, whichever comes first) each, at nice 19, and prints per target the
# executions, executions per second and crashes, then one JSON line. Inputs found are kept in
# build/fuzz/tests/fuzz/corpus/<target>/ (so runs add up), crashes in .../crashes/<target>-*.
# Usage: bench/fuzz/run.sh [--runs N] [--seconds S] [--jobs J] [--only TARGET[,TARGET...]] [--no-build]
set -euo pipefail
cd "$(dirname "$0")/../.."

runs=100000 runs_given="" seconds="" jobs=1 only="" build=1
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs="$2"; runs_given=1; shift 2 ;;
    --seconds) seconds="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --only) only="$2"; shift 2 ;;
    --no-build) build=0; shift ;;
    *) echo "usage: bench/fuzz/run.sh [--runs N] [--seconds S] [--jobs J] [--only TARGET] [--no-build]" >&2; exit 2 ;;
  esac
done

if [ "$build" = 1 ]; then
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
  cmake --preset fuzz >/dev/null
  nice -n 10 cmake --build --preset fuzz -j2 >/dev/null
fi
dir=build/fuzz/tests/fuzz
targets=()
for t in "$dir"/placegraph-fuzz-*; do
  name=${t##*/placegraph-fuzz-}
  [ "$name" = seeds ] && continue
  [ -n "$only" ] && [[ ",$only," != *",$name,"* ]] && continue
  targets+=("$name")
done
[ ${#targets[@]} -gt 0 ] || { echo "bench/fuzz/run.sh: no fuzz targets in $dir (build the fuzz preset)" >&2; exit 1; }

budget=(-runs="$runs")
[ -n "$seconds" ] && budget=(-max_total_time="$seconds")
[ -n "$seconds" ] && [ -n "$runs_given" ] && budget=(-runs="$runs" -max_total_time="$seconds")
logs=$(mktemp -d)
trap 'rm -rf "$logs"' EXIT

# Per target, a -max_len below libFuzzer's default (its largest seed) where size only costs time:
# the daemon config's seeds are 12 KB files (placegraph-fuzz-seeds also writes them in pieces).
max_len_of() { case $1 in daemon-config) echo 2048 ;; esac; }

# One target: its corpus first (libFuzzer adds to it), then its seeds.
fuzz_one() {
  local name=$1 seeds=() limit=()
  [ -z "$(max_len_of "$name")" ] || limit=(-max_len="$(max_len_of "$name")")
  mkdir -p "$dir/corpus/$name" "$dir/crashes"
  [ -d "$dir/seeds/$name" ] && seeds+=("$dir/seeds/$name")
  [ -d "tests/fuzz/corpus/$name" ] && seeds+=("tests/fuzz/corpus/$name")
  local before after
  # Crashes, leaks, timeouts (-timeout=10) and out-of-memory; not slow units (a busy machine).
  before=$(ls "$dir/crashes" | grep -Ec "^$name-(crash|leak|timeout|oom)-" || true)
  local start=$SECONDS
  nice -n 19 "$dir/placegraph-fuzz-$name" "${budget[@]}" "${limit[@]}" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$dir/crashes/$name-" \
    "$dir/corpus/$name" "${seeds[@]}" >"$logs/$name.log" 2>&1 || true
  after=$(ls "$dir/crashes" | grep -Ec "^$name-(crash|leak|timeout|oom)-" || true)
  local executions
  executions=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$logs/$name.log" | tail -1 | awk '{print $2}')
  [ -n "$executions" ] || executions=$(grep -Eo '^#[0-9]+' "$logs/$name.log" | tail -1 | tr -d '#')
  echo "$name ${executions:-0} $((SECONDS - start)) $((after - before))" >"$logs/$name.result"
}

running=0
for name in "${targets[@]}"; do
  fuzz_one "$name" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then wait -n || true; running=$((running - 1)); fi
done
wait

printf '%-20s %14s %10s %10s %8s\n' target executions seconds exec/s crashes
json="" total_exec=0 total_crash=0
for name in "${targets[@]}"; do
  read -r n executions secs crashes <"$logs/$name.result"
  rate=$(( secs > 0 ? executions / secs : executions ))
  printf '%-20s %14s %10s %10s %8s\n' "$n" "$executions" "$secs" "$rate" "$crashes"
  [ "$crashes" -gt 0 ] && grep -E "^(==[0-9]+==ERROR|SUMMARY|fuzz: property)|Test unit written" "$logs/$name.log" | sed "s|^|  $n: |" | head -5
  json+="${json:+,}\"$n\":{\"executions\":$executions,\"seconds\":$secs,\"exec_per_s\":$rate,\"crashes\":$crashes}"
  total_exec=$((total_exec + executions)) total_crash=$((total_crash + crashes))
done
budget_json="\"runs_per_target\":$runs"
[ -n "$seconds" ] && budget_json="\"seconds_per_target\":$seconds"
[ -n "$seconds" ] && [ -n "$runs_given" ] && budget_json="\"runs_per_target\":$runs,\"seconds_per_target\":$seconds"
echo "{\"benchmark\":\"fuzz\",$budget_json,\"targets\":{$json},\"total_executions\":$total_exec,\"total_crashes\":$total_crash}"
