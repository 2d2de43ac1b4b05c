// One thread per Cyclone DDS reader that waits for its samples and hands each valid one to a
// handler, one at a time, until stopped. The Participant starts one per reader it creates, so
// handlers never run on Cyclone's own receive or delivery threads and may publish, subscribe or
// call freely; a slow handler holds up only its own topic.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_READER_THREAD_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_READER_THREAD_H_

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <dds/dds.h>

#include "service/core/status.h"
#include "service/transport/writer_partitions.h"

namespace placegraph::transport::cyclonedds {

// A failed Cyclone call as a Status: kUnavailable "<what>: <Cyclone's reason>".
Status CycloneError(const std::string& what, dds_return_t code);

class ReaderThread {
 public:
  // Takes every sample `reader` holds, calling `handler` with each valid one (void* points to the
  // reader's C sample type, valid for the call's duration) and its writer's GUID (32 hex digits,
  // empty when Cyclone cannot tell). `owner` identifies the transport.
  using Handler = std::function<void(const void* sample, const std::string& writer)>;

  // Creates the waitset (under `participant`) and starts the thread. Samples are read into
  // buffers of `type` that are zeroed after each use, so a string's bytes after its first NUL are
  // what the sample held, never an earlier sample's (the conversions read a bounded string to its
  // last non-NUL byte). Each new writer's partitions go to `partitions` (the participant's, which
  // outlives the thread). kUnavailable when Cyclone refuses the waitset or its conditions.
  static Result<std::unique_ptr<ReaderThread>> Start(const void* owner, dds_entity_t participant,
                                                     dds_entity_t reader,
                                                     const dds_topic_descriptor_t* type,
                                                     WriterPartitions* partitions, Handler handler);

  // Stop()s. The waitset and conditions are deleted with the participant.
  ~ReaderThread();
  ReaderThread(const ReaderThread&) = delete;
  ReaderThread& operator=(const ReaderThread&) = delete;

  // Waits for a handler call in progress, then ends the thread; no handler runs afterwards.
  // Must not be called from this thread's own handler.
  void Stop();

  // The owner whose handler runs on the calling thread, nullptr outside handlers.
  static const void* CurrentOwner() { return current_owner_; }

 private:
  ReaderThread(const void* owner, dds_entity_t reader, dds_entity_t waitset, dds_entity_t stop,
               const dds_topic_descriptor_t* type, WriterPartitions* partitions, Handler handler);
  void Run();
  void TakeAll();
  // The GUID of the writer behind `publication`, looked up once per writer (recording its
  // partitions then).
  const std::string& WriterOf(dds_instance_handle_t publication);

  const void* const owner_;
  const dds_entity_t reader_;
  const dds_entity_t waitset_;
  const dds_entity_t stop_condition_;
  const dds_topic_descriptor_t* const type_;
  WriterPartitions* const partitions_;
  const Handler handler_;
  std::vector<void*> samples_;  // kTakeBatch zeroed samples of type_, this thread's only
  std::map<dds_instance_handle_t, std::string> writers_;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
  static inline thread_local const void* current_owner_ = nullptr;
};

}  // namespace placegraph::transport::cyclonedds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_READER_THREAD_H_
