#include "io/text_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

#include "core/error.h"

namespace ib {

std::string read_text_file(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0)
        throw input_error({path}, std::string("cannot open: ") + std::strerror(errno));
    if (S_ISDIR(st.st_mode)) throw input_error({path}, "is a directory, not a file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw input_error({path}, std::string("cannot open: ") + std::strerror(errno));
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) throw input_error({path}, "read error");
    return ss.str();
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
