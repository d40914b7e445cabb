// Writing outputs so that a failure never leaves a half-written file and
// never destroys what was there (oiiotool's way): each regular file goes to a
// temporary name beside it; only when every file of a run is written are the
// temporaries renamed into place. Symbolic links are followed (the link
// stays, its target is replaced); FIFOs and devices (`/dev/null`,
// `/dev/stdout`) are written in place at commit, never renamed over.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace ib {

// Writes `content` to `path` as a one-file OutputSet; throws an Output error
// naming the path.
void write_file_atomic(const std::string& path, const std::string& content);

// Creates a folder (and its parents); throws an Output error when impossible.
void make_directories(const std::string& path);

// Removes the temporaries that a run on this machine left in `folder` when
// it was killed (".inbetween-HOST-PID-N.tmp" of this host whose process is
// gone); another machine's, or a live process's, are left alone. Returns how
// many were removed.
size_t remove_stale_temporaries(const std::string& folder);

// The files of one run: all of them land, or none does and the folder keeps
// what it held.
class OutputSet {
public:
    OutputSet() = default;
    OutputSet(const OutputSet&) = delete;
    OutputSet& operator=(const OutputSet&) = delete;
    ~OutputSet();

    // Stages a file: a temporary beside a regular (or new) file, the content
    // kept for a FIFO or device. An existing folder or other non-file at
    // `path` is an Output error.
    void write(const std::string& path, const std::string& content);
    // Writes the in-place targets, then renames every temporary into place.
    // A failure removes the temporaries not yet renamed and throws (a
    // failing device: before any file has landed).
    void commit();
    // Removes every temporary (also done by the destructor without commit()).
    void rollback();
    // The paths written, once committed.
    const std::vector<std::string>& written() const { return written_; }

private:
    struct Staged {
        std::string path;       // as given
        std::string target;     // where the bytes land (a symlink's target)
        std::string temporary;  // regular files: the staged bytes
        bool in_place = false;  // a FIFO or device: `content` written at commit
        std::string content;
    };
    // Throws the Output error for `s` (an element of staged_) after rollback().
    [[noreturn]] void fail_commit(const Staged& s, int err);

    std::vector<Staged> staged_;
    std::vector<std::string> written_;
    std::string host_;  // this machine's name in temporaries' names
    bool committed_ = false;
};

// Replaces `dir` with a folder holding exactly `files` (name, content): the
// new folder is written beside it, then swapped in with one rename
// (renameat2 RENAME_EXCHANGE), so a failure or a kill leaves the old one.
void replace_folder(const std::string& dir, const std::vector<std::pair<std::string, std::string>>& files);


}  // namespace ib
