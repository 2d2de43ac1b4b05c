#include "storage/sqlite/traversal_times_row.h"

#include <charconv>
#include <string_view>

namespace placegraph::storage::sqlite {
namespace {

std::string HistogramText(const core::TraversalTimes& t) {
  std::string out;
  for (int b = 0; b < core::TraversalTimes::kBins; ++b) {
    if (b) out += ',';
    out += std::to_string(t.histogram[b]);
  }
  return out;
}

void ReadHistogram(std::string_view text, core::TraversalTimes& t) {
  int b = 0;
  const char* p = text.data();
  const char* end = text.data() + text.size();
  while (p < end && b < core::TraversalTimes::kBins) {
    auto [next, ec] = std::from_chars(p, end, t.histogram[b]);
    if (ec != std::errc()) break;
    ++b;
    p = next < end && *next == ',' ? next + 1 : next;
  }
}

}  // namespace

Status RunUpsertTraversalTimes(Statement& upsert, const std::string& map_id, const core::TraversalTimes& t) {
  const std::string histogram = HistogramText(t);  // bound without a copy: lives past Run
  return upsert.BindText(1, map_id)
      .BindUint64(2, t.edge_id)
      .BindInt64(3, static_cast<int64_t>(t.count))
      .BindDouble(4, t.sum_s)
      .BindDouble(5, t.sum_sq_s)
      .BindDouble(6, t.min_s)
      .BindDouble(7, t.max_s)
      .BindText(8, histogram)
      .Run();
}

void ReadTraversalTimes(const Statement& r, int first, core::TraversalTimes& t) {
  t.count = r.ColumnUint64(first);
  t.sum_s = r.ColumnDouble(first + 1);
  t.sum_sq_s = r.ColumnDouble(first + 2);
  t.min_s = r.ColumnDouble(first + 3);
  t.max_s = r.ColumnDouble(first + 4);
  ReadHistogram(r.ColumnText(first + 5), t);
}

}  // namespace placegraph::storage::sqlite
