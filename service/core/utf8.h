// Well-formed UTF-8 (RFC 3629) read one code point at a time. Ingest validation uses it for ids,
// the CLI to escape what is not printable text.
#ifndef PLACEGRAPH_SERVICE_CORE_UTF8_H_
#define PLACEGRAPH_SERVICE_CORE_UTF8_H_

#include <cstddef>
#include <string>
#include <string_view>

namespace placegraph::core {

// The code point at the start of `text` and its length in bytes; length 0 when `text` is empty
// or does not start with a well-formed sequence (overlong forms, surrogates, beyond U+10FFFF and
// stray continuation bytes are not).
struct CodePoint {
  char32_t value = 0;
  size_t length = 0;
};
CodePoint DecodeUtf8(std::string_view text);

// Control and formatting characters a terminal acts on or that make two texts look alike: C0
// (below U+0020), DEL, C1 (U+0080..U+009F), the line and paragraph separators U+2028/U+2029,
// the bidirectional marks and overrides (U+200E, U+200F, U+202A..U+202E, U+2066..U+2069) and the
// byte order mark U+FEFF.
bool IsControlCodePoint(char32_t value);

// `text` as printable UTF-8 that tells distinct texts apart: each byte of a control character
// (IsControlCodePoint) or of a malformed sequence becomes "\xNN" (lower-case hex) and a backslash
// becomes "\\"; everything else is kept. The CLI's tables and the daemon's reject ids use it.
std::string EscapeText(std::string_view text);

}  // namespace placegraph::core

#endif  // PLACEGRAPH_SERVICE_CORE_UTF8_H_
