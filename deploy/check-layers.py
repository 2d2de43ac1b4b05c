#!/usr/bin/env python3
"""Fails when an #include runs up placegraph's layers (ARCHITECTURE.md).

Usage: deploy/check-layers.py [ROOT] [--without-known-exceptions] [--known-exception=HEADER:FILE]

Reads the #include lines of every tracked .h/.cc file under ROOT (git ls-files; a plain walk when
ROOT is no git work tree), maps each file and each included header to a layer by its path (the
longest matching prefix in LAYERS) and prints one line per broken rule:

  file:line: <layer> includes <layer> (<header>)        a layer includes one it may not use
  file:line: <layer> includes test-only <header>        non-test code includes a test's file
  file:line: <layer> includes <header> (only <layers>)  a vendor header outside its adapter
  file: no layer (...)                                  a file in a folder LAYERS does not know
  <file>: known exception no longer needed (...)        KNOWN_EXCEPTIONS names an include that went

Exits 1 when it printed any of these, 0 otherwise. Standard library only; ctest runs it as
architecture_layers, and deploy/check_layers_test.py shows that it fails on an upward include.
"""
import os
import re
import subprocess
import sys

# The layers, bottom to top: (name, path prefixes, layers its files may include). A file may
# include its own layer and every layer reachable through `uses`. The longest prefix wins, so
# service/transport/fastdds/ is the Fast DDS adapter and not the neutral core.
LAYERS = [
    ("core", ["service/core/"], []),
    # Flags, config files and option tables: what every program's options are read with.
    ("options", ["service/options/"], ["core"]),
    ("mapping", ["service/mapping/"], ["core", "options"]),
    ("transport", ["service/transport/"], ["core"]),  # the vendor-neutral core
    ("fastdds", ["service/transport/fastdds/"], ["transport"]),
    # Cyclone reaches into fastdds/ for ServiceClient (vendor-neutral, still kept there) and for
    # its cross-vendor tests, as placegraph_transport_cyclonedds links placegraph_transport_fastdds.
    ("cyclonedds", ["service/transport/cyclonedds/"], ["transport", "fastdds"]),
    ("transport-factory", ["service/transport/create_transport"], ["fastdds", "cyclonedds"]),
    # One conformance suite over both adapters (STYLE.md's layout).
    ("transport-testing", ["service/transport/testing/"], ["transport-factory", "options"]),
    ("storage", ["storage/"], ["core"]),  # MapStoreInterface: placegraph_storage_api
    ("storage-sqlite", ["storage/sqlite/"], ["storage"]),
    ("ingest", ["service/ingest/"], ["mapping", "storage"]),
    # Map snapshots (placegraph export/import): snapshot.proto behind snapshot_codec.h.
    ("snapshot", ["service/snapshot/"], ["core"]),
    ("daemon", ["service/daemon/"], ["ingest", "transport-factory", "storage-sqlite", "snapshot"]),
    ("client", ["client/"], ["transport"]),  # client.h, map_layer_query.h: placegraph_client
    ("process", ["client/process/"], []),
    ("json", ["client/json/"], []),  # placegraph_json: observation files, the tests' --json
    ("sim", ["client/sim/"], ["core", "options", "client"]),  # run_file/ included
    ("render", ["client/render/"], ["sim"]),
    ("replay", ["client/replay/"], ["sim"]),  # placegraph-replay-carmen, its log reader, --map-out
    # client/export/: the map exporters (GeoJSON for Nav2, DOT), with the CLI's JSON writer.
    ("cli", ["client/cli/", "client/export/"], ["client", "render", "sim", "snapshot", "mapping", "json"]),
    # placegraph-train-junctions: labelled scans from generated buildings, the SVM trained on them.
    ("train", ["client/train/"], ["sim", "mapping"]),
    ("eval", ["client/eval/"], ["cli", "mapping", "process", "train"]),
    ("bench", ["bench/"], ["cli", "ingest", "storage-sqlite", "process"]),
    # placegraph-bench-fastdds-raw: Fast DDS's own floor, through its API with a hand-written type.
    ("bench-fastdds-raw", ["bench/fastdds_raw/"], ["options", "process"]),
    ("tests/testing", ["tests/testing/"], ["core", "process", "json"]),
    ("tests/integration", ["tests/integration/"], ["tests/testing", "eval"]),
    # libFuzzer targets (the fuzz preset): the adapters' sample codecs, validation, the importers.
    ("tests/fuzz", ["tests/fuzz/"], ["fastdds", "cyclonedds", "daemon", "cli", "sim", "snapshot", "json"]),
]

# What a layer's tests (TEST_FILE below) may include besides what the layer may: every test may
# use tests/testing; these also use a real store on a temporary file.
TEST_USES = {
    "ingest": ["storage-sqlite"],
}

