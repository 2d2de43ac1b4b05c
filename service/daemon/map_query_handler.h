// Answers map_query requests (status, maps, create map, keyframes, places) for placegraphd.
// Runs on a transport thread; reads the store's read connection and the ingest counters.
#ifndef PLACEGRAPH_SERVICE_DAEMON_MAP_QUERY_HANDLER_H_
#define PLACEGRAPH_SERVICE_DAEMON_MAP_QUERY_HANDLER_H_

#include <chrono>
#include <functional>

#include "service/core/queries.h"
#include "service/core/service_messages.h"
#include "service/ingest/ingest_pipeline.h"
#include "storage/map_store_interface.h"

namespace placegraph::daemon {

class MapQueryHandler {
 public:
  using EventSink = std::function<void(core::MapEvent)>;
  // All pointers outlive the handler.
  MapQueryHandler(storage::MapStoreInterface* store, ingest::IngestPipeline* pipeline,
                  EventSink on_event, uint32_t default_tail, uint32_t max_tail);

  // Never throws; every failure is the reply's status.
  core::MapQueryReply Handle(const core::MapQueryRequest& request);

 private:
  core::MapQueryReply StatusReport();
  core::MapQueryReply ListMaps();
  core::MapQueryReply CreateMap(const core::MapQueryRequest& request);
  core::MapQueryReply ListKeyframes(const core::MapQueryRequest& request);
  core::MapQueryReply ListPlaces(const core::MapQueryRequest& request);
  core::MapQueryReply GetPlace(const core::MapQueryRequest& request);
  // kNotFound unless map_id names a stored map.
  Status CheckMapExists(const std::string& map_id);

  storage::MapStoreInterface* const store_;
  ingest::IngestPipeline* const pipeline_;
  const EventSink on_event_;
  const uint32_t default_tail_;
  const uint32_t max_tail_;
  const std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
};

}  // namespace placegraph::daemon

#endif  // PLACEGRAPH_SERVICE_DAEMON_MAP_QUERY_HANDLER_H_
