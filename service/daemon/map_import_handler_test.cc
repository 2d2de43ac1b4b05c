// The import and snapshot handlers over a real SQLite store (no DDS): a snapshot imported as a new
// map reads back as the same bytes, and every refused import leaves the store as it was.
#include "service/daemon/map_import_handler.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "client/process/child_process.h"
#include "service/daemon/imported_map.h"
#include "service/daemon/map_snapshot_reader.h"
#include "service/daemon/snapshot_handler.h"
#include "service/snapshot/snapshot_codec.h"
#include "service/snapshot/snapshot_test_data.h"
#include "service/transport/wire_bounds.h"
#include "storage/sqlite/sqlite_map_store.h"

namespace placegraph::daemon {
namespace {

using ::testing::HasSubstr;

core::ImportRequest OneChunk(const std::string& map_id, const std::string& bytes, uint64_t upload = 7) {
  return {map_id, upload, 0, 1, bytes.size(), std::vector<uint8_t>(bytes.begin(), bytes.end())};
}

class MapImportHandlerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    storage::MapStoreOptions options;
    options.path = dir_ + "/map.db";
    auto opened = storage::sqlite::SqliteMapStore::Open(options);
    ASSERT_TRUE(opened.ok()) << opened.status().ToString();
    store_ = std::move(*opened);
  }
  void TearDown() override {
    if (store_) EXPECT_TRUE(store_->Close().ok());
    process::RemoveTree(dir_);
  }
  std::vector<std::string> Maps() {
    std::vector<std::string> ids;
    const Result<std::vector<core::MapInfo>> maps = store_->ListMaps();
    for (const core::MapInfo& m : maps.value()) ids.push_back(m.map_id);
    return ids;
  }

  const std::string dir_ = process::MakeTempDir("placegraph-map-import-handler");
  std::unique_ptr<storage::MapStoreInterface> store_;
  std::vector<std::string> imported_;
};

TEST_F(MapImportHandlerTest, AnImportedMapReadsBackAsTheSameSnapshot) {
  MapImportHandler handler(store_.get(), [this](const std::string& m) { imported_.push_back(m); });
  const std::string bytes = snapshot::EncodeSnapshot(snapshot::TestSnapshot());
  const core::ImportReply reply = handler.Handle(OneChunk("office-copy", bytes));
  ASSERT_TRUE(reply.status.ok()) << reply.status.ToString();
  EXPECT_TRUE(reply.imported);
  EXPECT_EQ(reply.places, 4u);
  EXPECT_EQ(reply.junctions, 3u);
  EXPECT_EQ(reply.keyframes, 6u);
  EXPECT_EQ(imported_, std::vector<std::string>{"office-copy"});
  Result<snapshot::MapSnapshot> read = ReadMapSnapshot(*store_, "office-copy");
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  EXPECT_EQ(read->map_id, "office");  // the map the snapshot was of
  EXPECT_TRUE(snapshot::EncodeSnapshot(*read) == bytes);
  EXPECT_EQ(ImportedFrom(*store_, "office-copy").value(), std::optional<std::string>("office"));
  // The places listing the store answers: robots from the keyframe rows, histogram as imported.
  const Result<std::vector<core::PlaceInfo>> listed = store_->ListPlaces("office-copy");
  ASSERT_TRUE(listed.ok());
  const std::vector<core::PlaceInfo>& places = *listed;
  ASSERT_EQ(places.size(), 4u);
  EXPECT_EQ(places[1].robots, (std::vector<std::string>{"r1", "r2"}));
  EXPECT_EQ(places[0].objects[0], (core::ObjectCount{72, 2, 2}));
}

TEST_F(MapImportHandlerTest, TwoUploadsEachMakeTheirMap) {
  MapImportHandler handler(store_.get(), nullptr);
  const std::string bytes = snapshot::EncodeSnapshot(snapshot::TestSnapshot());
  core::ImportReply a = handler.Handle(OneChunk("a", bytes, 1));
  core::ImportReply b = handler.Handle(OneChunk("b", bytes, 2));
  EXPECT_TRUE(a.imported && b.imported) << a.status.ToString() << b.status.ToString();
  EXPECT_EQ(Maps(), (std::vector<std::string>{"a", "b"}));
}

TEST_F(MapImportHandlerTest, AnExistingMapIsRefusedAndKept) {
  MapImportHandler handler(store_.get(), nullptr);
  const std::string bytes = snapshot::EncodeSnapshot(snapshot::TestSnapshot());
  ASSERT_TRUE(handler.Handle(OneChunk("office", bytes, 1)).imported);
  const core::ImportReply again = handler.Handle(OneChunk("office", bytes, 2));
  EXPECT_EQ(again.status.code(), ErrorCode::kAlreadyExists);
  EXPECT_FALSE(again.imported);
  EXPECT_EQ(handler.refused(), 1u);
}

TEST_F(MapImportHandlerTest, AFileThatIsNoSnapshotChangesNothing) {
  MapImportHandler handler(store_.get(), nullptr);
  const core::ImportReply reply = handler.Handle(OneChunk("junk", "definitely not protobuf \xff\xff"));
  EXPECT_EQ(reply.status.code(), ErrorCode::kInvalidArgument);
  EXPECT_THAT(reply.status.message(), HasSubstr("import: "));
  EXPECT_TRUE(Maps().empty());
  EXPECT_EQ(handler.refused(), 1u);
}

TEST_F(MapImportHandlerTest, AnInconsistentSnapshotChangesNothing) {
  MapImportHandler handler(store_.get(), nullptr);
  snapshot::MapSnapshot s = snapshot::TestSnapshot();
  s.place_edges[0].to = 77;
  const core::ImportReply reply = handler.Handle(OneChunk("bad", snapshot::EncodeSnapshot(s)));
  EXPECT_THAT(reply.status.message(), HasSubstr("place edge 1 joins 1 and 77"));
  EXPECT_TRUE(Maps().empty());
}

