// Reads a text file line by line through zlib, gzip'd or plain (zlib reads both), so a CARMEN
// log can be read as it is shipped (LOG.gz). The CARMEN log reader is its one caller.
#ifndef PLACEGRAPH_CLIENT_REPLAY_GZIP_LINES_H_
#define PLACEGRAPH_CLIENT_REPLAY_GZIP_LINES_H_

#include <filesystem>
#include <functional>
#include <string_view>

#include "service/core/status.h"

namespace placegraph::replay {

// Calls `visit` with every line of `path` (without its '\n' or "\r\n"), in order; a last line
// without a newline is a line too. Stops early when `visit` returns false. Errors: kNotFound when
// the file cannot be opened, kInvalidArgument naming the line when the gzip stream is corrupt or
// cut short.
Status ForEachLine(const std::filesystem::path& path, const std::function<bool(std::string_view)>& visit);

}  // namespace placegraph::replay

#endif  // PLACEGRAPH_CLIENT_REPLAY_GZIP_LINES_H_
