#include "io/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fcntl.h>
#include <unistd.h>

#include "core/error.h"

namespace ib {

static Error output_error(const std::string& path, const std::string& what) {
    return Error(ErrorKind::Output, FileLoc{path}, what);
}

void write_file_atomic(const std::string& path, const std::string& content) {
    const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw output_error(path, std::string("cannot write: ") + std::strerror(errno));
    size_t done = 0;
    while (done < content.size()) {
        const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            const int err = errno;
            ::close(fd);
            ::unlink(tmp.c_str());
            throw output_error(path, std::string("cannot write: ") + std::strerror(err));
        }
        done += size_t(n);
    }
    if (::close(fd) != 0) {
        const int err = errno;
        ::unlink(tmp.c_str());
        throw output_error(path, std::string("cannot write: ") + std::strerror(err));
    }
    if (::rename(tmp.c_str(), path.c_str()) != 0) {
        const int err = errno;
        ::unlink(tmp.c_str());
        throw output_error(path, std::string("cannot write: ") + std::strerror(err));
    }
}

void make_directories(const std::string& path) {
    std::error_code ec;
    std::filesystem::create_directories(path, ec);
    if (ec) throw output_error(path, "cannot create folder: " + ec.message());
    if (!std::filesystem::is_directory(path, ec)) throw output_error(path, "exists and is not a folder");
}

OutputSet::~OutputSet() {
    if (!committed_) rollback();
}

void OutputSet::write(const std::string& path, const std::string& content) {
    write_file_atomic(path, content);
    written_.push_back(path);
}

void OutputSet::rollback() {
    for (const std::string& p : written_) ::unlink(p.c_str());
    written_.clear();
}

}  // namespace ib
