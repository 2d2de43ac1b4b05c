"""Shared pieces of the deployment tests (tests/deploy/*_test.py): a small floor plan for
placegraph-sim, what a map database holds, the simulator's own count, skipping.

Python 3 standard library only; the tests import it from their own folder."""

import os
import re
import sqlite3
import struct
import sys
import time
import zlib

SKIP = 77  # ctest's SKIP_RETURN_CODE for these tests (tests/deploy/CMakeLists.txt)


def skip(message):
    print(f"SKIPPED: {message}", flush=True)
    sys.exit(SKIP)


def log(message):
    print(f"[{time.strftime('%H:%M:%S')}] {message}", flush=True)


def _write_png(path, width, height, pixels):
    """An 8-bit grey PNG: what placegraph-sim reads as a floor plan (0.05 m per pixel)."""
    raw = b"".join(b"\x00" + bytes(pixels[y * width:(y + 1) * width]) for y in range(height))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def write_floor_plan(directory, cols, rows):
    """cols x rows rooms of 6 m, each with a 1 m door to its east and south neighbours, as
    <directory>/rooms.png and its ground truth (doors closed) rooms_gt_segmentation.png, so the
    simulator knows the rooms and tours them. Returns the plan's path. One robot with seed 1
    makes 656 keyframes on 4 x 4 rooms, seed 2 612 (measured)."""
    room = 120
    width, height = cols * room + 3, rows * room + 3

    def plan(doors):
        px = bytearray([255]) * (width * height)

        def fill(x0, y0, x1, y1, value):
            for y in range(y0, y1):
                px[y * width + x0:y * width + x1] = bytes([value]) * (x1 - x0)

        for c in range(cols + 1):
            fill(c * room, 0, c * room + 3, height, 0)
        for r in range(rows + 1):
            fill(0, r * room, width, r * room + 3, 0)
        if doors:
            for c in range(cols):
                for r in range(rows):
                    x, y = c * room, r * room
                    if c + 1 < cols:
                        fill(x + room, y + 50, x + room + 3, y + 70, 255)
                    if r + 1 < rows:
                        fill(x + 50, y + room, x + 70, y + room + 3, 255)
        return px

    path = os.path.join(directory, "rooms.png")
    _write_png(path, width, height, plan(True))
    _write_png(os.path.join(directory, "rooms_gt_segmentation.png"), width, height, plan(False))
    return path


def _connect(db_path):
    return sqlite3.connect(f"file:{db_path}?mode=ro", uri=True, timeout=10)


def keyframe_counts(db_path):
    """{(map_id, robot_id): (rows, distinct keyframe ids, largest id)} from the keyframes table;
    {} while the file does not exist yet."""
    if not os.path.exists(db_path):
        return {}
    with _connect(db_path) as db:
        rows = db.execute("SELECT map_id, robot_id, COUNT(*), COUNT(DISTINCT keyframe_id), MAX(keyframe_id) "
                          "FROM keyframes GROUP BY map_id, robot_id").fetchall()
    return {(m, r): (n, d, top) for m, r, n, d, top in rows}


def stored(db_path, map_id, robot_id="robot-1"):
    return keyframe_counts(db_path).get((map_id, robot_id), (0, 0, 0))[0]


def place_count(db_path, map_id):
    with _connect(db_path) as db:
        return db.execute("SELECT COUNT(*) FROM places WHERE map_id = ?", (map_id,)).fetchone()[0]


def integrity(db_path):
    with _connect(db_path) as db:
        return db.execute("PRAGMA integrity_check").fetchone()[0]


def published_keyframes(sim_output):
    """{robot_id: keyframes published} from placegraph-sim's closing lines."""
    return {m.group(1): int(m.group(2))
            for m in re.finditer(r"^\s+(\S+): (\d+) keyframes published", sim_output, re.MULTILINE)}


def wait_until(predicate, timeout_s, period_s=0.5):
    """Polls predicate until it is true or timeout_s passed; returns its last value."""
    deadline = time.monotonic() + timeout_s
    while True:
        value = predicate()
        if value or time.monotonic() >= deadline:
            return value
        time.sleep(period_s)


class Checks:
    """Collects failed expectations so a test reports all of them, then fails once."""

    def __init__(self):
        self.failures = []

    def expect(self, condition, message):
        print(("  ok: " if condition else "  FAILED: ") + message, flush=True)
        if not condition:
            self.failures.append(message)
        return condition

    def exit_code(self):
        if self.failures:
            print(f"{len(self.failures)} check(s) failed:\n  " + "\n  ".join(self.failures), flush=True)
            return 1
        print("all checks passed", flush=True)
        return 0
