#include "core/error.h"

namespace ib {

std::string FileLoc::str() const {
    std::string s = filename;
    if (line > 0) {
        s += ":" + std::to_string(line);
        if (column > 0) s += ":" + std::to_string(column);
    } else if (!pointer.empty()) {
        s += ":" + pointer;
    }
    return s;
}

static std::string compose(const FileLoc& loc, const std::string& message) {
    std::string where = loc.str();
    return where.empty() ? message : where + ": " + message;
}

Error::Error(ErrorKind kind, FileLoc loc, const std::string& message)
    : std::runtime_error(compose(loc, message)),
      kind_(kind),
      loc_(std::move(loc)),
      message_(message) {}

Error::Error(ErrorKind kind, const std::string& message)
    : std::runtime_error(message), kind_(kind), message_(message) {}

}  // namespace ib
