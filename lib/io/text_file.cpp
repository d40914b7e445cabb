#include "io/text_file.h"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

#include "core/error.h"

namespace ib {

std::string read_text_file(const std::string& path, size_t max_bytes) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0)
        throw input_error({path}, std::string("cannot open: ") + std::strerror(errno));
    if (S_ISDIR(st.st_mode)) throw input_error({path}, "is a directory, not a file");
    const auto too_large = [&] {
        return input_error({path}, "larger than the input limit of " + std::to_string(max_bytes >> 20) + " MiB");
    };
    if (S_ISREG(st.st_mode) && size_t(st.st_size) > max_bytes) throw too_large();
    std::ifstream in(path, std::ios::binary);
    if (!in) throw input_error({path}, std::string("cannot open: ") + std::strerror(errno));
    // Read in chunks, so a pipe or device stops at the limit.
    std::string text;
    char chunk[1 << 16];
    while (in) {
        in.read(chunk, sizeof chunk);
        const size_t n = size_t(in.gcount());
        if (text.size() + n > max_bytes) throw too_large();
        text.append(chunk, n);
    }
    if (in.bad()) throw input_error({path}, "read error");
    return text;
}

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

void line_column(const std::string& text, size_t offset, int& line, int& column) {
    line = 1;
    column = 1;
    const size_t end = std::min(offset, text.size());
    for (size_t i = 0; i < end; ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
}

}  // namespace ib
