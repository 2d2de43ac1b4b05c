#!/usr/bin/env python3
"""deploy/placegraphd.service passes `systemd-analyze verify` without a single complaint, and
holds what the README promises (restart on failure, graceful stop, the state directory, the
dedicated user, hardening). verify needs ExecStart's program to exist, so it runs on a copy
pointing at this build's placegraphd. The same check is run on two broken copies (an unknown
key, a missing program) and must reject both. Prints `systemd-analyze security`'s exposure
score. Skips (exit 77) without systemd-analyze.
  tests/deploy/systemd_unit_test.py BUILD_DIR"""

import os
import shutil
import subprocess
import sys
import tempfile

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import deploy_testing as dt  # noqa: E402

REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
UNIT = os.path.join(REPO, "deploy", "placegraphd.service")
INSTALLED_PROGRAM = "/usr/local/bin/placegraphd"
REQUIRED = ["User=placegraph", "Group=placegraph", "StateDirectory=placegraph", "Restart=on-failure",
            "KillSignal=SIGTERM", "TimeoutStopSec=30", "NoNewPrivileges=yes", "ProtectSystem=strict",
            "ProtectHome=yes", "PrivateTmp=yes", "CapabilityBoundingSet=",
            f"ExecStart={INSTALLED_PROGRAM} --config /etc/placegraph/placegraphd.conf --db %S/placegraph/map.db"]


def verify(text, directory, name="placegraphd.service"):
    """(accepted, what systemd-analyze said) for a unit file with `text`."""
    path = os.path.join(directory, name)
    with open(path, "w") as f:
        f.write(text)
    r = subprocess.run(["systemd-analyze", "verify", path], capture_output=True, text=True, timeout=60)
    said = (r.stdout + r.stderr).strip()
    # verify exits 0 on unknown keys and bad values, only printing them: any line about the unit fails.
    complaints = [line for line in said.splitlines() if name in line]
    return r.returncode == 0 and not complaints, said


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    if not shutil.which("systemd-analyze"):
        dt.skip("systemd-analyze is not installed (Debian: systemd)")
    program = os.path.join(os.path.abspath(sys.argv[1]), "service/daemon/placegraphd")
    with open(UNIT) as f:
        unit = f.read()
    checks = dt.Checks()
    lines = {line.strip() for line in unit.splitlines()}
    for directive in REQUIRED:
        checks.expect(directive in lines, f"the unit says {directive}")
    checks.expect(unit.count(INSTALLED_PROGRAM) == 1, f"ExecStart is the one mention of {INSTALLED_PROGRAM}")
    test_copy = unit.replace(INSTALLED_PROGRAM, program)
    with tempfile.TemporaryDirectory(prefix="placegraph-systemd-") as tmp:
        ok, said = verify(test_copy, tmp)
        checks.expect(ok, "systemd-analyze verify accepts the unit" + (f":\n{said}" if said else " silently"))
        bad_key, said = verify(test_copy.replace("[Service]\n", "[Service]\nRestartt=always\n"), tmp, "bad-key.service")
        checks.expect(not bad_key, f"the check rejects an unknown key ({said.splitlines()[0] if said else 'silent'})")
        missing, said = verify(unit.replace(INSTALLED_PROGRAM, os.path.join(tmp, "absent")), tmp, "missing.service")
        checks.expect(not missing, f"the check rejects a missing program ({said.splitlines()[0] if said else 'silent'})")
        security = subprocess.run(["systemd-analyze", "security", "--offline=yes", os.path.join(tmp, "placegraphd.service")],
                                  capture_output=True, text=True, timeout=60)
        score = [line for line in security.stdout.splitlines() if "Overall exposure level" in line]
        print(f"systemd-analyze security: {score[0].split(':', 1)[1].strip() if score else security.stderr.strip()}")
    return checks.exit_code()


if __name__ == "__main__":
    sys.exit(main())
