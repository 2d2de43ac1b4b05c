#!/usr/bin/env bash
# Builds a placegraph image with podman without pulling anything: a FROM scratch image of this
# build's placegraphd, placegraph and placegraph-sim (stripped), the shared libraries `ldd` lists
# for them, /bin/sh for the entrypoint, the non-root user placegraph (uid 10001), the config and
# the DDS profiles, configured by the runtime part of deploy/Containerfile (everything from its
# "runtime configuration" line down: user, volume, environment, HEALTHCHECK, entrypoint).
# tests/deploy/container_fleet_test.sh runs it; it also works by hand where no registry is reachable.
#   deploy/build-test-image.sh BUILD_DIR TAG       e.g. deploy/build-test-image.sh build/default placegraph:test
# Prints the libraries it copied and the image size. podman's own settings come from the
# environment (CONTAINERS_CONF, CONTAINERS_STORAGE_CONF).
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: deploy/build-test-image.sh BUILD_DIR TAG" >&2
  exit 2
fi
repo=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "$1" && pwd)
tag=$2
programs=("$build/service/daemon/placegraphd" "$build/client/cli/placegraph" "$build/client/cli/placegraph-images" "$build/client/sim/placegraph-sim")
for p in "${programs[@]}"; do
  [ -x "$p" ] || { echo "build-test-image: $p is missing (build it first)" >&2; exit 1; }
done

ctx=$(mktemp -d "${TMPDIR:-/tmp}/placegraph-image.XXXXXX")
trap 'rm -rf "$ctx"' EXIT
root="$ctx/rootfs"
mkdir -p "$root/usr/local/bin" "$root/etc/placegraph/dds" "$root/bin" "$root/tmp" "$ctx/state"
chmod 1777 "$root/tmp"
for p in "${programs[@]}"; do strip -o "$root/usr/local/bin/$(basename "$p")" "$p"; done
install -m 0755 "$repo/deploy/container-entrypoint.sh" "$root/usr/local/bin/placegraph-entrypoint"
# The shipped junction model, where placegraphd looks for it beside its bin/ (junction-model = shipped).
install -D -m 0644 "$repo/data/junction_model.yml.gz" "$root/usr/local/share/placegraph/junction_model.yml.gz"
install -D -m 0644 "$repo/data/track_association_model.yml.gz" "$root/usr/local/share/placegraph/track_association_model.yml.gz"
cp /bin/sh "$root/bin/sh"  # dash on Debian: the entrypoint's shell

# Every library the programs and the shell load, at the path the loader looks for it (ldd prints
# "name => path" for libraries and the loader's own path alone).
mapfile -t libs < <(ldd "${programs[@]}" /bin/sh | awk '$2 == "=>" && $3 ~ /^\// {print $3} NF == 2 && $1 ~ /^\// {print $1}' | sort -u)
for lib in "${libs[@]}"; do
  mkdir -p "$root$(dirname "$lib")"
  cp -L "$lib" "$root$lib"
done

cat > "$root/etc/passwd" <<'EOF'
root:x:0:0:root:/root:/usr/sbin/nologin
placegraph:x:10001:10001:placegraph:/var/lib/placegraph:/usr/sbin/nologin
EOF
cat > "$root/etc/group" <<'EOF'
root:x:0:
placegraph:x:10001:
EOF
printf 'passwd: files\ngroup: files\nhosts: files\n' > "$root/etc/nsswitch.conf"
printf '127.0.0.1 localhost\n::1 localhost\n' > "$root/etc/hosts"
cp "$repo/deploy/placegraphd.conf" "$root/etc/placegraph/placegraphd.conf"
cp "$repo"/deploy/dds/*.xml "$root/etc/placegraph/dds/"

{
  echo "FROM scratch"
  echo "COPY rootfs/ /"
  echo "COPY --chown=10001:10001 state/ /var/lib/placegraph/"
  sed -n '/^# ---- runtime configuration/,$p' "$repo/deploy/Containerfile"
} > "$ctx/Containerfile"
grep -q '^ENTRYPOINT' "$ctx/Containerfile" || { echo "build-test-image: no runtime configuration in deploy/Containerfile" >&2; exit 1; }

echo "build-test-image: ${#libs[@]} shared libraries from ldd:"
printf '  %s\n' "${libs[@]}"
# docker format: the OCI format has no HEALTHCHECK.
podman build --quiet --format docker -t "$tag" -f "$ctx/Containerfile" "$ctx" >/dev/null
echo "build-test-image: $tag, $(podman image inspect --format '{{.Size}}' "$tag") bytes ($(du -sh "$root" | cut -f1) on disk before packing)"
