// What robots and people said of an edge apart from the map's layers: blocked or open and why,
// the robots that may not use it, and how long the fleet's traversals of it took. The store
// keeps them (schema version 10), the daemon's edge handler edits them, routes read them.
#ifndef PLACEGRAPH_SERVICE_CORE_EDGE_STATE_H_
#define PLACEGRAPH_SERVICE_CORE_EDGE_STATE_H_

#include <array>
#include <cstdint>
#include <string>

namespace placegraph::core {

// An edge marked blocked or open (edge ids as stored: place edges, kCorridorEdgeIdBase + ...).
struct EdgeState {
  uint64_t edge_id = 0;
  bool blocked = false;
  std::string reason;
  std::string changed_by;  // the robot id, or "cli" (what the CLI sent)
  int64_t changed_ns = 0;  // system clock
  // The edge's traversal count when it was marked: a higher count later is a robot driving it,
  // which reopens it.
  uint32_t traversals_at_change = 0;
  bool operator==(const EdgeState&) const = default;
};

// A robot's report that an edge is blocked or open again (topic placegraph/v1/edge_states): the
// service applies it as `placegraph edge block|open` would, with the robot as changed_by.
struct EdgeStateReport {
  std::string map_id;
  std::string robot_id;
  uint64_t edge_id = 0;
  bool blocked = false;
  std::string reason;    // at most 256 bytes on the wire
  int64_t stamp_ns = 0;  // robot clock
  bool operator==(const EdgeStateReport&) const = default;
};

// An edge one robot may not use (too narrow, stairs, a door it cannot open).
struct EdgeRestriction {
  uint64_t edge_id = 0;
  std::string robot_id;
  std::string reason;
  int64_t changed_ns = 0;
  bool operator==(const EdgeRestriction&) const = default;
};

// How long traversals of one edge took: moments and a histogram over doubling bins, enough for
// a mean and quantiles without keeping every traversal.
struct TraversalTimes {
  // Bin b holds times in [kFirstBinS * 2^(b-1), kFirstBinS * 2^b), bin 0 everything below
  // kFirstBinS, the last everything above: 0.25 s to about 2.3 h.
  static constexpr int kBins = 16;
  static constexpr double kFirstBinS = 0.25;

  uint64_t edge_id = 0;
  uint64_t count = 0;
  double sum_s = 0, sum_sq_s = 0, min_s = 0, max_s = 0;
  std::array<uint32_t, kBins> histogram{};

  // Adds one traversal of `seconds` (>= 0).
  void Add(double seconds);
  // Adds every traversal `other` holds (two edges folded into one); keeps this edge_id.
  void AddAll(const TraversalTimes& other);
  double MeanS() const { return count ? sum_s / static_cast<double>(count) : 0.0; }
  double StddevS() const;
  // The q-quantile (0 <= q <= 1), interpolated inside its bin and kept within [min_s, max_s];
  // 0 when empty.
  double QuantileS(double q) const;
  static int BinOf(double seconds);
  bool operator==(const TraversalTimes&) const = default;
};

}  // namespace placegraph::core

#endif  // PLACEGRAPH_SERVICE_CORE_EDGE_STATE_H_
