#!/usr/bin/env python3
"""The placegraph image in use: placegraphd and three simulated robots (robot 3 on Cyclone DDS,
chosen by PLACEGRAPH_DDS) as separate podman containers in one pod whose network namespace holds
only loopback (`--network none`), so DDS crosses container boundaries and nothing leaves the
machine; the loopback profiles the image carries (/etc/placegraph/dds/) confine every participant.

  1. the image: deploy/build-test-image.sh (FROM scratch: this build's programs, the libraries
     ldd lists, the runtime part of deploy/Containerfile); its HEALTHCHECK reports healthy;
  2. every robot's keyframes stored and places made, checked through a CLI container;
  3. the daemon container stopped (SIGTERM) and started again mid-run: the robots catch up,
     nothing lost, none twice;
  4. the stopped daemon's database on the volume (owned by the image's uid 10001) passes
     PRAGMA integrity_check.

PLACEGRAPH_TEST_IMAGE_ARCHIVE=FILE runs the same on an image saved with `podman save` (one built
from deploy/Containerfile where debian:12 can be had) instead of building the test image.
podman runs with runc and ulimits 1024 (what this machine allows) and its own storage in a
temporary folder, so it neither needs nor touches the machine's containers. Skips (exit 77) where
podman cannot run. Inside deploy/test.sh's network namespace `ip netns exec` hides the cgroup
mounts; the test mounts them again in a mount namespace of its own.
  tests/deploy/container_fleet_test.py BUILD_DIR"""

import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import deploy_testing as dt  # noqa: E402

REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
DOMAIN = 62
RATE_HZ = 12        # 353, 322 and 351 keyframes on 3 x 3 rooms: about 30 s per robot
ROBOTS = 3
BUDGET_S = 240     # waits end by then, so cleanup runs before ctest's 300 s timeout kills the test
CONTAINERS_CONF = """# podman as this machine allows: crun refuses its cgroup layout, limits cannot be raised.
[containers]
default_ulimits = ["nofile=1024:1024", "nproc=1024:1024"]
[engine]
runtime = "runc"
cgroup_manager = "cgroupfs"
events_logger = "file"
"""
STORAGE_CONF = """[storage]
driver = "overlay"
graphroot = "{root}/storage"
runroot = "{root}/run"
"""
# Every DDS participant in the pod confined to loopback, on the test's own domain.
DDS_ENV = ["-e", "FASTRTPS_DEFAULT_PROFILES_FILE=/etc/placegraph/dds/fastdds_loopback.xml",
           "-e", "CYCLONEDDS_URI=file:///etc/placegraph/dds/cyclonedds_loopback.xml",
           "-e", "PLACEGRAPH_LOOPBACK_ONLY=1", "-e", f"PLACEGRAPH_DOMAIN={DOMAIN}"]


def remount_cgroups_if_hidden():
    """`ip netns exec` (deploy/test.sh's run_confined) mounts a fresh /sys, which has no cgroup
    hierarchies; podman needs them. Re-runs this test in a private mount namespace with the
    hierarchies PID 1 sees mounted again (the mounts vanish with the namespace)."""
    if os.path.isdir("/sys/fs/cgroup") and os.listdir("/sys/fs/cgroup"):
        return
    if os.environ.get("PLACEGRAPH_CGROUPS_REMOUNTED") != "1":
        os.environ["PLACEGRAPH_CGROUPS_REMOUNTED"] = "1"
        os.execvp("unshare", ["unshare", "--mount", "--propagation", "private", sys.executable, *sys.argv])
    with open("/proc/1/mounts") as f:
        mounts = [line.split() for line in f if line.split()[1].startswith("/sys/fs/cgroup")]
    if not mounts:
        dt.skip("no cgroup hierarchy to mount for podman")
    for _, target, fstype, options, *_ in sorted(mounts, key=lambda m: len(m[1])):
        os.makedirs(target, exist_ok=True)
        subprocess.run(["mount", "-t", fstype, "-o", options, fstype, target], check=True)


