#include "client/replay/gzip_lines.h"

#include <zlib.h>

#include <array>
#include <cstring>
#include <memory>
#include <string>

namespace placegraph::replay {
namespace {

struct GzCloser {
  void operator()(gzFile_s* file) const { gzclose(file); }
};

}  // namespace

Status ForEachLine(const std::filesystem::path& path, const std::function<bool(std::string_view)>& visit) {
  std::unique_ptr<gzFile_s, GzCloser> file(gzopen(path.c_str(), "rb"));
  if (!file) return NotFound("cannot open " + path.string() + ": " + std::strerror(errno));
  gzbuffer(file.get(), 1 << 17);
  std::array<char, 1 << 16> chunk{};
  std::string line;
  size_t line_number = 0;
  auto emit = [&] {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return visit(line);
  };
  while (gzgets(file.get(), chunk.data(), static_cast<int>(chunk.size())) != nullptr) {
    const size_t n = std::strlen(chunk.data());
    line.append(chunk.data(), n);
    if (n > 0 && chunk[n - 1] == '\n') {
      line.pop_back();
      if (!emit()) return Status::Ok();
      line.clear();
    }
  }
  int code = Z_OK;
  const char* message = gzerror(file.get(), &code);
  if (code != Z_OK && code != Z_STREAM_END) {
    return InvalidArgument(path.string() + ": " + (code == Z_BUF_ERROR ? "gzip stream cut short" : message) +
                           " after line " + std::to_string(line_number));
  }
  if (!line.empty()) emit();
  return Status::Ok();
}

}  // namespace placegraph::replay
