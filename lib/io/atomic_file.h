// Writing outputs so that a failure never leaves a half-written file
// (oiiotool's way): each file goes to a temporary name in the same folder and
// is renamed into place; an OutputSet removes what it wrote unless committed.
#pragma once

#include <string>
#include <vector>

namespace ib {

// Writes `content` to `path` atomically; throws an Output error naming the path.
void write_file_atomic(const std::string& path, const std::string& content);

// Creates a folder (and its parents); throws an Output error when impossible.
void make_directories(const std::string& path);

// The files of one run: all of them land, or none is left behind.
class OutputSet {
public:
    OutputSet() = default;
    OutputSet(const OutputSet&) = delete;
    OutputSet& operator=(const OutputSet&) = delete;
    ~OutputSet();

    void write(const std::string& path, const std::string& content);
    void commit() { committed_ = true; }
    // Removes every file written so far (also done by the destructor when
    // commit() was not called).
    void rollback();
    const std::vector<std::string>& written() const { return written_; }

private:
    std::vector<std::string> written_;
    bool committed_ = false;
};

}  // namespace ib