# Headers of third-party libraries and generated types, and the layers that may include them.
# Vendor types never leave their adapter; SQLite stays in storage/sqlite (the benchmarks and
# integration tests read a map file directly); protobuf stays behind client/sim/run_file and
# service/snapshot/snapshot_codec.h.
VENDOR_HEADERS = [
    ("<fastdds/", ["fastdds", "bench-fastdds-raw"]),
    ("<fastrtps/", ["fastdds", "bench-fastdds-raw"]),
    ("<fastcdr/", ["fastdds"]),
    ('"placegraphPubSubTypes.h"', ["fastdds"]),
    # transport-testing: the over-bound and raw test peers write, through Cyclone's raw C API and
    # twins of the types, what the adapters refuse to send (tests/integration/interop_bounds_test,
    # bad_input_corpus_test).
    ("<dds/", ["cyclonedds", "transport-testing"]),
    ('"unbounded_placegraph.h"', ["cyclonedds", "transport-testing"]),
    ('"raw_placegraph.h"', ["transport-testing"]),
    ('"placegraph.h"', ["fastdds", "cyclonedds"]),
    ("<sqlite3.h>", ["storage-sqlite", "bench", "tests/integration"]),
    # tests/fuzz: only to quiet protobuf's log of every malformed string the fuzzer makes.
    ("<google/protobuf/", ["sim", "snapshot", "tests/fuzz"]),
]

# Upward includes that other branches of issue 17 remove. Each entry is one header and the files
# allowed to include it for now; the check fails once an entry is no longer needed, so it is
# deleted when the fix merges.
KNOWN_EXCEPTIONS = {
}

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"][^>"]+[>"])')
TEST_FILE = re.compile(r'(_test\.cc|_test_data\.h|_fixture\.h)$|(^|/)test_[^/]*\.h$|(^|/)testing/|^tests/')
SOURCE_FOLDERS = ("service/", "storage/", "client/", "bench/", "tests/")


def layer_of(path):
    best = None
    for name, prefixes, _ in LAYERS:
        for prefix in prefixes:
            if path.startswith(prefix) and (best is None or len(prefix) > len(best[1])):
                best = (name, prefix)
    return best[0] if best else None


def reachable():
    uses = {name: set(u) for name, _, u in LAYERS}
    closure = {}
    for name in uses:
        seen, todo = set(), list(uses[name])
        while todo:
            layer = todo.pop()
            if layer not in seen:
                seen.add(layer)
                todo.extend(uses[layer])
        if name in seen:
            sys.exit(f"check-layers: LAYERS has a cycle through {name}")
        closure[name] = seen | {name}
    return closure


def tracked_files(root):
    try:
        out = subprocess.run(["git", "-C", root, "ls-files", "--", "*.h", "*.cc"], check=True,
                             capture_output=True, text=True).stdout
        if os.path.isdir(os.path.join(root, ".git")) or out:
            return sorted(out.split())
    except (OSError, subprocess.CalledProcessError):
        pass
    files = []
    for folder, dirs, names in os.walk(root):
        dirs[:] = [d for d in dirs if not d.startswith(".") and d != "build"]
        for n in names:
            if n.endswith((".h", ".cc")):
                files.append(os.path.relpath(os.path.join(folder, n), root))
    return sorted(files)


def check(root, known_exceptions):
    closure = reachable()
    test_closure = {name: set(closure[name]) | closure["tests/testing"] for name in closure}
    for name, extra in TEST_USES.items():
        for layer in extra:
            test_closure[name] |= closure[layer]
    allowed = {(f, h) for h, files in known_exceptions.items() for f in files}
    used_exceptions = set()
    problems = []
    files = tracked_files(root)
    includes = 0
    for path in files:
        layer = layer_of(path)
        if layer is None:
            problems.append(f"{path}: no layer (add its folder to LAYERS in deploy/check-layers.py "
                            "and to ARCHITECTURE.md)")
            continue
        is_test = bool(TEST_FILE.search(path))
        may = test_closure[layer] if is_test else closure[layer]
        with open(os.path.join(root, path), encoding="utf-8", errors="replace") as f:
            for number, line in enumerate(f, 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                includes += 1
                spelled = m.group(1)
                header = spelled[1:-1]
                where = f"{path}:{number}: {layer} includes"
                vendor = next((v for v in VENDOR_HEADERS if spelled.startswith(v[0])), None)
                if vendor:
                    if layer not in vendor[1]:
                        problems.append(f"{where} {spelled} (only {', '.join(vendor[1])})")
                    continue
                if spelled.startswith("<") or not header.startswith(SOURCE_FOLDERS):
                    continue  # the standard library and third-party headers without a rule
                target = layer_of(header)
                if (path, header) in allowed:
                    used_exceptions.add((path, header))
                    continue
                if target is None:
                    problems.append(f"{where} a header of no layer ({header})")
                elif target not in may:
                    problems.append(f"{where} {target} ({header})")
                elif not is_test and TEST_FILE.search(header):
                    problems.append(f"{where} test-only {header}")
    for path, header in sorted(allowed - used_exceptions):
        problems.append(f"{path}: known exception no longer needed (it does not include {header}): "
                        "remove it from KNOWN_EXCEPTIONS in deploy/check-layers.py")
    return files, includes, problems


def main(argv):
    args = [a for a in argv if not a.startswith("--")]
    known = {} if "--without-known-exceptions" in argv else dict(KNOWN_EXCEPTIONS)
    # --known-exception=HEADER:FILE adds one (the self-test's way to test an outlived exception).
    for a in argv:
        if a.startswith("--known-exception="):
            header, _, path = a.split("=", 1)[1].partition(":")
            known.setdefault(header, []).append(path)
    root = args[0] if args else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    files, includes, problems = check(root, known)
    for p in problems:
        print(p)
    if problems:
        print(f"check-layers: {len(problems)} broken layer rules (ARCHITECTURE.md)")
        return 1
    exceptions = sum(len(v) for v in known.values())
    print(f"check-layers: {len(files)} files, {includes} includes, none runs up "
          f"({exceptions} known exceptions in {len(known)} headers)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
