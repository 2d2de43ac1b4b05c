#include "storage/sqlite/schema_migrations.h"

#include <cassert>
#include <chrono>
#include <string>

namespace placegraph::storage::sqlite {
namespace {

// Version 1: every table of DESIGN.md "Storage". Ids are INTEGER (u64 stored bit for bit),
// times are nanoseconds since the Unix epoch, poses are translation + quaternion (w, x, y, z).
constexpr const char* kV1Tables = R"sql(
CREATE TABLE maps (
  map_id TEXT PRIMARY KEY NOT NULL,
  created_ns INTEGER NOT NULL
) STRICT;

CREATE TABLE robots (
  map_id TEXT NOT NULL REFERENCES maps(map_id) ON DELETE CASCADE,
  robot_id TEXT NOT NULL,
  first_seen_ns INTEGER NOT NULL,
  PRIMARY KEY (map_id, robot_id)
) STRICT;

CREATE TABLE keyframes (
  map_id TEXT NOT NULL,
  robot_id TEXT NOT NULL,
  keyframe_id INTEGER NOT NULL,
  stamp_ns INTEGER NOT NULL,
  x REAL NOT NULL, y REAL NOT NULL, z REAL NOT NULL,
  qw REAL NOT NULL, qx REAL NOT NULL, qy REAL NOT NULL, qz REAL NOT NULL,
  tracking INTEGER NOT NULL CHECK (tracking BETWEEN 0 AND 2),
  place_id INTEGER,                        -- NULL until the segmenter assigns one
  landmark_ids BLOB NOT NULL,              -- little-endian u64 each
  descriptors BLOB NOT NULL,               -- 32 raw bytes per landmark, or empty
  detections BLOB,                         -- 26-byte records; NULL until detections arrive
  detection_count INTEGER NOT NULL DEFAULT 0,
  PRIMARY KEY (map_id, robot_id, keyframe_id),
  FOREIGN KEY (map_id, robot_id) REFERENCES robots(map_id, robot_id) ON DELETE CASCADE
) STRICT;

CREATE TABLE places (
  map_id TEXT NOT NULL REFERENCES maps(map_id) ON DELETE CASCADE,
  place_id INTEGER NOT NULL,
  category TEXT NOT NULL DEFAULT '',
  centroid_x REAL NOT NULL DEFAULT 0, centroid_y REAL NOT NULL DEFAULT 0,
  min_x REAL NOT NULL DEFAULT 0, min_y REAL NOT NULL DEFAULT 0,
  max_x REAL NOT NULL DEFAULT 0, max_y REAL NOT NULL DEFAULT 0,
  keyframe_count INTEGER NOT NULL DEFAULT 0,
  merged_into INTEGER,                     -- NULL while the place is live
  created_ns INTEGER NOT NULL,
  updated_ns INTEGER NOT NULL,
  PRIMARY KEY (map_id, place_id)
) STRICT;

CREATE TABLE place_semantics (
  map_id TEXT NOT NULL,
  place_id INTEGER NOT NULL,
  class_id INTEGER NOT NULL CHECK (class_id BETWEEN 0 AND 65535),
  count INTEGER NOT NULL,
  PRIMARY KEY (map_id, place_id, class_id),
  FOREIGN KEY (map_id, place_id) REFERENCES places(map_id, place_id) ON DELETE CASCADE
) STRICT;

CREATE TABLE junctions (
  map_id TEXT NOT NULL REFERENCES maps(map_id) ON DELETE CASCADE,
  junction_id INTEGER NOT NULL,
  type TEXT NOT NULL CHECK (type IN ('END', 'T', 'L', 'CROSS')),
  x REAL NOT NULL, y REAL NOT NULL,
  observations INTEGER NOT NULL DEFAULT 0,
  PRIMARY KEY (map_id, junction_id)
) STRICT;

CREATE TABLE edges (
  map_id TEXT NOT NULL REFERENCES maps(map_id) ON DELETE CASCADE,
  edge_id INTEGER NOT NULL,
  from_kind TEXT NOT NULL CHECK (from_kind IN ('PLACE', 'JUNCTION')),
  from_id INTEGER NOT NULL,
  to_kind TEXT NOT NULL CHECK (to_kind IN ('PLACE', 'JUNCTION')),
  to_id INTEGER NOT NULL,
  kind TEXT NOT NULL CHECK (kind IN ('WEAK', 'STRONG', 'TRAVERSED', 'MEMBERSHIP')),
  length_m REAL NOT NULL DEFAULT 0,
  likelihood REAL,                         -- NULL where the kind has none
  traversals INTEGER NOT NULL DEFAULT 0,
  blocked INTEGER NOT NULL DEFAULT 0 CHECK (blocked IN (0, 1)),
  PRIMARY KEY (map_id, edge_id)
) STRICT;

CREATE TABLE edge_objects (
  map_id TEXT NOT NULL,
  edge_id INTEGER NOT NULL,
  object_id INTEGER NOT NULL,              -- several objects of one class may share an edge
  class_id INTEGER NOT NULL CHECK (class_id BETWEEN 0 AND 65535),
  reference_node INTEGER NOT NULL,         -- the junction d_n is measured from
  d_n REAL NOT NULL,
  d_e REAL NOT NULL,
  visibility INTEGER NOT NULL CHECK (visibility IN (-1, 0, 1)),
  observations INTEGER NOT NULL DEFAULT 0,
  PRIMARY KEY (map_id, edge_id, object_id),
  FOREIGN KEY (map_id, edge_id) REFERENCES edges(map_id, edge_id) ON DELETE CASCADE
) STRICT;

CREATE TABLE scans (
  map_id TEXT NOT NULL REFERENCES maps(map_id) ON DELETE CASCADE,
  robot_id TEXT NOT NULL,
  scan_id INTEGER NOT NULL,
  keyframe_id INTEGER,                     -- NULL when the scan belongs to no keyframe
  stamp_ns INTEGER NOT NULL,
  x REAL NOT NULL, y REAL NOT NULL, z REAL NOT NULL,
  qw REAL NOT NULL, qx REAL NOT NULL, qy REAL NOT NULL, qz REAL NOT NULL,
  angle_min REAL NOT NULL,
  angle_increment REAL NOT NULL,
  range_max REAL NOT NULL,
  ranges BLOB NOT NULL,                    -- little-endian f32 each
  qualities BLOB NOT NULL,
  PRIMARY KEY (map_id, robot_id, scan_id)
) STRICT;

CREATE TABLE loop_closures (
  map_id TEXT NOT NULL REFERENCES maps(map_id) ON DELETE CASCADE,
  robot_id TEXT NOT NULL,
  keyframe_id INTEGER NOT NULL,
  matched_robot_id TEXT NOT NULL,
  matched_keyframe_id INTEGER NOT NULL,
  x REAL NOT NULL, y REAL NOT NULL, z REAL NOT NULL,
  qw REAL NOT NULL, qx REAL NOT NULL, qy REAL NOT NULL, qz REAL NOT NULL,
  score REAL NOT NULL,
  PRIMARY KEY (map_id, robot_id, keyframe_id, matched_robot_id, matched_keyframe_id)
) STRICT;
)sql";

// Version 2: per-robot ingest progress (what acks report, read without scanning keyframes),
// backfilled from the keyframes a v1 file holds, and the indexes the queries look up by.
constexpr const char* kV2IngestLogAndIndexes = R"sql(
CREATE TABLE ingest_log (
  map_id TEXT NOT NULL,
  robot_id TEXT NOT NULL,
  last_keyframe_id INTEGER NOT NULL,
  keyframes_stored INTEGER NOT NULL,
  updated_ns INTEGER NOT NULL,
  PRIMARY KEY (map_id, robot_id),
  FOREIGN KEY (map_id, robot_id) REFERENCES robots(map_id, robot_id) ON DELETE CASCADE
) STRICT;

INSERT INTO ingest_log (map_id, robot_id, last_keyframe_id, keyframes_stored, updated_ns)
  SELECT map_id, robot_id, max(keyframe_id), count(*),
         CAST(strftime('%s', 'now') AS INTEGER) * 1000000000
  FROM keyframes GROUP BY map_id, robot_id;

CREATE INDEX keyframes_by_place ON keyframes (map_id, place_id) WHERE place_id IS NOT NULL;
CREATE INDEX scans_by_keyframe ON scans (map_id, robot_id, keyframe_id)
  WHERE keyframe_id IS NOT NULL;
CREATE INDEX loop_closures_by_match
  ON loop_closures (map_id, matched_robot_id, matched_keyframe_id);
CREATE INDEX edges_by_from ON edges (map_id, from_kind, from_id);
CREATE INDEX edges_by_to ON edges (map_id, to_kind, to_id);
)sql";
// Version 3: the inputs the place segmenter took, in its order (kind 0 keyframe, 1 detections,
// 2 loop closure, 3 flush), so a restart replays them and rebuilds the same place ids.
constexpr const char* kV3MappingLog = R"sql(
CREATE TABLE mapping_log (
  entry INTEGER PRIMARY KEY,               -- the order the segmenter took them
  map_id TEXT NOT NULL REFERENCES maps(map_id) ON DELETE CASCADE,
  kind INTEGER NOT NULL CHECK (kind BETWEEN 0 AND 3),
  robot_id TEXT NOT NULL DEFAULT '',
  keyframe_id INTEGER NOT NULL DEFAULT 0,
  matched_robot_id TEXT NOT NULL DEFAULT '',
  matched_keyframe_id INTEGER NOT NULL DEFAULT 0
) STRICT;
CREATE INDEX mapping_log_by_map ON mapping_log (map_id, entry);
)sql";

