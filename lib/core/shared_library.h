// A shared library opened at run time (dlopen), so that a run loads the
// heavy optional dependencies (OSMesa / EGL and their LLVM, OpenImageIO and
// its ~260 libraries) only when it needs them (docs/performance.md, "Startup").
#pragma once

#include <string>
#include <vector>

namespace ib {

class SharedLibrary {
public:
    // Opens the first of `candidates` (file names searched the loader's way,
    // or paths) that loads. Throws a Usage error naming `what` and every
    // loader message when none does: a missing optional part of the
    // installation is the machine's limit, not a bug.
    SharedLibrary(const std::string& what, const std::vector<std::string>& candidates);
    ~SharedLibrary();
    SharedLibrary(const SharedLibrary&) = delete;
    SharedLibrary& operator=(const SharedLibrary&) = delete;

    // The address of `name`, or null when the library has none.
    void* find(const char* name) const;
    // The address of `name` as a function pointer; throws a Usage error
    // naming the library when it is missing.
    template <class Function>
    Function get(const char* name) const {
        return reinterpret_cast<Function>(require(name));
    }
    // The candidate that loaded.
    const std::string& path() const { return path_; }

private:
    void* require(const char* name) const;
    std::string what_, path_;
    void* handle_ = nullptr;
};

}  // namespace ib
