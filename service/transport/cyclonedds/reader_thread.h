// One thread per Cyclone DDS reader that waits for its samples and hands each valid one to a
// handler, one at a time, until stopped. The Participant starts one per reader it creates, so
// handlers never run on Cyclone's own receive or delivery threads and may publish, subscribe or
// call freely; a slow handler holds up only its own topic.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_READER_THREAD_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_READER_THREAD_H_

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include <dds/dds.h>

#include "service/core/status.h"

namespace placegraph::transport::cyclonedds {

// A failed Cyclone call as a Status: kUnavailable "<what>: <Cyclone's reason>".
Status CycloneError(const std::string& what, dds_return_t code);

class ReaderThread {
 public:
  // Takes every sample `reader` holds, calling `handler` with each valid one (void* points to the
  // reader's C sample type, loaned for the call's duration). `owner` identifies the transport.
  using Handler = std::function<void(const void* sample)>;

  // Creates the waitset (under `participant`) and starts the thread. kUnavailable when Cyclone
  // refuses the waitset or its conditions.
  static Result<std::unique_ptr<ReaderThread>> Start(const void* owner, dds_entity_t participant,
                                                     dds_entity_t reader, Handler handler);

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
               Handler handler);
  void Run();
  void TakeAll();

  const void* const owner_;
  const dds_entity_t reader_;
  const dds_entity_t waitset_;
  const dds_entity_t stop_condition_;
  const Handler handler_;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
  static inline thread_local const void* current_owner_ = nullptr;
};

}  // namespace placegraph::transport::cyclonedds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_READER_THREAD_H_