class Pod:
    """podman with the test's own configuration and storage; removes everything it made."""

    def __init__(self, work):
        self.work = work
        self.tag = f"pgct{os.getpid()}"
        self.image = f"localhost/placegraph-test:{self.tag}"
        self.pod = f"{self.tag}-pod"
        self.volume = f"{self.tag}-data"
        with open(os.path.join(work, "containers.conf"), "w") as f:
            f.write(CONTAINERS_CONF)
        with open(os.path.join(work, "storage.conf"), "w") as f:
            f.write(STORAGE_CONF.format(root=work))
        os.environ["CONTAINERS_CONF"] = os.path.join(work, "containers.conf")
        os.environ["CONTAINERS_STORAGE_CONF"] = os.path.join(work, "storage.conf")

    def podman(self, *args, check=True, timeout=60):
        result = subprocess.run(["podman", *args], capture_output=True, text=True, timeout=timeout)
        if check and result.returncode != 0:
            raise RuntimeError(f"podman {' '.join(args)}: exit {result.returncode}: {result.stderr.strip()}")
        return result

    def run_cli(self, *args, timeout_ms=5000):
        """`placegraph ARGS` in a CLI container of its own in the pod."""
        return self.podman("run", "--rm", "--pod", self.pod, "--no-healthcheck", *DDS_ENV, self.image,
                           "placegraph", *args, "--timeout", str(timeout_ms), check=False, timeout=90)

    def cli_json(self, *args):
        r = self.run_cli(*args, "--json")
        try:
            return json.loads(r.stdout) if r.returncode == 0 else None
        except json.JSONDecodeError:
            return None

    def exit_code(self, container):
        return int(self.podman("inspect", "--format", "{{.State.ExitCode}}", container).stdout.strip())

    def cleanup(self):
        self.podman("pod", "rm", "--force", "--time", "5", self.pod, check=False, timeout=120)
        self.podman("volume", "rm", "--force", self.volume, check=False)
        self.podman("rmi", "--force", self.image, check=False)
        # Overlay mounts left in the private storage would keep its folder from being deleted.
        with open("/proc/self/mounts") as f:
            stale = [line.split()[1] for line in f if line.split()[1].startswith(self.work)]
        for target in sorted(stale, key=len, reverse=True):
            subprocess.run(["umount", "-l", target], check=False)


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    build = os.path.abspath(sys.argv[1])
    if os.geteuid() != 0:
        dt.skip("container_fleet_test runs podman as root")
    for tool in ("podman", "runc", "catatonit"):
        if not shutil.which(tool) and not os.path.exists(f"/usr/libexec/podman/{tool}"):
            dt.skip(f"`{tool}` is not installed (deploy/install-deps.sh installs podman, runc and catatonit)")
    remount_cgroups_if_hidden()
    signal.signal(signal.SIGTERM, lambda *_: sys.exit("container_fleet_test: terminated"))

    started = time.monotonic()
    work = tempfile.mkdtemp(prefix="placegraph-containers-", dir="/var/tmp")
    pod = Pod(work)
    checks = dt.Checks()
    try:
        info = pod.podman("info", "--format", "{{.Host.OCIRuntime.Name}} {{.Store.GraphDriverName}}", check=False)
        if info.returncode != 0:
            dt.skip(f"podman cannot run here: {info.stderr.strip()}")
        dt.log(f"podman {pod.podman('--version').stdout.split()[-1]}, runtime and storage: {info.stdout.strip()}")

        t = time.monotonic()
        archive = os.environ.get("PLACEGRAPH_TEST_IMAGE_ARCHIVE")
        if archive:  # an image made elsewhere, e.g. from deploy/Containerfile: `podman save -o FILE IMAGE`
            loaded = pod.podman("load", "-i", archive, check=False, timeout=300)
            source = loaded.stdout.strip().split()[-1] if loaded.returncode == 0 else ""
            ok = bool(source) and pod.podman("tag", source, pod.image, check=False).returncode == 0
            what = f"image {archive} loaded as {pod.image}: {loaded.stdout.strip()} {loaded.stderr.strip()}"
        else:
            built = subprocess.run([os.path.join(REPO, "deploy/build-test-image.sh"), build, pod.image],
                                   capture_output=True, text=True, timeout=300)
            print(built.stdout, built.stderr, flush=True)
            ok, what = built.returncode == 0, f"image {pod.image} built in {time.monotonic() - t:.0f} s"
        if not checks.expect(ok, what):
            return checks.exit_code()

        plan_dir = os.path.join(work, "plan")
        os.makedirs(plan_dir)
        os.chmod(work, 0o755)
        os.chmod(plan_dir, 0o755)
        dt.write_floor_plan(plan_dir, 3, 3)
        # A container whose program cannot start (no podman networking, cgroups, ...) says so here.
        probe = pod.podman("run", "--rm", "--network", "none", pod.image, "placegraph", "--help", check=False)
        if probe.returncode != 0:
            dt.skip(f"podman cannot start a container here: {probe.stderr.strip()[-500:]}")

        pod.podman("pod", "create", "--name", pod.pod, "--network", "none")
        pod.podman("volume", "create", pod.volume)
        daemon = f"{pod.tag}-placegraphd"
        # The image's own command (placegraphd --config /etc/placegraph/placegraphd.conf, database
        # on the volume). The healthcheck is run by hand below: its timer needs systemd.
        pod.podman("run", "-d", "--pod", pod.pod, "--name", daemon, "-v", f"{pod.volume}:/var/lib/placegraph",
                   "--health-interval", "disable", *DDS_ENV, pod.image)

        def healthy():
            return pod.podman("healthcheck", "run", daemon, check=False).returncode == 0

        checks.expect(dt.wait_until(healthy, 40, 1), "HEALTHCHECK (placegraph status) reports placegraphd healthy")
        maps = [f"fleet-{r}" for r in range(1, ROBOTS + 1)]
        for m in maps:
            checks.expect(pod.run_cli("map", "create", m).returncode == 0, f"map {m} created by a CLI container")
        robots = {}
        for r, m in enumerate(maps, start=1):
            vendor = ["-e", "PLACEGRAPH_DDS=cyclonedds"] if r == ROBOTS else []
            name = f"{pod.tag}-robot-{r}"
            pod.podman("run", "-d", "--pod", pod.pod, "--name", name, "--no-healthcheck", *DDS_ENV, *vendor,
                       "-v", f"{plan_dir}:/plan:ro", pod.image, "placegraph-sim", "--world", "/plan/rooms.png",
                       "--robots", "1", "--seed", str(r), "--map", m, "--rate", str(RATE_HZ),
                       "--ack-timeout-s", "90")
            robots[m] = name
        # PLACEGRAPH_DDS reached the program: the entrypoint added --dds cyclonedds for robot 3 only.
        for m, name in robots.items():
            pid = pod.podman("inspect", "--format", "{{.State.Pid}}", name).stdout.strip()
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                argv = f.read().split(b"\0")
            vendor = argv[argv.index(b"--dds") + 1].decode() if b"--dds" in argv else "?"
            checks.expect(vendor == ("cyclonedds" if name.endswith(f"-{ROBOTS}") else "fastdds"),
                          f"{name} runs placegraph-sim --dds {vendor}")
        volume_path = pod.podman("volume", "inspect", "--format", "{{.Mountpoint}}", pod.volume).stdout.strip()
        db = os.path.join(volume_path, "map.db")

        def counts():
            return {m: dt.stored(db, m) for m in maps}

        checks.expect(dt.wait_until(lambda: min(counts().values()) >= 40, 60), f"every robot ingesting ({counts()})")

        # Restart mid-run: SIGTERM, a few seconds down while the robots keep publishing, start.
        t = time.monotonic()
        pod.podman("stop", "--time", "20", daemon, timeout=60)
        checks.expect(pod.exit_code(daemon) == 0, "placegraphd container stopped gracefully (exit 0)")
        at_stop = counts()
        dt.log(f"daemon stopped, stored {at_stop}")
        time.sleep(5)
        pod.podman("start", daemon)
        restarted = time.monotonic()
        checks.expect(dt.wait_until(healthy, 40, 1), f"placegraphd healthy again {time.monotonic() - t:.1f} s after the stop")
        ahead = dt.wait_until(lambda: all(counts()[m] > at_stop[m] + 5 * RATE_HZ for m in maps), 40, 0.2)
        catch_up_s = time.monotonic() - restarted
        checks.expect(ahead, f"every robot's backlog from the 5 s down arrived {catch_up_s:.1f} s after the start "
                      f"({counts()})")

        published = {}
        for m, name in robots.items():
            code = pod.podman("wait", name, timeout=max(5, started + BUDGET_S - time.monotonic())).stdout.strip()
            out = pod.podman("logs", name).stdout
            checks.expect(code == "0", f"{name} exited {code}" + ("" if code == "0" else f":\n{out}"))
            published[m] = dt.published_keyframes(out).get("robot-1", -1)

        status = pod.cli_json("status")
        listed = pod.cli_json("maps")
        checks.expect(status is not None and listed is not None, "status and maps answered in a CLI container")
        by_map = {r["map_id"]: r["keyframes_stored"] for r in (status or {}).get("robots", [])}
        places = {m["map_id"]: m["places"] for m in (listed or {}).get("maps", [])}
        for m in maps:
            checks.expect(by_map.get(m) == published[m] > 0,
                          f"{m}: {published[m]} keyframes published, {by_map.get(m)} stored (placegraph status)")
            checks.expect(places.get(m, 0) > 0, f"{m}: {places.get(m)} places (placegraph maps)")

        pod.podman("stop", "--time", "20", daemon, timeout=60)
        checks.expect(pod.exit_code(daemon) == 0, "placegraphd container stopped gracefully at the end")
        for m in maps:
            n, distinct, top = dt.keyframe_counts(db).get((m, "robot-1"), (0, 0, 0))
            checks.expect(n == distinct == top == published[m],
                          f"{m} in the volume's database: {n} rows, {distinct} distinct, largest id {top}")
        checks.expect(dt.integrity(db) == "ok", "the volume's database passes PRAGMA integrity_check")
        owner = os.stat(db).st_uid
        checks.expect(owner == 10001, f"the database belongs to the image's user (uid {owner})")
        if checks.failures:
            print("---- placegraphd log (tail) ----\n" + pod.podman("logs", daemon, check=False).stderr[-4000:])
        size = pod.podman("image", "inspect", "--format", "{{.Size}}", pod.image).stdout.strip()
        dt.log(f"container_fleet_test: {time.monotonic() - started:.0f} s; image {int(size) / 1e6:.0f} MB; "
               f"catch-up after the restart {catch_up_s:.1f} s")
    finally:
        pod.cleanup()
        shutil.rmtree(work, ignore_errors=True)
    return checks.exit_code()


if __name__ == "__main__":
    sys.exit(main())
