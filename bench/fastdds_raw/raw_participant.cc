#include "bench/fastdds_raw/raw_participant.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/rtps/flowcontrol/FlowControllerDescriptor.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

namespace placegraph::bench::fastdds_raw {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

constexpr const char* kTopicNames[2] = {"placegraph/bench/raw/keyframes",
                                        "placegraph/bench/raw/detections"};

template <typename Qos>
void ApplyCommon(const RawSettings& settings, int32_t history, Qos& qos) {
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = settings.keep_all ? dds::KEEP_ALL_HISTORY_QOS : dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = history;
  qos.resource_limits().max_samples = history;
  qos.resource_limits().max_instances = 1;
  qos.resource_limits().max_samples_per_instance = history;
  qos.resource_limits().allocated_samples = 64;
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
  if (!settings.shared_memory) qos.data_sharing().off();
}

constexpr int32_t kReaderHistory = 200000;
constexpr const char* kFlowController = "placegraph_bench_flow";

}  // namespace

class RawParticipant::Listener final : public dds::DataReaderListener {
 public:
  Listener(int topic, std::function<void(int)> on_sample)
      : topic_(topic), on_sample_(std::move(on_sample)) {}
  void on_data_available(dds::DataReader* reader) override {
    Octets sample;
    dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) on_sample_(topic_);
    }
  }

 private:
  const int topic_;
  const std::function<void(int)> on_sample_;
};

Result<std::unique_ptr<RawParticipant>> RawParticipant::Create(const RawSettings& settings,
                                                              const std::string& name) {
  if (Status s = settings.Validate(); !s.ok()) return s;
  auto* factory = dds::DomainParticipantFactory::get_instance();
  if (factory->load_profiles() != ReturnCode_t::RETCODE_OK) {
    return FailedPrecondition("Fast DDS could not load FASTRTPS_DEFAULT_PROFILES_FILE");
  }
  dds::DomainParticipantQos qos = factory->get_default_participant_qos();
  if (qos.transport().use_builtin_transports || qos.transport().user_transports.empty()) {
    return FailedPrecondition(
        "the Fast DDS profile is not the loopback one (builtin transports); set "
        "FASTRTPS_DEFAULT_PROFILES_FILE to deploy/dds/fastdds_loopback.xml");
  }
  qos.name(name);
  for (auto& transport : qos.transport().user_transports) {
    auto udp = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(transport);
    if (!udp) continue;
    auto tuned = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(*udp);
    tuned->sendBufferSize = static_cast<uint32_t>(settings.socket_buffer_bytes);
    tuned->receiveBufferSize = static_cast<uint32_t>(settings.socket_buffer_bytes);
    transport = tuned;
  }
  if (settings.flow_bytes_per_10ms > 0) {
    auto flow = std::make_shared<eprosima::fastdds::rtps::FlowControllerDescriptor>();
    flow->name = kFlowController;
    flow->max_bytes_per_period = settings.flow_bytes_per_10ms;
    flow->period_ms = 10;
    qos.flow_controllers().push_back(flow);
  }
  if (settings.shared_memory) {
    qos.transport().user_transports.push_back(
        std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
  }
  dds::DomainParticipant* participant = factory->create_participant(settings.domain_id, qos);
  if (participant == nullptr) return Unavailable("Fast DDS refused to create a participant");
  std::unique_ptr<RawParticipant> result(new RawParticipant(settings, participant));
  dds::TypeSupport type(new OctetsType(static_cast<uint32_t>(
      std::max(settings.keyframe_bytes, settings.detection_bytes))));
  if (type.register_type(participant) != ReturnCode_t::RETCODE_OK) {
    return Unavailable("Fast DDS refused to register the octets type");
  }
  for (int t = 0; t < 2; ++t) {
    result->topics_[t] =
        participant->create_topic(kTopicNames[t], type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    if (result->topics_[t] == nullptr) return Unavailable("Fast DDS refused to create a topic");
  }
  return result;
}

RawParticipant::RawParticipant(const RawSettings& settings, dds::DomainParticipant* p)
    : settings_(settings), participant_(p) {}

RawParticipant::~RawParticipant() {
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

Status RawParticipant::CreateWriters() {
  dds::Publisher* publisher = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  if (publisher == nullptr) return Unavailable("Fast DDS refused to create a publisher");
  dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
  ApplyCommon(settings_, settings_.history, qos);
  qos.reliable_writer_qos().times.heartbeatPeriod =
      eprosima::fastrtps::Duration_t(settings_.heartbeat_ms / 1000.0);
  // A full KEEP_ALL history waits for acknowledgements rather than refusing.
  qos.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(30, 0);
  if (settings_.asynchronous) qos.publish_mode().kind = dds::ASYNCHRONOUS_PUBLISH_MODE;
  if (settings_.flow_bytes_per_10ms > 0) qos.publish_mode().flow_controller_name = kFlowController;
  for (int t = 0; t < 2; ++t) {
    writers_[t] = publisher->create_datawriter(topics_[t], qos);
    if (writers_[t] == nullptr) return Unavailable("Fast DDS refused to create a writer");
  }
  return Status::Ok();
}

Status RawParticipant::CreateReaders(std::function<void(int)> on_sample) {
  dds::Subscriber* subscriber = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (subscriber == nullptr) return Unavailable("Fast DDS refused to create a subscriber");
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  // The reader takes every sample at once; its bound only has to hold what arrives meanwhile.
  ApplyCommon(settings_, kReaderHistory, qos);
  for (int t = 0; t < 2; ++t) {
    listeners_[t] = std::make_unique<Listener>(t, on_sample);
    if (subscriber->create_datareader(topics_[t], qos, listeners_[t].get()) == nullptr) {
      return Unavailable("Fast DDS refused to create a reader");
    }
  }
  return Status::Ok();
}

int RawParticipant::MatchedReaders(int topic) const {
  dds::PublicationMatchedStatus status;
  if (writers_[topic] == nullptr ||
      writers_[topic]->get_publication_matched_status(status) != ReturnCode_t::RETCODE_OK) {
    return 0;
  }
  return status.current_count;
}

Status RawParticipant::Write(int topic, Octets& sample) {
  const ReturnCode_t code =
      writers_[topic]->write(&sample, eprosima::fastrtps::rtps::c_InstanceHandle_Unknown);
  if (code == ReturnCode_t::RETCODE_OK) return Status::Ok();
  return Unavailable(std::string("Fast DDS refused a write on ") + kTopicNames[topic] +
                     " (return code " + std::to_string(code()) + ")");
}

}  // namespace placegraph::bench::fastdds_raw