// Version 4: the mapping log also records the scans the segmenter took (kind 4, with their
// scan_id). SQLite cannot alter a CHECK, so the table is rebuilt with its rows and index.
constexpr const char* kV4MappingLogScans = R"sql(
CREATE TABLE mapping_log_v4 (
  entry INTEGER PRIMARY KEY,               -- the order the segmenter took them
  map_id TEXT NOT NULL REFERENCES maps(map_id) ON DELETE CASCADE,
  kind INTEGER NOT NULL CHECK (kind BETWEEN 0 AND 4),
  robot_id TEXT NOT NULL DEFAULT '',
  keyframe_id INTEGER NOT NULL DEFAULT 0,
  matched_robot_id TEXT NOT NULL DEFAULT '',
  matched_keyframe_id INTEGER NOT NULL DEFAULT 0,
  scan_id INTEGER NOT NULL DEFAULT 0       -- kind 4: the scan
) STRICT;
INSERT INTO mapping_log_v4 (entry, map_id, kind, robot_id, keyframe_id, matched_robot_id, matched_keyframe_id)
  SELECT entry, map_id, kind, robot_id, keyframe_id, matched_robot_id, matched_keyframe_id FROM mapping_log;
DROP TABLE mapping_log;
ALTER TABLE mapping_log_v4 RENAME TO mapping_log;
CREATE INDEX mapping_log_by_map ON mapping_log (map_id, entry);
)sql";

