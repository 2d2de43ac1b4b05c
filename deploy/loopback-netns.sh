# Sourced by test.sh and demo.sh: run_confined CMD... runs CMD with every DDS participant confined
# to loopback: the Fast DDS and Cyclone DDS loopback profiles always, and as root also a private
# network namespace that holds only `lo`, so nothing can leave the machine even if a profile were
# wrong.

repo_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export FASTRTPS_DEFAULT_PROFILES_FILE="${repo_root}/deploy/dds/fastdds_loopback.xml"
export CYCLONEDDS_URI="file://${repo_root}/deploy/dds/cyclonedds_loopback.xml"
export PLACEGRAPH_LOOPBACK_ONLY=1
unset ROS_DISCOVERY_SERVER

run_confined() {
  if [ "$(id -u)" -eq 0 ] && command -v ip >/dev/null; then
    local ns="placegraph-$$-${RANDOM}"
    if ip netns add "$ns" 2>/dev/null; then
      ip -n "$ns" link set lo up
      local rc=0
      ip netns exec "$ns" "$@" || rc=$?
      ip netns del "$ns" 2>/dev/null || true
      return $rc
    fi
    echo "loopback-netns: could not create a network namespace; relying on the loopback profile" >&2
  fi
  "$@"
}
