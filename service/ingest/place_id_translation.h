// The place and edge ids clients were told of, kept when a rebuilt segmenter numbers its places
// otherwise (a new release replaying the mapping log): each place takes the stored id whose
// keyframes it holds most of, and a stored place no rebuilt place took is retired into another.
#ifndef PLACEGRAPH_SERVICE_INGEST_PLACE_ID_TRANSLATION_H_
#define PLACEGRAPH_SERVICE_INGEST_PLACE_ID_TRANSLATION_H_

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "service/core/place_graph.h"

namespace placegraph::ingest {

class PlaceIdTranslation {
 public:
  // A stored place no rebuilt place took, and the public place holding most of its keyframes
  // (0: none holds any).
  struct Retired {
    uint64_t stored_id = 0;
    uint64_t into = 0;
  };

  // Before Match: one stored keyframe, the place the store holds it in and the rebuilt
  // segmenter's place for it.
  void CountShared(uint64_t stored_place, uint64_t segmenter_place);

  // Pairs places by the most keyframes shared, each id at most once, the larger overlap first
  // (ties: lower ids). `stored_ids` is every place id the store holds, merged ones too: a place
  // left unpaired is given a fresh id above all of them, never one a client has seen.
  // `stored_edges` are the stored edges: a rebuilt edge between the same two public places keeps
  // its id.
  void Match(const std::set<uint64_t>& segmenter_live, const std::set<uint64_t>& stored_ids,
             const std::vector<core::PlaceEdge>& stored_edges);

  // The id clients know for a segmenter place: its match, else a fresh id it keeps from now on
  // (its own when above every id given, so a new or unchanged map keeps the segmenter's numbers).
  // Edge ids follow the same rule.
  uint64_t Place(uint64_t segmenter_place);
  // The same for an edge between two segmenter places: a stored edge between the same public
  // places (either way round) lends its id once.
  uint64_t Edge(uint64_t segmenter_edge, uint64_t segmenter_from, uint64_t segmenter_to);

  // `place` and `edge` as clients see them: every id translated.
  core::Place Public(const core::Place& place);
  core::PlaceEdge Public(const core::PlaceEdge& edge);

  // Stored places that were live, that no rebuilt place took (after Match).
  std::vector<Retired> RetiredAmong(const std::set<uint64_t>& stored_live);
  // A segmenter edge's public id, if it was ever translated (a removed edge: whether clients knew it).
  std::optional<uint64_t> KnownEdge(uint64_t segmenter_edge) const;
  // Stored edges no rebuilt edge took (after every rebuilt edge was translated).
  std::vector<uint64_t> UnclaimedEdges() const;

  // Every place kept its segmenter id and no stored place was retired: the rebuild numbered as the
  // store did (so far: a later Place() may still have to renumber).
  bool identity() const { return identity_; }

 private:
  std::map<std::pair<uint64_t, uint64_t>, uint64_t> shared_;  // (stored, segmenter) -> keyframes
  std::map<uint64_t, uint64_t> place_;                          // segmenter -> public
  std::set<uint64_t> taken_;                                    // stored ids a rebuilt place took
  std::map<std::pair<uint64_t, uint64_t>, uint64_t> stored_edge_of_;  // public (low, high) -> id
  std::set<uint64_t> stored_edges_;
  std::map<uint64_t, uint64_t> edge_;  // segmenter edge -> public
  std::set<uint64_t> claimed_edges_;
  uint64_t next_place_ = 1;
  uint64_t next_edge_ = 1;
  bool identity_ = true;
};

}  // namespace placegraph::ingest

#endif  // PLACEGRAPH_SERVICE_INGEST_PLACE_ID_TRANSLATION_H_
