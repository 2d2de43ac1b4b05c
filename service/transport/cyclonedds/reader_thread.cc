#include "service/transport/cyclonedds/reader_thread.h"

#include <cassert>
#include <utility>


namespace placegraph::transport::cyclonedds {
namespace {

// Samples taken per dds_take: enough to amortise the call, few enough to bound the loan.
constexpr int32_t kTakeBatch = 32;

}  // namespace

Status CycloneError(const std::string& what, dds_return_t code) {
  return Unavailable(what + ": " + dds_strretcode(code));
}

Result<std::unique_ptr<ReaderThread>> ReaderThread::Start(const void* owner,
                                                          dds_entity_t participant,
                                                          dds_entity_t reader, Handler handler) {
  const dds_entity_t waitset = dds_create_waitset(participant);
  if (waitset < 0) return CycloneError("Cyclone DDS refused a waitset", waitset);
  const dds_entity_t data = dds_create_readcondition(reader, DDS_ANY_STATE);
  if (data < 0) return CycloneError("Cyclone DDS refused a read condition", data);
  const dds_entity_t stop = dds_create_guardcondition(participant);
  if (stop < 0) return CycloneError("Cyclone DDS refused a guard condition", stop);
  for (dds_entity_t condition : {data, stop}) {
    if (dds_return_t rc = dds_waitset_attach(waitset, condition, condition); rc != DDS_RETCODE_OK) {
      return CycloneError("Cyclone DDS refused to attach a condition to a waitset", rc);
    }
  }
  std::unique_ptr<ReaderThread> thread(
      new ReaderThread(owner, reader, waitset, stop, std::move(handler)));
  thread->thread_ = std::thread([raw = thread.get()] { raw->Run(); });
  return thread;
}

ReaderThread::ReaderThread(const void* owner, dds_entity_t reader, dds_entity_t waitset,
                           dds_entity_t stop, Handler handler)
    : owner_(owner),
      reader_(reader),
      waitset_(waitset),
      stop_condition_(stop),
      handler_(std::move(handler)) {}

ReaderThread::~ReaderThread() { Stop(); }

void ReaderThread::Stop() {
  assert(std::this_thread::get_id() != thread_.get_id() && "a handler cannot stop its own thread");
  if (!thread_.joinable()) return;
  stopping_ = true;
  dds_set_guardcondition(stop_condition_, true);
  thread_.join();
}

void ReaderThread::Run() {
  current_owner_ = owner_;
  while (!stopping_) {
    // An error (the waitset deleted under us) ends the loop like a stop does.
    if (dds_waitset_wait(waitset_, nullptr, 0, DDS_INFINITY) < 0) break;
    if (!stopping_) TakeAll();
  }
}

void ReaderThread::TakeAll() {
  void* samples[kTakeBatch];
  dds_sample_info_t infos[kTakeBatch];
  while (!stopping_) {
    // A null first pointer asks Cyclone to loan its own buffers (no copy, no allocation here).
    samples[0] = nullptr;
    const dds_return_t taken = dds_take(reader_, samples, infos, kTakeBatch, kTakeBatch);
    if (taken <= 0) return;
    for (int32_t i = 0; i < taken && !stopping_; ++i) {
      // Samples without valid data only announce a writer's departure or an unregistration.
      if (infos[i].valid_data) handler_(samples[i]);
    }
    dds_return_loan(reader_, samples, taken);
  }
}

}  // namespace placegraph::transport::cyclonedds
