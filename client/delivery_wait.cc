#include "client/delivery_wait.h"

#include <thread>

namespace placegraph {

Status WaitUntilDelivered(Client& client, transport::Topic topic, std::chrono::steady_clock::time_point deadline) {
  constexpr std::chrono::milliseconds kSlice{500};
  while (std::chrono::steady_clock::now() < deadline) {
    Result<bool> delivered = client.transport().ReleaseDeliveredHistory(topic, kSlice);
    if (!delivered.ok()) return delivered.status();
    if (*delivered) return Status::Ok();
    // Not written or no reader matched yet: ReleaseDeliveredHistory returned at once.
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return Timeout("DDS had not delivered every sample on " + transport::TopicName(topic) + " by the deadline");
}

}  // namespace placegraph
