// A DataReaderListener that takes every sample its reader holds and hands each valid one to a
// handler, one at a time, until Close(). FastDdsTransport installs one per reader it creates.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_SAMPLE_LISTENER_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_SAMPLE_LISTENER_H_

#include <functional>
#include <mutex>
#include <utility>

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

namespace placegraph::transport::fastdds {

// The part FastDdsTransport needs of every listener: stop it, and know whether the calling thread
// is inside one of its own handlers.
class ClosableListener : public eprosima::fastdds::dds::DataReaderListener {
 public:
  // `owner` identifies the transport the listener belongs to (see CurrentOwner()).
  explicit ClosableListener(const void* owner) : owner_(owner) {}

  // Waits for a handler call in progress, then makes every later callback a no-op, so no handler
  // runs once the owner's destructor has passed this point. Must not be called from the handler.
  void Close() {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }

  // The owner whose handler runs on the calling thread, nullptr outside handlers. Fast DDS 2.9
  // deadlocks when a reader's callback creates an entity of the same participant (the receive
  // thread holds the lock that creation needs), and a reply can never reach a Call made from
  // the thread that would deliver it; the owner uses this to refuse both.
  static const void* CurrentOwner() { return current_owner_; }

 protected:
  // Marks the calling thread as running `owner_`'s handler for the scope's lifetime.
  class HandlerScope {
   public:
    explicit HandlerScope(const void* owner) : previous_(current_owner_) { current_owner_ = owner; }
    ~HandlerScope() { current_owner_ = previous_; }

   private:
    const void* const previous_;
  };

  const void* const owner_;
  // Held for a whole on_data_available: Fast DDS may call it from several receive threads, and
  // the transport promises one sample at a time per topic.
  std::mutex mutex_;
  bool closed_ = false;

 private:
  static inline thread_local const void* current_owner_ = nullptr;
};

template <typename Wire>
class SampleListener final : public ClosableListener {
 public:
  using Handler = std::function<void(const Wire&)>;
  SampleListener(const void* owner, Handler handler)
      : ClosableListener(owner), handler_(std::move(handler)) {}

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    std::lock_guard<std::mutex> lock(mutex_);
    HandlerScope scope(owner_);
    Wire sample;
    eprosima::fastdds::dds::SampleInfo info;
    while (!closed_ && reader->take_next_sample(&sample, &info) ==
                           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      // Samples without valid data only announce a writer's disposal or departure.
      if (info.valid_data) handler_(sample);
    }
  }

 private:
  Handler handler_;
};

}  // namespace placegraph::transport::fastdds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_SAMPLE_LISTENER_H_
