#include "io/atomic_file.h"

#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/error.h"

namespace ib {

namespace fs = std::filesystem;

namespace {

Error output_error(const std::string& path, const std::string& what) {
    return Error(ErrorKind::Output, FileLoc{path}, what);
}

// Writes all of `content` to an open descriptor; errno on failure.
bool write_all(int fd, const std::string& content) {
    size_t done = 0;
    while (done < content.size()) {
        const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        done += size_t(n);
    }
    return true;
}

// A symlink's final target (relative links resolved against their folder).
std::string resolve_links(const std::string& path) {
    std::error_code ec;
    fs::path p = path;
    for (int depth = 0; depth < 32 && fs::is_symlink(fs::symlink_status(p, ec)); ++depth) {
        const fs::path to = fs::read_symlink(p, ec);
        if (ec) break;
        p = to.is_absolute() ? to : p.parent_path() / to;
    }
    return p.string();
}

// This machine's name as it goes into a temporary's name: letters, digits
// and '.', at most 64 characters ("host" when it has none).
std::string host_tag() {
    char name[256] = {};
    if (::gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') return "host";
    std::string tag;
    for (const char* c = name; *c && tag.size() < 64; ++c)
        tag += (std::isalnum((unsigned char)*c) || *c == '.') ? *c : '_';
    return tag;
}

// ".inbetween-HOST-PID-N.tmp": HOST and PID, or false for another name.
bool parse_temporary_name(const std::string& name, std::string& host, long& pid) {
    const std::string prefix = ".inbetween-", suffix = ".tmp";
    if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
        return false;
    const std::string middle = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    const size_t n_dash = middle.rfind('-');
    if (n_dash == std::string::npos || n_dash == 0) return false;
    const size_t pid_dash = middle.rfind('-', n_dash - 1);
    if (pid_dash == std::string::npos) return false;
    host = middle.substr(0, pid_dash);
    const std::string digits = middle.substr(pid_dash + 1, n_dash - pid_dash - 1);
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) return false;
    pid = std::stol(digits);
    return true;
}

}  // namespace

size_t remove_stale_temporaries(const std::string& folder) {
    std::error_code ec;
    fs::directory_iterator it(folder.empty() ? "." : folder, ec);
    if (ec) return 0;
    const std::string host = host_tag();
    size_t removed = 0;
    for (; it != fs::directory_iterator(); it.increment(ec)) {
        if (ec) break;
        std::string their_host;
        long pid = 0;
        if (!parse_temporary_name(it->path().filename().string(), their_host, pid) || their_host != host) continue;
        if (::kill(pid_t(pid), 0) == 0 || errno != ESRCH) continue;  // alive (or not ours to judge)
        if (::unlink(it->path().c_str()) == 0) ++removed;
    }
    return removed;
}

void write_file_atomic(const std::string& path, const std::string& content) {
    OutputSet set;
    set.write(path, content);
    set.commit();
}

void make_directories(const std::string& path) {
    std::error_code ec;
    fs::create_directories(path, ec);
    if (ec) throw output_error(path, "cannot create folder: " + ec.message());
    if (!fs::is_directory(path, ec)) throw output_error(path, "exists and is not a folder");
}

OutputSet::~OutputSet() {
    if (!committed_) rollback();
}

void OutputSet::write(const std::string& path, const std::string& content) {
    Staged s;
    s.path = path;
    s.target = resolve_links(path);
    // stat() follows links as open() will, also the kernel's (/proc/self/fd/1
    // names "pipe:[...]", no path resolve_links could follow).
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
        if (!S_ISFIFO(st.st_mode) && !S_ISCHR(st.st_mode))
            throw output_error(path, S_ISDIR(st.st_mode) ? "is a folder, not a file" : "is not a regular file");
        s.target = path;
        s.in_place = true;  // a pipe or device: streamed at commit
        s.content = content;
        staged_.push_back(std::move(s));
        return;
    }
    // A short name beside the target: a target name near the file system's
    // limit still has a temporary (and ".inbetween-" hides it from globs).
    const fs::path folder = fs::path(s.target).parent_path();
    if (host_.empty()) host_ = host_tag();
    const std::string name =
        ".inbetween-" + host_ + "-" + std::to_string(::getpid()) + "-" + std::to_string(staged_.size()) + ".tmp";
    s.temporary = (folder.empty() ? fs::path(name) : folder / name).string();
    const int fd = ::open(s.temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw output_error(path, std::string("cannot write: ") + std::strerror(errno));
    const bool ok = write_all(fd, content);
    const int err = errno;
    if (::close(fd) != 0 || !ok) {
        ::unlink(s.temporary.c_str());
        throw output_error(path, std::string("cannot write: ") + std::strerror(ok ? errno : err));
    }
    staged_.push_back(std::move(s));
}

void OutputSet::commit() {
    // Pipes and devices first: what cannot be staged is written before any
    // file lands, so a failing device leaves the files as they were.
    for (Staged& s : staged_) {
        if (!s.in_place) continue;
        const int fd = ::open(s.target.c_str(), O_WRONLY | O_CLOEXEC);
        if (fd < 0 || !write_all(fd, s.content)) {
            const int err = errno;
            if (fd >= 0) ::close(fd);
            fail_commit(s, err);
        }
        ::close(fd);
        written_.push_back(s.path);
    }
    for (size_t i = 0; i < staged_.size(); ++i) {
        Staged& s = staged_[i];
        if (!s.in_place) {
            if (::rename(s.temporary.c_str(), s.target.c_str()) != 0) {
                const int err = errno;
                staged_.erase(staged_.begin(), staged_.begin() + long(i));  // those landed: keep them
                fail_commit(staged_.front(), err);
            }
            s.temporary.clear();
            written_.push_back(s.path);
        }
    }
    staged_.clear();
    committed_ = true;
}

// The error is built before rollback() clears staged_: `s` is an element of
// it, and a message read from it afterwards was freed memory (garbage bytes on
// stderr, issue 42). Everything the error needs is copied first.
void OutputSet::fail_commit(const Staged& s, int err) {
    Error error = output_error(s.path, std::string("cannot write: ") + std::strerror(err));
    rollback();
    throw error;
}

void OutputSet::rollback() {
    for (const Staged& s : staged_)
        if (!s.temporary.empty()) ::unlink(s.temporary.c_str());
    staged_.clear();
}

void replace_folder(const std::string& dir, const std::vector<std::pair<std::string, std::string>>& files) {
    const fs::path target = fs::absolute(dir).lexically_normal();
    const fs::path staging = target.parent_path() / ("." + target.filename().string() + ".inbetween-update-" +
                                                      std::to_string(::getpid()));
    std::error_code ec;
    fs::remove_all(staging, ec);
    make_directories(staging.string());
    try {
        for (const auto& [name, content] : files) write_file_atomic((staging / name).string(), content);
    } catch (...) {
        fs::remove_all(staging, ec);
        throw;
    }
    if (!fs::exists(target, ec)) {
        if (::rename(staging.c_str(), target.c_str()) != 0) {
            const int err = errno;
            fs::remove_all(staging, ec);
            throw Error(ErrorKind::Output, FileLoc{dir}, std::string("cannot create: ") + std::strerror(err));
        }
        return;
    }
    // One atomic swap: a reader (or a kill) sees the old folder or the new one.
    if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) != 0) {
        const int err = errno;
        fs::remove_all(staging, ec);
        throw Error(ErrorKind::Output, FileLoc{dir}, std::string("cannot replace: ") + std::strerror(err));
    }
    fs::remove_all(staging, ec);  // now the old folder
}

}  // namespace ib
