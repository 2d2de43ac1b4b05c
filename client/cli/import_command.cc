// `placegraph import --snapshot FILE --map NEW`: restores a snapshot written by `placegraph export
// --format snapshot` into placegraphd as the new map NEW (the import service, a chunk at a time).
// The new map is imported: served as the file holds it and never remapped (README "Exports").
//
// --json prints {"map_id": "NEW", "snapshot": "FILE", "bytes": 5120, "places": 12, "junctions": 8,
// "keyframes": 900}.

#include <filesystem>
#include <fstream>
#include <sstream>

#include "client/cli/command_interface.h"
#include "client/cli/json_writer.h"
#include "client/snapshot_transfer.h"

namespace placegraph::cli {
namespace {

class ImportCommand : public QueryCommand<core::ImportReply> {
 public:
  std::string name() const override { return "import"; }
  std::string synopsis() const override { return "import --snapshot FILE --map NEW"; }
  std::string summary() const override { return "restore a map snapshot into placegraphd as a new map"; }
  void DefineFlags(options::Flags* flags) const override {
    flags->DefineString("snapshot", "", "FILE", "snapshot file (placegraph export --format snapshot; required)");
    flags->DefineString("map", "", "NEW", "id of the new map (required; must not exist)");
  }
  Status CheckArguments(const options::Flags& flags) const override {
    const std::string file = flags.GetString("snapshot");
    if (file.empty()) return InvalidArgument("import needs --snapshot");
    if (flags.GetString("map").empty()) return InvalidArgument("import needs --map");
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) return InvalidArgument("--snapshot '" + file + "': no such file");
    return Status::Ok();
  }
  Result<core::ImportReply> Query(Client& client, const options::Flags& flags) const override {
    const std::string file = flags.GetString("snapshot");
    std::ifstream in(file, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    if (!in) return Internal("cannot read '" + file + "'");
    return SendMapSnapshot(client, flags.GetString("map"), bytes.str());
  }
  void Print(const core::ImportReply& reply, const options::Flags& flags, bool json, std::ostream& out) const override {
    std::error_code ec;
    const uint64_t bytes = std::filesystem::file_size(flags.GetString("snapshot"), ec);
    if (json) {
      JsonWriter w;
      w.BeginObject()
          .Field("map_id", flags.GetString("map"))
          .Field("snapshot", flags.GetString("snapshot"))
          .Field("bytes", ec ? uint64_t{0} : bytes)
          .Field("places", reply.places)
          .Field("junctions", reply.junctions)
          .Field("keyframes", reply.keyframes)
          .EndObject();
      out << w.str() << "\n";
      return;
    }
    out << "imported map " << flags.GetString("map") << " from " << flags.GetString("snapshot") << ": "
        << reply.places << " places, " << reply.junctions << " junctions, " << reply.keyframes << " keyframes\n";
  }
};

}  // namespace

std::unique_ptr<CommandInterface> CreateImportCommand() { return std::make_unique<ImportCommand>(); }

}  // namespace placegraph::cli
