#!/usr/bin/env python3
"""placegraphd and two robots on three "hosts": network namespaces joined by veth pairs to a
bridge, all inside one parent namespace the test makes first, so nothing assigned or sent here
can reach a real interface (the bridge holds only the three veths; addresses and multicast exist
only inside these namespaces). DDS runs as on a LAN: multicast discovery on the hosts' interface,
profiles written by the test (Fast DDS for the daemon and robot A, Cyclone DDS for robot B).

  1. discovery and ingest across the hosts (robots publish at a fixed rate, the CLI asks from
     robot B's host);
  2. robot A's link cut (`ip link set ... down`) for 30 s while B keeps ingesting; once it is
     back, A's buffered keyframes arrive, none twice;
  3. 10 % and then 30 % of UDP packets dropped both ways on robot B's link (nftables
     `numgen random mod 10 < N drop` in B's namespace), the ingest rate printed;
  4. every keyframe stored exactly once (count = distinct = published), places exist, the
     stopped daemon's file passes PRAGMA integrity_check.

Every namespace (and with it every link, address and rule) is deleted at the end, also on
failure. Needs root, iproute2 and nftables; skips (exit 77) without them.
  tests/deploy/multi_host_test.py BUILD_DIR"""

import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import deploy_testing as dt  # noqa: E402

DOMAIN = 61
RATE_HZ = 6         # keyframes per second per robot: 656 and 612 keyframes last ~105 s
CUT_S = 30
LOSS_PHASE_S = 20
BUDGET_S = 240      # waits end by then, so cleanup runs before ctest's 300 s timeout kills the test
SUBNET = "10.231.7"  # only ever assigned inside this test's namespaces
HOSTS = {           # name: (last address byte, DDS vendor)
    "daemon": (1, "fastdds"),
    "ra": (2, "fastdds"),
    "rb": (3, "cyclonedds"),
}

FASTDDS_PROFILE = """<?xml version="1.0" encoding="UTF-8" ?>
<!-- A LAN host: UDPv4 on its one interface only (no shared memory, which would cross the
     namespaces), multicast discovery on the default group, announcements every 250 ms. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>lan_udpv4</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>{address}</address></interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="lan" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>lan_udpv4</transport_id></userTransports>
        <builtin>
          <discovery_config>
            <leaseAnnouncement><sec>0</sec><nanosec>250000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
"""

CYCLONEDDS_PROFILE = """<?xml version="1.0" encoding="UTF-8" ?>
<!-- A LAN host: its one interface, multicast discovery (SPDP) and data as Cyclone's default. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces><NetworkInterface address="{address}"/></Interfaces>
      <AllowMulticast>true</AllowMulticast>
    </General>
  </Domain>
</CycloneDDS>
"""


def run(*args, check=True, timeout=30):
    result = subprocess.run(list(args), capture_output=True, text=True, timeout=timeout)
    if check and result.returncode != 0:
        raise RuntimeError(f"{' '.join(args)}: exit {result.returncode}: {result.stderr.strip()}")
    return result


