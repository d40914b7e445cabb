// Reading whole input files with errors that name the file.
#pragma once

#include <string>

namespace ib {

// Inputs larger than this are refused (a key, scene, lattice or Frite
// document is kilobytes to a few megabytes); pipes and devices are read up
// to it too, so `/dev/zero` cannot make a run read forever.
constexpr size_t kMaxInputBytes = size_t(256) << 20;

// The bytes of a file; throws an Input error naming the file when it cannot
// be opened or read, or holds more than `max_bytes`.
std::string read_text_file(const std::string& path, size_t max_bytes = kMaxInputBytes);

// Line and column (1-based) of a byte offset in a text.
void line_column(const std::string& text, size_t offset, int& line, int& column);

}  // namespace ib
