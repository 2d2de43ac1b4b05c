#include "client/sim/edge_block_report.h"

#include <charconv>

namespace placegraph::sim {
namespace {

bool ParsePositive(std::string_view text, uint64_t& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && value >= 1;
}

}  // namespace

Result<EdgeBlockAfter> ParseEdgeBlockAfter(std::string_view text, std::string reason) {
  EdgeBlockAfter block;
  block.reason = std::move(reason);
  const size_t colon = text.find(':');
  if (colon == std::string_view::npos || !ParsePositive(text.substr(0, colon), block.keyframe_id) ||
      !ParsePositive(text.substr(colon + 1), block.edge_id)) {
    return InvalidArgument("--block-edge-after: '" + std::string(text) +
                           "' is not KEYFRAME:EDGE (a keyframe id and a stored edge id, both >= 1)");
  }
  return block;
}

core::EdgeStateReport BlockReport(const EdgeBlockAfter& block, const core::Keyframe& keyframe) {
  return {keyframe.map_id, keyframe.robot_id, block.edge_id, true, block.reason, keyframe.stamp_ns};
}

}  // namespace placegraph::sim
