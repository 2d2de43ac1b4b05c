// `placegraph map create NAME [--categories a,b,...] [--category-prior a=P,...]`: creates a map
// with its place categories (README "Place categories by Bayesian filtering"); a map that already
// exists counts as success (its categories unchanged).
//
// --json prints one object:
//   {"map_id": "lab", "created": true}    the map is new
//   {"map_id": "lab", "created": false}   it already existed (exit status 0 all the same)

#include "client/cli/category_list_flags.h"
#include "client/cli/command_interface.h"
#include "client/cli/json_writer.h"

namespace placegraph::cli {
namespace {

class MapCreateCommand : public MapQueryCommand {
 public:
  std::string name() const override { return "map create"; }
  std::string synopsis() const override { return "map create NAME [--categories LIST] [--category-prior NAME=P,...]"; }
  std::string summary() const override { return "create map NAME (fine if it exists)"; }
  std::vector<std::string> positional_names() const override { return {"NAME"}; }

  void DefineFlags(options::Flags* flags) const override {
    flags->DefineString("categories", "", "LIST",
                        "the map's place categories, comma-separated, in the order robots' classifier vectors follow "
                        "(default: office,corridor,kitchen,meeting_room,lab,hall,washroom,storage)");
    flags->DefineString("category-prior", "", "NAME=P,...",
                        "prior probability of categories (the rest share what is left; default: uniform)");
  }
  Status CheckArguments(const options::Flags& flags) const override {
    return ParseCategoryFlags(flags.GetString("categories"), flags.GetString("category-prior")).status();
  }
  Result<core::MapQueryReply> Query(Client& client, const options::Flags& flags) const override {
    Result<core::MapCategories> categories =
        ParseCategoryFlags(flags.GetString("categories"), flags.GetString("category-prior"));
    if (!categories.ok()) return categories.status();
    return client.CreateMap(flags.positional()[0], *categories);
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
