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