class Network:
    """The parent namespace with the bridge, one namespace per host, and their processes."""

    def __init__(self, work):
        self.work = work
        tag = f"pgmh{os.getpid()}"
        self.parent = f"{tag}-parent"
        self.ns = {host: f"{tag}-{host}" for host in HOSTS}
        self.made = []
        self.processes = []

    def __enter__(self):
        # Namespaces a killed earlier run left behind (its pid is gone).
        for ns in run("ip", "netns", "list").stdout.split():
            m = re.fullmatch(r"pgmh(\d+)-\w+", ns)
            if m and not os.path.exists(f"/proc/{m.group(1)}"):
                self.kill_all_in(ns)
                run("ip", "netns", "del", ns, check=False)
        run("ip", "netns", "add", self.parent)
        self.made.append(self.parent)
        p = ["ip", "-n", self.parent]
        run(*p, "link", "set", "lo", "up")
        run(*p, "link", "add", "br0", "type", "bridge", "mcast_snooping", "0")
        run(*p, "link", "set", "br0", "up")
        for host, (byte, _) in HOSTS.items():
            ns = self.ns[host]
            run("ip", "netns", "add", ns)
            self.made.append(ns)
            # The host's end is eth0 in its namespace, the other end a port of br0 in the parent.
            run(*p, "link", "add", f"v{host}", "type", "veth", "peer", "name", "eth0", "netns", ns)
            run(*p, "link", "set", f"v{host}", "master", "br0", "up")
            h = ["ip", "-n", ns]
            run(*h, "link", "set", "lo", "up")
            run(*h, "addr", "add", f"{SUBNET}.{byte}/24", "dev", "eth0")
            run(*h, "link", "set", "eth0", "up")
            run(*h, "route", "add", "224.0.0.0/4", "dev", "eth0")  # DDS discovery multicast
            with open(self.profile(host, "fastdds"), "w") as f:
                f.write(FASTDDS_PROFILE.format(address=f"{SUBNET}.{byte}"))
            with open(self.profile(host, "cyclonedds"), "w") as f:
                f.write(CYCLONEDDS_PROFILE.format(address=f"{SUBNET}.{byte}"))
        links = run(*p, "-o", "link", "show").stdout
        names = sorted(line.split(":")[1].strip().split("@")[0] for line in links.splitlines())
        expected = sorted(["lo", "br0"] + [f"v{h}" for h in HOSTS])
        if names != expected:
            raise RuntimeError(f"the parent namespace holds {names}, expected only {expected}")
        dt.log(f"network: bridge br0 in {self.parent} joining "
               + ", ".join(f"{h} {SUBNET}.{b}" for h, (b, _) in HOSTS.items()))
        return self

    def __exit__(self, *exc):
        for proc, _ in self.processes:
            if proc.poll() is None:
                proc.kill()
                proc.wait()
        for ns in reversed(self.made):
            self.kill_all_in(ns)
            run("ip", "netns", "del", ns, check=False)
        left = [ns for ns in self.made if ns in run("ip", "netns", "list", check=False).stdout.split()]
        dt.log("network: every namespace deleted" if not left else f"network: LEFT BEHIND {left}")
        return False

    @staticmethod
    def kill_all_in(ns):
        """Anything still running in a namespace keeps it alive after `ip netns del`."""
        for pid in run("ip", "netns", "pids", ns, check=False).stdout.split():
            try:
                os.kill(int(pid), signal.SIGKILL)
            except ProcessLookupError:
                pass

    def profile(self, host, vendor):
        return os.path.join(self.work, f"{host}_{vendor}.xml")

    def command(self, host, argv, vendor=None):
        """argv run on `host` with that host's DDS profiles; vendor adds --dds."""
        env = ["env", "-u", "PLACEGRAPH_LOOPBACK_ONLY", "-u", "ROS_DISCOVERY_SERVER",
               f"FASTRTPS_DEFAULT_PROFILES_FILE={self.profile(host, 'fastdds')}",
               f"CYCLONEDDS_URI=file://{self.profile(host, 'cyclonedds')}"]
        return ["ip", "netns", "exec", self.ns[host]] + env + argv + (["--dds", vendor] if vendor else [])

    def start(self, host, name, argv, vendor=None):
        out = open(os.path.join(self.work, f"{name}.log"), "w")
        proc = subprocess.Popen(self.command(host, argv, vendor), stdout=out, stderr=subprocess.STDOUT)
        self.processes.append((proc, name))
        return proc

    def log_of(self, name):
        with open(os.path.join(self.work, f"{name}.log")) as f:
            return f.read()

    def nft_list(self, host):
        return run("ip", "netns", "exec", self.ns[host], "nft", "list", "ruleset").stdout

    def nft(self, host, script):
        subprocess.run(["ip", "netns", "exec", self.ns[host], "nft", "-f", "-"], input=script, text=True,
                       check=True, capture_output=True, timeout=10)


