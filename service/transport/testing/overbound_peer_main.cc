// placegraph-overbound-peer --dds fastdds|cyclonedds --domain N [--map M] [--robot R]: sends
// placegraphd samples that break the IDL's bounds, then one valid keyframe (id 10), and exits 0
// once the daemon acknowledged them all at the DDS level. Test tool (interop_bounds_test).
#include <cstdio>
#include <string>
#include <vector>

#include "service/options/flags.h"
#include "service/transport/testing/overbound_writers.h"

int main(int argc, char** argv) {
  using namespace placegraph;
  options::Flags flags;
  flags.DefineChoice("dds", "cyclonedds", {"fastdds", "cyclonedds"}, "DDS vendor of the peer");
  flags.DefineInt("domain", 0, 0, 232, "N", "DDS domain of placegraphd");
  flags.DefineString("map", "floor-1", "M", "an existing map");
  flags.DefineString("robot", "overbound", "R", "robot id of every sample");
  if (Status s = flags.Parse(std::vector<std::string>(argv + 1, argv + argc)); !s.ok()) {
    std::fprintf(stderr, "%s\n%s", s.message().c_str(), flags.Describe().c_str());
    return 2;
  }
  transport::testing::OverboundOptions options;
  options.domain_id = static_cast<int>(flags.GetInt("domain"));
  options.map_id = flags.GetString("map");
  options.robot_id = flags.GetString("robot");
  const Status sent = flags.GetString("dds") == "fastdds"
                          ? transport::testing::SendOverboundFromFastDds(options)
                          : transport::testing::SendOverboundFromCyclone(options);
  if (!sent.ok()) {
    std::fprintf(stderr, "placegraph-overbound-peer: %s\n", sent.ToString().c_str());
    return 1;
  }
  return 0;
}
