#include "core/text.h"

#include <charconv>

#include <cctype>
#include <cstdint>
#include <filesystem>

namespace ib {

std::string printable_utf8(const std::string& s, bool keep_controls) {
    static const char kReplacement[] = "\xEF\xBF\xBD";
    std::string out;
    out.reserve(s.size());
    size_t i = 0;
    while (i < s.size()) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        if (c < 0x80) {
            const bool control = !keep_controls && ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f);
            if (control) out += kReplacement;
            else out += char(c);
            ++i;
            continue;
        }
        // Length and smallest code point of the sequence a lead byte starts.
        const int n = c >= 0xf0 && c <= 0xf4 ? 4 : c >= 0xe0 ? 3 : c >= 0xc2 && c <= 0xdf ? 2 : 0;
        uint32_t cp = n == 4 ? c & 0x07u : n == 3 ? c & 0x0fu : c & 0x1fu;
        bool ok = n > 0 && i + size_t(n) <= s.size();
        for (int k = 1; ok && k < n; ++k) {
            const unsigned char d = static_cast<unsigned char>(s[i + size_t(k)]);
            ok = (d & 0xc0) == 0x80;
            cp = (cp << 6) | (d & 0x3fu);
        }
        const uint32_t min_cp = n == 4 ? 0x10000 : n == 3 ? 0x800 : 0x80;
        ok = ok && cp >= min_cp && cp <= 0x10ffff && !(cp >= 0xd800 && cp <= 0xdfff) &&
             (keep_controls || !(cp >= 0x80 && cp < 0xa0));
        if (ok) {
            out.append(s, i, size_t(n));
            i += size_t(n);
        } else {
            out += kReplacement;
            ++i;
        }
    }
    return out;
}

std::string xml_escaped(const std::string& s) {
    std::string out;
    for (char c : printable_utf8(s)) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            // As references, so that a parser's line-end and attribute
            // normalization gives them back unchanged.
            case '\t': out += "&#9;"; break;
            case '\n': out += "&#10;"; break;
            case '\r': out += "&#13;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string_view trim_blanks(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return s;
}

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

std::string base64(const std::string& bytes) {
    static const char* const kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const size_t n = std::min<size_t>(3, bytes.size() - i);
        uint32_t v = 0;
        for (size_t k = 0; k < 3; ++k) v = v << 8 | (k < n ? uint8_t(bytes[i + k]) : 0u);
        for (size_t k = 0; k < 4; ++k) out += k <= n ? kDigits[(v >> (18 - 6 * k)) & 63] : '=';
    }
    return out;
}

// The whole of `text` as a T, by std::from_chars.
template <class T>
static std::optional<T> parse_whole(std::string_view text) {
    T v{};
    const char* end = text.data() + text.size();
    const auto [stop, ec] = std::from_chars(text.data(), end, v);
    if (text.empty() || ec != std::errc() || stop != end) return std::nullopt;
    return v;
}

std::optional<double> parse_number(std::string_view text) { return parse_whole<double>(text); }

std::optional<long> parse_integer(std::string_view text) { return parse_whole<long>(text); }

}  // namespace ib
