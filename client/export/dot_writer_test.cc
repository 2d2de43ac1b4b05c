#include "client/export/dot_writer.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "service/snapshot/snapshot_test_data.h"

namespace placegraph::exporting {
namespace {

using ::testing::HasSubstr;

TEST(WriteDot, LabelsNodesByKindIdAndCategoryAndEdgesByLength) {
  const std::string dot = WriteDot(BuildExportGraph(snapshot::TestSnapshot()));
  EXPECT_THAT(dot, HasSubstr("graph \"placegraph map office\" {"));
  EXPECT_THAT(dot, HasSubstr("p1 [label=\"place 1\\nkitchen\", shape=box, pos=\"144.0,216.0\"];"));
  EXPECT_THAT(dot, HasSubstr("j2 [label=\"junction 2\\nT junction\", shape=diamond"));
  EXPECT_THAT(dot, HasSubstr("p1 -- p2 [label=\"6.0 m\", style=solid];"));
  EXPECT_THAT(dot, HasSubstr("p2 -- p3 [label=\"6.0 m\", style=solid, color=red];"));  // blocked
  EXPECT_THAT(dot, HasSubstr("j1 -- j2 [label=\"3.1 m\", style=bold];"));
  EXPECT_THAT(dot, HasSubstr("j1 -- p2 [label=\"3.0 m\", style=dotted];"));
  EXPECT_EQ(dot.back(), '\n');
}

TEST(WriteDot, EscapesQuotesInCategories) {
  snapshot::MapSnapshot s = snapshot::TestSnapshot();
  s.places[0].category = "the \"big\" room\\";
  EXPECT_THAT(WriteDot(BuildExportGraph(s)), HasSubstr("place 1\\nthe \\\"big\\\" room\\\\\""));
}

// Graphviz itself reads the file (dot -Tsvg), when it is installed (deploy/install-deps.sh).
TEST(WriteDot, GraphvizAcceptsIt) {
  if (std::system("command -v dot > /dev/null 2>&1") != 0) GTEST_SKIP() << "Graphviz (dot) is not installed";
  snapshot::MapSnapshot s = snapshot::TestSnapshot();
  s.places[0].category = "the \"big\" room\\";
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("placegraph_dot_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "map.dot") << WriteDot(BuildExportGraph(s));
  const std::string command = "dot -Tsvg '" + (dir / "map.dot").string() + "' -o '" + (dir / "map.svg").string() +
                              "' 2> '" + (dir / "err.txt").string() + "'";
  const int rc = std::system(command.c_str());
  std::stringstream svg, err;
  svg << std::ifstream(dir / "map.svg").rdbuf();
  err << std::ifstream(dir / "err.txt").rdbuf();
  std::filesystem::remove_all(dir);
  EXPECT_EQ(rc, 0) << err.str();
  EXPECT_EQ(err.str(), "");  // not even a warning
  EXPECT_THAT(svg.str(), HasSubstr("<svg"));
  EXPECT_THAT(svg.str(), HasSubstr("T junction"));
  EXPECT_THAT(svg.str(), HasSubstr("6.0 m"));
}

}  // namespace
}  // namespace placegraph::exporting