// Version 5: the mapping log looked up by input, so a rebuild asks the file which stored inputs the
// log lacks (one index probe each) instead of holding every logged key in memory.
constexpr const char* kV5MappingLogByInput = R"sql(
CREATE INDEX mapping_log_by_input ON mapping_log (map_id, kind, robot_id, keyframe_id, scan_id);
)sql";

// Version 6: per class, how many of a place's keyframes saw it, so a listing can tell a class seen
// once (a false detection, a glimpse through a door) from one seen all over the place. Rows of
// older files hold 0 (unknown) until the daemon's next start rewrites its place layer.
constexpr const char* kV6PlaceSemanticsSightings = R"sql(
ALTER TABLE place_semantics ADD COLUMN sightings INTEGER NOT NULL DEFAULT 0;
)sql";

// Version 7: a corridor edge's heading change (the junction layer's TRAVERSED junction-junction
// edges); NULL for the edges of older files and for kinds that have none.
constexpr const char* kV7EdgeHeadingChange = R"sql(
ALTER TABLE edges ADD COLUMN heading_change REAL;
)sql";

// Version 8: a map's prior junction layer (placegraph import-grid): the forks found in the
// building's grid and the corridors between them, by index, apart from the online layer's tables
// so a rebuild of the online layer never touches them.
constexpr const char* kV8PriorLayer = R"sql(
CREATE TABLE prior_layers (
  map_id TEXT PRIMARY KEY NOT NULL REFERENCES maps(map_id) ON DELETE CASCADE,
  source TEXT NOT NULL,
  imported_ns INTEGER NOT NULL
) STRICT;
CREATE TABLE prior_junctions (
  map_id TEXT NOT NULL REFERENCES maps(map_id) ON DELETE CASCADE,
  junction_index INTEGER NOT NULL,
  type TEXT NOT NULL,                      -- END, T, L, CROSS
  x REAL NOT NULL, y REAL NOT NULL,
  PRIMARY KEY (map_id, junction_index)
) STRICT;
CREATE TABLE prior_corridors (
  map_id TEXT NOT NULL REFERENCES maps(map_id) ON DELETE CASCADE,
  corridor_index INTEGER NOT NULL,
  from_index INTEGER NOT NULL,
  to_index INTEGER NOT NULL,
  length_m REAL NOT NULL,
  width_m REAL NOT NULL,
  PRIMARY KEY (map_id, corridor_index)
) STRICT;
)sql";