TEST_F(MapImportHandlerTest, ChunksOutOfOrderOrOfTheWrongSizeAreRefused) {
  MapImportHandler handler(store_.get(), nullptr);
  const uint64_t total = 2 * transport::idl::kMaxSnapshotChunkBytes + 10;
  core::ImportRequest first{"big", 5, 0, 3, total, std::vector<uint8_t>(transport::idl::kMaxSnapshotChunkBytes, 1)};
  EXPECT_TRUE(handler.Handle(first).status.ok());
  EXPECT_EQ(handler.Handle(first).chunks_received, 1u);  // a repeat of the last chunk
  core::ImportRequest skipped = first;
  skipped.chunk_index = 2;
  skipped.chunk.resize(10);
  EXPECT_THAT(handler.Handle(skipped).status.message(), HasSubstr("expected chunk 1"));
  // The upload was dropped: its next chunk is of no upload.
  skipped.chunk_index = 1;
  EXPECT_THAT(handler.Handle(skipped).status.message(), HasSubstr("not begun"));
  core::ImportRequest lying{"big", 6, 0, 1, total, {}};
  EXPECT_THAT(handler.Handle(lying).status.message(), HasSubstr("make 3 chunks, not 1"));
  EXPECT_TRUE(Maps().empty());
}

TEST_F(MapImportHandlerTest, ASnapshotLargerThanTheBoundIsRefusedAtItsFirstChunk) {
  MapImportOptions options;
  options.max_snapshot_bytes = 1000;
  MapImportHandler handler(store_.get(), nullptr, options);
  EXPECT_THAT(handler.Handle(OneChunk("big", std::string(1001, 'x'))).status.message(),
              HasSubstr("larger than the 1000"));
}

// A snapshot of three chunks: sent as `placegraph import` sends it, fetched back as `placegraph
// export` fetches it, the same bytes.
TEST_F(MapImportHandlerTest, ASnapshotOfSeveralChunksGoesInAndComesBackWhole) {
  snapshot::MapSnapshot big = snapshot::TestSnapshot();
  for (uint64_t k = 4; big.keyframes.size() < 30000; ++k) {
    big.keyframes.push_back(snapshot::TestKeyframe("r3", k, 0, 0.001 * static_cast<double>(k), 1.0 / static_cast<double>(k)));
  }
  const std::string bytes = snapshot::EncodeSnapshot(big);
  constexpr size_t kChunk = transport::idl::kMaxSnapshotChunkBytes;
  const uint32_t chunks = static_cast<uint32_t>((bytes.size() + kChunk - 1) / kChunk);
  ASSERT_GE(chunks, 2u) << bytes.size() << " bytes";
  MapImportHandler handler(store_.get(), nullptr);
  core::ImportReply reply;
  for (uint32_t i = 0; i < chunks; ++i) {
    const std::string part = bytes.substr(i * kChunk, kChunk);
    reply = handler.Handle({"big", 11, i, chunks, bytes.size(), std::vector<uint8_t>(part.begin(), part.end())});
    ASSERT_TRUE(reply.status.ok()) << reply.status.ToString();
    EXPECT_EQ(reply.imported, i + 1 == chunks);
  }
  EXPECT_EQ(reply.keyframes, 30000u);
  SnapshotHandler snapshots(store_.get());
  core::SnapshotReply first = snapshots.Handle({"big", 0, 0});
  ASSERT_TRUE(first.status.ok()) << first.status.ToString();
  EXPECT_EQ(first.chunk_count, chunks);
  std::string fetched(first.chunk.begin(), first.chunk.end());
  for (uint32_t i = 1; i < first.chunk_count; ++i) {
    const core::SnapshotReply next = snapshots.Handle({"big", first.snapshot_id, i});
    ASSERT_TRUE(next.status.ok()) << next.status.ToString();
    fetched.append(next.chunk.begin(), next.chunk.end());
  }
  EXPECT_EQ(fetched.size(), bytes.size());
  EXPECT_TRUE(fetched == bytes);
}

TEST_F(MapImportHandlerTest, SnapshotHandlerServesChunksOfOneKeptSnapshot) {
  MapImportHandler handler(store_.get(), nullptr);
  ASSERT_TRUE(handler.Handle(OneChunk("office", snapshot::EncodeSnapshot(snapshot::TestSnapshot()))).imported);
  SnapshotHandler snapshots(store_.get());
  const core::SnapshotReply first = snapshots.Handle({"office", 0, 0});
  ASSERT_TRUE(first.status.ok()) << first.status.ToString();
  EXPECT_EQ(first.chunk_count, 1u);
  EXPECT_EQ(first.total_bytes, first.chunk.size());
  EXPECT_EQ(snapshots.Handle({"office", first.snapshot_id, 0}).chunk, first.chunk);
  EXPECT_EQ(snapshots.Handle({"office", first.snapshot_id, 1}).status.code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(snapshots.Handle({"office", 999, 0}).status.code(), ErrorCode::kNotFound);
  EXPECT_EQ(snapshots.Handle({"nowhere", 0, 0}).status.code(), ErrorCode::kNotFound);
  // Newer exports replace the oldest kept snapshot.
  for (size_t i = 0; i < SnapshotHandler::kKeptSnapshots; ++i) snapshots.Handle({"office", 0, 0});
  EXPECT_EQ(snapshots.Handle({"office", first.snapshot_id, 0}).status.code(), ErrorCode::kNotFound);
}

}  // namespace
}  // namespace placegraph::daemon
