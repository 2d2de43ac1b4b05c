// `placegraph config`: the options the daemon runs with, as a config file (`key = value  # comment`
// lines in `placegraphd --print-config` order), so `placegraph config > placegraphd.conf` keeps them.
//
// --json prints one object:
//   {"options": [{"key": "max-batch-delay-ms", "value": "20", "comment": "longest wait ..."}, ...]}
#include "client/cli/command_interface.h"
#include "client/cli/json_writer.h"
#include "service/options/option_table.h"

namespace placegraph::cli {
namespace {

class ConfigCommand : public QueryCommand<core::ConfigReply> {
 public:
  std::string name() const override { return "config"; }
  std::string synopsis() const override { return "config"; }
  std::string summary() const override {
    return "the options placegraphd runs with, as a config file";
  }

  Result<core::ConfigReply> Query(Client& client, const options::Flags& flags) const override {
    return client.GetConfig();
  }

  void Print(const core::ConfigReply& reply, const options::Flags& flags, bool json,
             std::ostream& out) const override {
    if (json) {
      JsonWriter writer;
      writer.BeginObject().Key("options").BeginArray();
      for (const core::ConfigEntry& entry : reply.entries) {
        writer.BeginObject()
            .Field("key", entry.key)
            .Field("value", entry.value)
            .Field("comment", entry.comment)
            .EndObject();
      }
      writer.EndArray().EndObject();
      out << writer.str() << "\n";
      return;
    }
    out << options::FormatConfig(reply.entries);
  }
};

}  // namespace

std::unique_ptr<CommandInterface> CreateConfigCommand() {
  return std::make_unique<ConfigCommand>();
}

}  // namespace placegraph::cli