// Version 9: edge objects (topological-localization-edge-weights §3 sub-nodes) fade: the passes
// along their edge since one was last seen; an object id names one object in its map, whichever edge.
constexpr const char* kV9EdgeObjectsFade = R"sql(
ALTER TABLE edge_objects ADD COLUMN missed_passes INTEGER NOT NULL DEFAULT 0;
CREATE UNIQUE INDEX edge_objects_by_object ON edge_objects (map_id, object_id);
)sql";

// Version 10: what robots and people say of an edge apart from the layers (core/edge_state.h):
// blocked or open with why, when and by whom; per-robot restrictions; traversal times. Kept in
// their own tables because a rebuilt layer rewrites (and may clear) its rows of `edges`, whose
// own `blocked` column the layers write as 0.
constexpr const char* kV10EdgeStates = R"sql(
CREATE TABLE edge_states (
  map_id TEXT NOT NULL REFERENCES maps(map_id) ON DELETE CASCADE,
  edge_id INTEGER NOT NULL,
  blocked INTEGER NOT NULL CHECK (blocked IN (0, 1)),
  reason TEXT NOT NULL DEFAULT '',
  changed_by TEXT NOT NULL DEFAULT '',     -- robot id, or 'cli'
  changed_ns INTEGER NOT NULL,
  traversals_at_change INTEGER NOT NULL DEFAULT 0,  -- a higher count later reopens the edge
  PRIMARY KEY (map_id, edge_id)
) STRICT;
CREATE TABLE edge_restrictions (
  map_id TEXT NOT NULL REFERENCES maps(map_id) ON DELETE CASCADE,
  robot_id TEXT NOT NULL,
  edge_id INTEGER NOT NULL,
  reason TEXT NOT NULL DEFAULT '',
  changed_ns INTEGER NOT NULL,
  PRIMARY KEY (map_id, robot_id, edge_id)
) STRICT;
CREATE TABLE edge_traversal_times (
  map_id TEXT NOT NULL REFERENCES maps(map_id) ON DELETE CASCADE,
  edge_id INTEGER NOT NULL,
  count INTEGER NOT NULL,
  sum_s REAL NOT NULL, sum_sq_s REAL NOT NULL, min_s REAL NOT NULL, max_s REAL NOT NULL,
  histogram TEXT NOT NULL,                 -- counts per bin (TraversalTimes::kBins), comma-separated
  PRIMARY KEY (map_id, edge_id)
) STRICT;
)sql";

// Version 11: place categories by Bayesian filtering. A keyframe's classifier vector (packed
// little-endian floats; the first one sent stands), each map's category list and prior, what a
// place's category was filtered from (0 vectors: guessed from objects and shape), and the mapping
// log's kind 5 (a category vector; the table rebuilt with its rows and indexes, as for version 4).
constexpr const char* kV11CategoryVectors = R"sql(
CREATE TABLE mapping_log_v11 (
  entry INTEGER PRIMARY KEY,
  map_id TEXT NOT NULL REFERENCES maps(map_id) ON DELETE CASCADE,
  kind INTEGER NOT NULL CHECK (kind BETWEEN 0 AND 5),
  robot_id TEXT NOT NULL DEFAULT '',
  keyframe_id INTEGER NOT NULL DEFAULT 0,
  matched_robot_id TEXT NOT NULL DEFAULT '',
  matched_keyframe_id INTEGER NOT NULL DEFAULT 0,
  scan_id INTEGER NOT NULL DEFAULT 0
) STRICT;
INSERT INTO mapping_log_v11 SELECT entry, map_id, kind, robot_id, keyframe_id, matched_robot_id, matched_keyframe_id,
  scan_id FROM mapping_log;
DROP TABLE mapping_log;
ALTER TABLE mapping_log_v11 RENAME TO mapping_log;
CREATE INDEX mapping_log_by_map ON mapping_log (map_id, entry);
CREATE INDEX mapping_log_by_input ON mapping_log (map_id, kind, robot_id, keyframe_id, scan_id);
ALTER TABLE keyframes ADD COLUMN category_vector BLOB;
ALTER TABLE keyframes ADD COLUMN category_stamp_ns INTEGER;
CREATE TABLE map_categories (
  map_id TEXT PRIMARY KEY NOT NULL REFERENCES maps(map_id) ON DELETE CASCADE,
  names TEXT NOT NULL,                     -- comma-separated, in the vectors' order
  prior TEXT NOT NULL DEFAULT ''           -- comma-separated π(c), or '' for uniform
) STRICT;
ALTER TABLE places ADD COLUMN category_vectors INTEGER NOT NULL DEFAULT 0;
ALTER TABLE places ADD COLUMN category_probability REAL NOT NULL DEFAULT 0;
)sql";

