// How an edge kind is spelled in the edges table's `kind` column (its CHECK lists the words), both
// ways, so the writer and the reader cannot disagree.
#ifndef PLACEGRAPH_STORAGE_SQLITE_EDGE_KIND_TEXT_H_
#define PLACEGRAPH_STORAGE_SQLITE_EDGE_KIND_TEXT_H_

#include <string_view>

#include "service/core/place_graph.h"

namespace placegraph::storage::sqlite {

inline const char* EdgeKindText(core::EdgeKind kind) {
  switch (kind) {
    case core::EdgeKind::kWeak: return "WEAK";
    case core::EdgeKind::kStrong: return "STRONG";
    case core::EdgeKind::kTraversed: return "TRAVERSED";
  }
  return "TRAVERSED";
}

// A word the column holds for a place edge; anything else reads as TRAVERSED, what robots make.
inline core::EdgeKind EdgeKindOfText(std::string_view text) {
  if (text == "WEAK") return core::EdgeKind::kWeak;
  if (text == "STRONG") return core::EdgeKind::kStrong;
  return core::EdgeKind::kTraversed;
}

}  // namespace placegraph::storage::sqlite

#endif  // PLACEGRAPH_STORAGE_SQLITE_EDGE_KIND_TEXT_H_
