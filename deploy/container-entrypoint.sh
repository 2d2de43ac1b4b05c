#!/bin/sh
# Entrypoint of the placegraph image (deploy/Containerfile, and the test image
# deploy/build-test-image.sh makes): runs placegraphd, placegraph or placegraph-sim with the DDS
# vendor and domain the environment names, so one image serves a fleet on either vendor.
#   PLACEGRAPH_DDS      fastdds | cyclonedds, added as --dds unless the arguments give one
#   PLACEGRAPH_DOMAIN   DDS domain id, added as --domain unless the arguments give one
# The vendor's own variables pick the profile: FASTRTPS_DEFAULT_PROFILES_FILE and CYCLONEDDS_URI
# (the image holds the loopback profiles in /etc/placegraph/dds/). Anything else is run as given.
set -eu

case "${1:-}" in
  placegraphd | placegraph | placegraph-sim) program="/usr/local/bin/$1"; shift ;;
  *) exec "$@" ;;
esac

has_flag() {
  flag=$1
  shift
  for a in "$@"; do
    case "$a" in "$flag" | "$flag"=*) return 0 ;; esac
  done
  return 1
}

if [ -n "${PLACEGRAPH_DDS:-}" ] && ! has_flag --dds "$@"; then set -- "$@" --dds "$PLACEGRAPH_DDS"; fi
if [ -n "${PLACEGRAPH_DOMAIN:-}" ] && ! has_flag --domain "$@"; then set -- "$@" --domain "$PLACEGRAPH_DOMAIN"; fi
exec "$program" "$@"