constexpr Migration kMigrations[] = {
    {1, "tables", kV1Tables},
    {2, "ingest_log and lookup indexes", kV2IngestLogAndIndexes},
    {3, "mapping_log", kV3MappingLog},
    {4, "mapping_log records scans", kV4MappingLogScans},
    {5, "mapping_log looked up by input", kV5MappingLogByInput},
    {6, "place_semantics counts sightings", kV6PlaceSemanticsSightings},
    {7, "edges hold a heading change", kV7EdgeHeadingChange},
    {8, "prior junction layer", kV8PriorLayer},
    {9, "edge objects fade", kV9EdgeObjectsFade},
    {10, "edge states, restrictions and traversal times", kV10EdgeStates},
    {11, "category vectors, map categories", kV11CategoryVectors},
};

constexpr const char* kCreateVersionTable = R"sql(
CREATE TABLE IF NOT EXISTS schema_version (
  version INTEGER PRIMARY KEY NOT NULL,
  description TEXT NOT NULL,
  applied_ns INTEGER NOT NULL
) STRICT;
)sql";

int64_t NowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

Status NewerThanBuild(const Database& db, int version) {
  return FailedPrecondition("store '" + db.path() + "' has schema version " +
                            std::to_string(version) + ", newer than version " +
                            std::to_string(LatestSchemaVersion()) +
                            " that this build knows; open it with a newer placegraph");
}

// Applies migration `m` inside an open transaction.
Status Apply(Database& db, const Migration& m) {
  if (Status s = db.Execute(kCreateVersionTable); !s.ok()) return s;
  if (Status s = db.Execute(m.sql); !s.ok()) {
    return Status(s.code(), "migration to schema version " + std::to_string(m.version) +
                                " failed: " + s.message());
  }
  Result<Statement> record =
      db.Prepare("INSERT INTO schema_version (version, description, applied_ns) VALUES (?, ?, ?)");
  if (!record.ok()) return record.status();
  return record->BindInt64(1, m.version).BindText(2, m.description).BindInt64(3, NowNs()).Run();
}

}  // namespace

std::span<const Migration> Migrations() { return kMigrations; }

int LatestSchemaVersion() { return kMigrations[std::size(kMigrations) - 1].version; }

Result<int> ReadSchemaVersion(Database& db) {
  Result<Statement> tables = db.Prepare(
      "SELECT count(*), coalesce(sum(name = 'schema_version'), 0) FROM sqlite_schema "
      "WHERE type = 'table' AND name NOT LIKE 'sqlite_%'");
  if (!tables.ok()) return tables.status();
  Result<bool> row = tables->Step();
  if (!row.ok()) return row.status();
  const int64_t table_count = tables->ColumnInt64(0);
  const bool has_version_table = tables->ColumnInt64(1) > 0;
  if (!has_version_table) {
    if (table_count == 0) return 0;
    return FailedPrecondition("'" + db.path() +
                              "' holds tables but no schema_version: not a placegraph store");
  }
  Result<Statement> version = db.Prepare("SELECT coalesce(max(version), 0) FROM schema_version");
  if (!version.ok()) return version.status();
  row = version->Step();
  if (!row.ok()) return row.status();
  return static_cast<int>(version->ColumnInt64(0));
}

Status MigrateTo(Database& db, int target_version) {
  assert(target_version >= 0 && target_version <= LatestSchemaVersion());
  while (true) {
    // The version is read inside the write transaction: another process opening the same
    // file may have migrated it since this one looked.
    if (Status s = db.BeginImmediate(); !s.ok()) return s;
    Result<int> current = ReadSchemaVersion(db);
    if (!current.ok()) {
      db.Rollback();
      return current.status();
    }
    if (*current > LatestSchemaVersion()) {
      db.Rollback();
      return NewerThanBuild(db, *current);
    }
    if (*current >= target_version) {
      db.Rollback();
      return Status::Ok();
    }
    Status applied = Apply(db, kMigrations[*current]);  // entry i holds version i + 1
    if (applied.ok()) applied = db.Commit();
    if (!applied.ok()) {
      db.Rollback();
      return applied;
    }
  }
}

Status CheckSchemaIsLatest(Database& db) {
  Result<int> version = ReadSchemaVersion(db);
  if (!version.ok()) return version.status();
  if (*version > LatestSchemaVersion()) return NewerThanBuild(db, *version);
  if (*version < LatestSchemaVersion()) {
    return FailedPrecondition("store '" + db.path() + "' has schema version " +
                              std::to_string(*version) + ", older than version " +
                              std::to_string(LatestSchemaVersion()) +
                              "; open it once read-write to migrate it");
  }
  return Status::Ok();
}

}  // namespace placegraph::storage::sqlite
