#!/usr/bin/env python3
"""The runtime stage of deploy/Containerfile installs exactly what the programs need: every shared
library `ldd` lists for placegraphd, placegraph and placegraph-sim comes from a Debian package that
the stage's `apt-get install` list (with what apt brings for it, and the base image's apt) provides,
and every package on that list owns a library one of the programs links directly. The image
cannot be built here (no registry), so this is what keeps its list from drifting from the build.
Skips (exit 77) without dpkg and apt-cache package lists.
  tests/deploy/runtime_packages_test.py BUILD_DIR"""

import os
import re
import subprocess
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import deploy_testing as dt  # noqa: E402

REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
PROGRAMS = ["service/daemon/placegraphd", "client/cli/placegraph", "client/cli/placegraph-images", "client/sim/placegraph-sim"]


def runtime_packages(containerfile):
    """The packages of the last `apt-get install` in the file (the runtime stage's)."""
    text = open(containerfile).read().replace("\\\n", " ")
    installs = re.findall(r"apt-get install -y --no-install-recommends ([^&]+)", text)
    return installs[-1].split() if installs else []


def owners(paths):
    """{path: the Debian package that ships it (as ldd names it, or the file it points to)}, one
    dpkg call for all."""
    candidates = {c: p for p in paths for c in (os.path.realpath(p), p)}  # the ldd name wins
    r = subprocess.run(["dpkg", "-S", *candidates], capture_output=True, text=True)
    found = {}
    for line in r.stdout.splitlines():
        package, _, path = line.partition(": ")
        if path in candidates:
            found[candidates[path]] = package.split(":")[0]
    return {p: found.get(p) for p in paths}


def closure(packages):
    r = subprocess.run(["apt-cache", "depends", "--recurse", "--no-recommends", "--no-suggests", "--no-conflicts",
                        "--no-breaks", "--no-replaces", "--no-enhances", *packages],
                       capture_output=True, text=True, timeout=120)
    if r.returncode != 0:
        return None
    return {line.split(":")[0] for line in r.stdout.splitlines() if line and not line.startswith((" ", "<"))}


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    build = os.path.abspath(sys.argv[1])
    listed = runtime_packages(os.path.join(REPO, "deploy", "Containerfile"))
    checks = dt.Checks()
    if not checks.expect(bool(listed), f"deploy/Containerfile's runtime stage installs {' '.join(listed)}"):
        return checks.exit_code()
    provided = closure(listed + ["apt"])  # apt: in the base image, and with it libstdc++6, libgcc-s1, libc6
    if not provided or "libc6" not in provided:
        dt.skip("apt-cache has no package lists (run apt-get update)")

    libraries, direct = set(), set()
    for program in PROGRAMS:
        path = os.path.join(build, program)
        ldd = subprocess.run(["ldd", path], capture_output=True, text=True, check=True).stdout
        libraries |= set(re.findall(r"=> (/\S+)", ldd))
        needed = subprocess.run(["readelf", "-d", path], capture_output=True, text=True, check=True).stdout
        direct |= set(re.findall(r"\(NEEDED\)\s+Shared library: \[(\S+)\]", needed))
    packages = owners(sorted(libraries))
    for lib in sorted(lib for lib, p in packages.items() if p is None):
        checks.expect(False, f"{lib} comes from a Debian package")
    missing = sorted({p for p in packages.values() if p and p not in provided})
    checks.expect(not missing, f"the {len(libraries)} libraries ldd lists come from {len(set(packages.values()))} "
                  f"packages, all installed by the list" + (f"; missing: {' '.join(missing)}" if missing else ""))
    direct_packages = {packages[lib] for lib in packages if os.path.basename(lib) in direct}
    for p in listed:
        checks.expect(p in direct_packages, f"{p} owns a library the programs link directly")
    return checks.exit_code()


if __name__ == "__main__":
    sys.exit(main())
