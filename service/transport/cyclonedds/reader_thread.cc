#include "service/transport/cyclonedds/reader_thread.h"

#include <cassert>
#include <cstdio>
#include <cstring>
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
                                                          dds_entity_t reader,
                                                          const dds_topic_descriptor_t* type,
                                                          WriterPartitions* partitions,
                                                          Handler handler) {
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
      new ReaderThread(owner, reader, waitset, stop, type, partitions, std::move(handler)));
  thread->thread_ = std::thread([raw = thread.get()] { raw->Run(); });
  return thread;
}

ReaderThread::ReaderThread(const void* owner, dds_entity_t reader, dds_entity_t waitset,
                           dds_entity_t stop, const dds_topic_descriptor_t* type,
                           WriterPartitions* partitions, Handler handler)
    : owner_(owner),
      reader_(reader),
      waitset_(waitset),
      stop_condition_(stop),
      type_(type),
      partitions_(partitions),
      handler_(std::move(handler)) {
  for (int32_t i = 0; i < kTakeBatch; ++i) samples_.push_back(dds_alloc(type_->m_size));
}

ReaderThread::~ReaderThread() {
  Stop();
  for (void* sample : samples_) dds_sample_free(sample, type_, DDS_FREE_ALL);
}

const std::string& ReaderThread::WriterOf(dds_instance_handle_t publication) {
  auto it = writers_.find(publication);
  if (it != writers_.end()) return it->second;
  std::string guid;
  if (dds_builtintopic_endpoint_t* endpoint = dds_get_matched_publication_data(reader_, publication)) {
    char hex[3];
    for (uint8_t byte : endpoint->key.v) {
      std::snprintf(hex, sizeof(hex), "%02x", byte);
      guid += hex;
    }
    uint32_t count = 0;
    char** names = nullptr;
    std::vector<std::string> partitions;
    if (dds_qget_partition(endpoint->qos, &count, &names)) {
      for (uint32_t i = 0; i < count; ++i) {
        partitions.emplace_back(names[i]);
        dds_free(names[i]);
      }
      dds_free(names);
    }
    partitions_->Record(guid, std::move(partitions));
    dds_builtintopic_free_endpoint(endpoint);
  }
  // Writers come and go over months: forget them all now and then rather than grow.
  if (writers_.size() >= 4096) writers_.clear();
  return writers_.emplace(publication, std::move(guid)).first->second;
}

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
  dds_sample_info_t infos[kTakeBatch];
  while (!stopping_) {
    // Into this thread's own zeroed samples, not Cyclone's loans: a loaned sample keeps bytes of
    // earlier samples after a string's NUL.
    const dds_return_t taken = dds_take(reader_, samples_.data(), infos, kTakeBatch, kTakeBatch);
    if (taken <= 0) return;
    for (int32_t i = 0; i < taken; ++i) {
      // Samples without valid data only announce a writer's departure or an unregistration.
      if (infos[i].valid_data && !stopping_) handler_(samples_[i], WriterOf(infos[i].publication_handle));
      dds_sample_free(samples_[i], type_, DDS_FREE_CONTENTS);
      std::memset(samples_[i], 0, type_->m_size);
    }
  }
}

}  // namespace placegraph::transport::cyclonedds
