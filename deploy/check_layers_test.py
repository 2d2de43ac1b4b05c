#!/usr/bin/env python3
"""Shows that deploy/check-layers.py fails on what it exists to catch: it runs the check on small
temporary trees (no git, so it walks them) and expects the exit code and the file:line message.
ctest runs it as architecture_layers_self_test; standard library only."""
import os
import subprocess
import sys
import tempfile
import unittest

CHECK = os.path.join(os.path.dirname(os.path.abspath(__file__)), "check-layers.py")


class CheckLayersTest(unittest.TestCase):
    def run_check(self, files, *flags):
        with tempfile.TemporaryDirectory(prefix="placegraph-check-layers-") as root:
            for path, text in files.items():
                os.makedirs(os.path.dirname(os.path.join(root, path)), exist_ok=True)
                with open(os.path.join(root, path), "w", encoding="utf-8") as f:
                    f.write(text)
            done = subprocess.run([sys.executable, CHECK, root, *flags], capture_output=True, text=True)
            return done.returncode, done.stdout

    def expect_failure(self, files, *messages):
        """The check on `files` (no known exceptions) exits 1 and prints each of `messages`."""
        code, out = self.run_check(files, "--without-known-exceptions")
        self.assertEqual(code, 1, out)
        for message in messages:
            self.assertIn(message, out)
        return out

    def test_includes_that_point_down_pass(self):
        code, out = self.run_check({
            "service/core/status.h": "#include <string>\n",
            "service/mapping/segmenter.h": '#include "service/core/status.h"\n',
            "client/cli/main.cc": '#include "client/client.h"\n#include "client/sim/world.h"\n',
            "client/client.h": '#include "service/transport/transport_interface.h"\n',
        }, "--without-known-exceptions")
        self.assertEqual(code, 0, out)
        self.assertIn("none runs up", out)

    def test_an_upward_include_fails_naming_file_line_and_layers(self):
        self.expect_failure({
            "service/core/pose.h": '#include <string>\n\n#include "client/cli/flags.h"\n',
            "client/cli/flags.h": "",
        }, "service/core/pose.h:3: core includes cli (client/cli/flags.h)")

    def test_a_library_including_tests_fails(self):
        self.expect_failure({
            "storage/sqlite/store.cc": '#include "tests/testing/keyframe_factory.h"\n',
        }, "storage/sqlite/store.cc:1: storage-sqlite includes tests/testing (tests/testing/keyframe_factory.h)")

    def test_a_unit_test_may_use_tests_testing_but_not_tests_integration(self):
        out = self.expect_failure({
            "storage/sqlite/store_test.cc": '#include "tests/testing/keyframe_factory.h"\n'
                                            '#include "tests/integration/interop_fleet.h"\n',
        }, "storage/sqlite/store_test.cc:2: storage-sqlite includes tests/integration")
        self.assertNotIn("store_test.cc:1:", out)

    def test_sideways_between_sibling_layers_fails(self):
        self.expect_failure({
            "service/ingest/pipeline.cc": '#include "storage/sqlite/sqlite_map_store.h"\n',
        }, "service/ingest/pipeline.cc:1: ingest includes storage-sqlite")

    def test_adapter_internals_and_vendor_headers_stay_in_their_adapter(self):
        self.expect_failure({
            "client/client.cc": '#include "service/transport/fastdds/participant.h"\n',
            "service/daemon/daemon.cc": "#include <fastdds/dds/topic/Topic.hpp>\n",
        }, "client/client.cc:1: client includes fastdds (service/transport/fastdds/participant.h)",
           "service/daemon/daemon.cc:1: daemon includes <fastdds/dds/topic/Topic.hpp> (only fastdds, bench-fastdds-raw)")

    def test_library_code_may_not_include_a_tests_data_header(self):
        self.expect_failure({
            "client/render/canvas.cc": '#include "client/sim/sim_test_data.h"\n',
        }, "client/render/canvas.cc:1: render includes test-only client/sim/sim_test_data.h")

    def test_a_file_in_an_unknown_folder_fails(self):
        self.expect_failure({"common/util.h": ""}, "common/util.h: no layer")

    def test_a_known_exception_that_is_no_longer_needed_fails(self):
        code, out = self.run_check({"service/daemon/daemon_options.cc": '#include "service/core/status.h"\n'},
                                   "--known-exception=client/cli/flags.h:service/daemon/daemon_options.cc")
        self.assertEqual(code, 1, out)
        self.assertIn("service/daemon/daemon_options.cc: known exception no longer needed", out)

    def test_a_known_exception_allows_its_include(self):
        code, out = self.run_check({"service/core/pose.h": '#include "client/cli/flags.h"\n',
                                    "client/cli/flags.h": ""},
                                   "--known-exception=client/cli/flags.h:service/core/pose.h")
        self.assertEqual(code, 0, out)


if __name__ == "__main__":
    unittest.main()
