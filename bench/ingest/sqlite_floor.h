// The SQLite floor of the ingest benchmark: the same keyframe rows inserted straight into the
// real schema with one prepared statement, 1,000 rows per WAL transaction, no service around it.
#ifndef PLACEGRAPH_BENCH_INGEST_SQLITE_FLOOR_H_
#define PLACEGRAPH_BENCH_INGEST_SQLITE_FLOOR_H_

#include <string>
#include <vector>

#include "bench/ingest/sample_set.h"
#include "service/core/status.h"

namespace placegraph::bench {

// Rows (keyframes with their landmark and detection blobs) per second.
Result<double> MeasureSqliteFloor(const std::vector<RobotSamples>& samples,
                                  const std::string& db_path, const std::string& map_id);

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_INGEST_SQLITE_FLOOR_H_
