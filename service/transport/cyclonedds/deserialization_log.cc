#include "service/transport/cyclonedds/deserialization_log.h"

#include <cinttypes>
#include <cstdio>
#include <map>
#include <mutex>
#include <vector>

#include <dds/dds.h>

namespace placegraph::transport::cyclonedds {
namespace {


std::mutex& WatchMutex() {
  static std::mutex mutex;
  return mutex;
}
std::map<uint64_t, UndecodableCallback>& Watches() {
  static std::map<uint64_t, UndecodableCallback> watches;
  return watches;
}

void Sink(void*, const dds_log_data_t* data) {
  // What Cyclone's default sink does with a line: stderr.
  std::fwrite(data->message, 1, data->size, stderr);
  if (data->size == 0 || data->message[data->size - 1] != '\n') std::fputc('\n', stderr);
  std::optional<DeserializationFailure> failure =
      ParseDeserializationFailure(std::string_view(data->message, data->size));
  if (!failure) return;
  std::vector<UndecodableCallback> callbacks;
  {
    std::lock_guard<std::mutex> lock(WatchMutex());
    for (const auto& [id, callback] : Watches()) callbacks.push_back(callback);
  }
  for (const auto& callback : callbacks) callback(failure->topic_name, failure->writer, failure->why);
}

}  // namespace

std::optional<DeserializationFailure> ParseDeserializationFailure(std::string_view line) {
  const size_t prefix = line.find("data(application");
  const size_t marker = line.find(": deserialization ");
  if (prefix == std::string_view::npos || marker == std::string_view::npos) return std::nullopt;
  const size_t guid_at = line.find("): ", prefix);
  if (guid_at == std::string_view::npos || guid_at > marker) return std::nullopt;
  unsigned parts[4];
  const std::string guid_text(line.substr(guid_at + 3, marker - guid_at - 3));
  if (std::sscanf(guid_text.c_str(), "%x:%x:%x:%x", &parts[0], &parts[1], &parts[2], &parts[3]) != 4) {
    return std::nullopt;
  }
  char hex[33];
  std::snprintf(hex, sizeof(hex), "%08x%08x%08x%08x", parts[0], parts[1], parts[2], parts[3]);
  const size_t names_at = marker + std::string_view(": deserialization ").size();
  const size_t failed_at = line.find(" failed", names_at);
  if (failed_at == std::string_view::npos) return std::nullopt;
  const std::string_view names = line.substr(names_at, failed_at - names_at);
  // "<topic>/<type>": topics hold slashes, type names ("placegraph::msg::Keyframe") do not.
  const size_t slash = names.rfind('/');
  if (slash == std::string_view::npos) return std::nullopt;
  std::string why = "Cyclone could not decode it";
  if (const size_t open = line.find('(', failed_at), close = line.rfind(')');
      open != std::string_view::npos && close != std::string_view::npos && close > open) {
    why += " (" + std::string(line.substr(open + 1, close - open - 1)) + ")";
  }
  return DeserializationFailure{hex, std::string(names.substr(0, slash)), std::move(why)};
}

uint64_t WatchDeserializationFailures(UndecodableCallback callback) {
  static uint64_t next_id = 0;
  static bool installed = false;
  std::lock_guard<std::mutex> lock(WatchMutex());
  if (!installed) {
    dds_set_log_sink(&Sink, nullptr);
    installed = true;
  }
  Watches()[++next_id] = std::move(callback);
  return next_id;
}

void StopWatching(uint64_t watch_id) {
  std::lock_guard<std::mutex> lock(WatchMutex());
  Watches().erase(watch_id);
}

}  // namespace placegraph::transport::cyclonedds
