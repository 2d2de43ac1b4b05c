// `placegraph map create NAME`: creates a map; a map that already exists counts as success.
//
// --json prints one object:
//   {"map_id": "lab", "created": true}    the map is new
//   {"map_id": "lab", "created": false}   it already existed (exit status 0 all the same)

#include "client/cli/command_interface.h"
#include "client/cli/json_writer.h"

namespace placegraph::cli {
namespace {

class MapCreateCommand : public MapQueryCommand {
 public:
  std::string name() const override { return "map create"; }
  std::string synopsis() const override { return "map create NAME"; }
  std::string summary() const override { return "create map NAME (fine if it exists)"; }
  std::vector<std::string> positional_names() const override { return {"NAME"}; }

  Result<core::MapQueryReply> Query(Client& client, const options::Flags& flags) const override {
    return client.CreateMap(flags.positional()[0]);
  }
  // Scripts run "map create" before every start; an existing map is what they wanted.
  bool TreatsAsSuccess(ErrorCode code) const override { return code == ErrorCode::kAlreadyExists; }

  void Print(const core::MapQueryReply& reply, const options::Flags& flags, bool json,
             std::ostream& out) const override {
    const std::string& map_id = flags.positional()[0];
    const bool created = reply.status.code() != ErrorCode::kAlreadyExists;
    if (json) {
      JsonWriter writer;
      writer.BeginObject().Field("map_id", map_id).Field("created", created).EndObject();
      out << writer.str() << "\n";
    } else if (created) {
      out << "created map " << map_id << "\n";
    } else {
      out << "map " << map_id << " exists\n";
    }
  }
};

}  // namespace

std::unique_ptr<CommandInterface> CreateMapCreateCommand() {
  return std::make_unique<MapCreateCommand>();
}

}  // namespace placegraph::cli
