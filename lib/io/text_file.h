// Reading whole input files with errors that name the file.
#pragma once

#include <string>

namespace ib {

// The bytes of a file; throws an Input error naming the file when it cannot
// be opened or read.
std::string read_text_file(const std::string& path);

// Line and column (1-based) of a byte offset in a text.
void line_column(const std::string& text, size_t offset, int& line, int& column);

}  // namespace ib