def loss_rules(tenths):
    return f"""table inet placegraph_loss {{
  chain input {{ type filter hook input priority 0; meta l4proto udp numgen random mod 10 < {tenths} counter drop; }}
  chain output {{ type filter hook output priority 0; meta l4proto udp numgen random mod 10 < {tenths} counter drop; }}
}}
"""


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    build = os.path.abspath(sys.argv[1])
    # ctest's timeout and ^C: leave through the with-blocks, which delete what the test made.
    signal.signal(signal.SIGTERM, lambda *_: sys.exit("multi_host_test: terminated"))
    if os.geteuid() != 0:
        dt.skip("multi_host_test needs root for network namespaces")
    for tool in ("ip", "nft"):
        if not shutil.which(tool):
            dt.skip(f"multi_host_test needs `{tool}` (deploy/install-deps.sh installs iproute2 and nftables)")
    probe = subprocess.run(["unshare", "-n", "nft", "list", "ruleset"], capture_output=True, text=True)
    if probe.returncode != 0:
        dt.skip(f"nftables does not work here: {probe.stderr.strip()}")

    daemon_bin = os.path.join(build, "service/daemon/placegraphd")
    cli_bin = os.path.join(build, "client/cli/placegraph")
    sim_bin = os.path.join(build, "client/sim/placegraph-sim")
    work = tempfile.mkdtemp(prefix="placegraph-multi-host-")
    db = os.path.join(work, "map.db")
    plan = dt.write_floor_plan(work, 4, 4)
    checks = dt.Checks()
    maps = {"ra": "hosts-a", "rb": "hosts-b"}
    started = time.monotonic()

    with Network(work) as net:
        def cli(host, *args, timeout_ms=5000):
            vendor = HOSTS[host][1]
            return subprocess.run(net.command(host, [cli_bin, *args, "--domain", str(DOMAIN),
                                                     "--timeout", str(timeout_ms)], vendor),
                                  capture_output=True, text=True, timeout=60)

        def counts():
            return {h: dt.stored(db, m) for h, m in maps.items()}

        daemon = net.start("daemon", "placegraphd", [daemon_bin, "--db", db, "--domain", str(DOMAIN)], "fastdds")
        # Discovery across hosts: the CLI on robot B's host (Cyclone) finds the daemon (Fast DDS).
        answered = dt.wait_until(lambda: cli("rb", "status").returncode == 0, 30)
        if not checks.expect(answered, "the CLI on host rb reached placegraphd on host daemon"):
            print(net.log_of("placegraphd"))
            return checks.exit_code()
        for host, map_id in maps.items():
            checks.expect(cli(host, "map", "create", map_id).returncode == 0, f"map {map_id} created from host {host}")
        sims = {}
        for seed, host in enumerate(maps, start=1):
            sims[host] = net.start(host, f"sim-{host}", [
                sim_bin, "--world", plan, "--robots", "1", "--seed", str(seed), "--map", maps[host],
                "--domain", str(DOMAIN), "--rate", str(RATE_HZ), "--ack-timeout-s", "90"], HOSTS[host][1])

        # 1. Ingest from both hosts.
        both = dt.wait_until(lambda: min(counts().values()) >= 20, 40)
        checks.expect(both, f"both robots' keyframes stored across the bridge ({counts()})")

        # 2. Robot A's cable pulled for 30 s.
        before = counts()
        run("ip", "-n", net.parent, "link", "set", "vra", "down")
        dt.log(f"cut: robot A's link down, stored {before}")
        time.sleep(CUT_S)
        during = counts()
        run("ip", "-n", net.parent, "link", "set", "vra", "up")
        cut_b = during["rb"] - before["rb"]
        dt.log(f"cut: link back up after {CUT_S} s, stored {during}")
        # A few keyframes in flight when the link went down may still be committed.
        checks.expect(during["ra"] - before["ra"] <= 3, f"robot A stored nothing while cut ({during['ra'] - before['ra']} more)")
        checks.expect(cut_b >= 0.8 * RATE_HZ * CUT_S, f"robot B kept ingesting during the cut ({cut_b} keyframes, "
                      f"{cut_b / CUT_S:.1f} Hz)")
        restored_at = time.monotonic()
        backlog = int(0.9 * RATE_HZ * CUT_S)
        caught_up = dt.wait_until(lambda: counts()["ra"] >= during["ra"] + backlog, 60, 0.2)
        catch_up_s = time.monotonic() - restored_at
        after = counts()
        checks.expect(caught_up, f"robot A's buffered keyframes arrived: {after['ra'] - during['ra']} in "
                      f"{catch_up_s:.1f} s after the link came back")
        n, distinct, top = dt.keyframe_counts(db)[(maps["ra"], "robot-1")]
        checks.expect(n == distinct == top, f"robot A: {n} rows, {distinct} distinct ids, ids 1..{top}: none twice, no gap")

        # 3. UDP loss on robot B's link, both directions.
        rates = {}
        for tenths in (1, 3):
            net.nft("rb", "flush ruleset\n" + loss_rules(tenths))
            start = counts()["rb"]
            time.sleep(LOSS_PHASE_S)
            gained = counts()["rb"] - start
            rates[tenths] = gained / LOSS_PHASE_S
            dropped = sum(int(n) for n in re.findall(r"counter packets (\d+)", net.nft_list("rb")))
            dt.log(f"loss {tenths * 10} %: robot B stored {gained} keyframes in {LOSS_PHASE_S} s = "
                   f"{rates[tenths]:.2f} Hz (publishing {RATE_HZ} Hz); nftables dropped {dropped} UDP packets")
            checks.expect(dropped > 0, f"the {tenths * 10} % rule dropped packets ({dropped})")
            checks.expect(gained > 0, f"robot B still ingesting with {tenths * 10} % UDP loss ({rates[tenths]:.2f} Hz)")
        net.nft("rb", "flush ruleset")
        still_b = sims["rb"].poll() is None
        checks.expect(still_b, "robot B was still publishing when the loss phases ended (they measured something)")

        # 4. Everything arrives once.
        for host, proc in sims.items():
            try:
                proc.wait(timeout=max(5, started + BUDGET_S - time.monotonic()))
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
            out = net.log_of(f"sim-{host}")
            checks.expect(proc.returncode == 0, f"placegraph-sim on {host} exited {proc.returncode}"
                          + ("" if proc.returncode == 0 else f":\n{out}"))
            published = dt.published_keyframes(out).get("robot-1", -1)
            n, distinct, top = dt.keyframe_counts(db).get((maps[host], "robot-1"), (0, 0, 0))
            checks.expect(published > 0 and n == distinct == top == published,
                          f"{host}: {published} keyframes published, {n} stored, {distinct} distinct, largest id {top}")
        status = cli("ra", "status")
        checks.expect(status.returncode == 0, "placegraph status answers from host ra after the faults")
        print(status.stdout)
        daemon.send_signal(signal.SIGTERM)
        try:
            code = daemon.wait(timeout=30)
        except subprocess.TimeoutExpired:
            code = None
        checks.expect(code == 0, f"placegraphd stopped on SIGTERM with exit code {code}")
        for host, map_id in maps.items():
            places = dt.place_count(db, map_id)
            checks.expect(places > 0, f"map {map_id} has {places} places")
        checks.expect(dt.integrity(db) == "ok", "PRAGMA integrity_check = ok")
        if checks.failures:
            print("---- placegraphd log (tail) ----\n" + net.log_of("placegraphd")[-4000:])

    dt.log(f"multi_host_test: {time.monotonic() - started:.0f} s; cut catch-up {catch_up_s:.1f} s; "
           f"ingest under 10 % loss {rates[1]:.2f} Hz, 30 % loss {rates[3]:.2f} Hz")
    code = checks.exit_code()
    if code == 0:
        shutil.rmtree(work, ignore_errors=True)
    else:
        print(f"logs and database kept in {work}")
    return code


if __name__ == "__main__":
    sys.exit(main())
