// Text copied from inputs into outputs: made well-formed, and escaped for XML.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace ib {

// `s` as well-formed UTF-8: every invalid byte sequence becomes U+FFFD, and
// so does every control character other than tab, line feed and carriage
// return unless `keep_controls` (JSON escapes them; XML 1.0 cannot hold
// them). For names copied from inputs into output files.
std::string printable_utf8(const std::string& s, bool keep_controls = false);

// `s` as XML character data or attribute text: printable_utf8, with
// & < > " escaped.
std::string xml_escaped(const std::string& s);

// `s` without leading and trailing white space.
std::string_view trim_blanks(std::string_view s);

// `bytes` in base64 (RFC 4648, with padding), as a data: URI holds them.
std::string base64(const std::string& bytes);

// A path's extension in lower case, with its dot (".svg"); empty when none.
std::string lower_extension(const std::string& path);

// The whole of `text` as a number (std::from_chars: no blanks, no leading
// '+'; "inf" and "nan" read as such), or nullopt.
std::optional<double> parse_number(std::string_view text);
// The whole of `text` as a decimal integer, or nullopt.
std::optional<long> parse_integer(std::string_view text);

}  // namespace ib
