#include "core/shared_library.h"

#include <dlfcn.h>

#include "core/error.h"

namespace ib {

SharedLibrary::SharedLibrary(const std::string& what, const std::vector<std::string>& candidates) : what_(what) {
    std::string failures;
    for (const std::string& c : candidates) {
        // RTLD_NODELETE: drivers (Mesa's LLVM) register handlers that must
        // outlive dlclose; the library stays mapped until the process ends.
        handle_ = ::dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
        if (handle_) {
            path_ = c;
            return;
        }
        const char* e = ::dlerror();
        failures += "; " + (e ? std::string(e) : c + ": cannot be loaded");
    }
    throw Error(ErrorKind::Usage, what + " cannot be loaded" + failures);
}

SharedLibrary::~SharedLibrary() {
    if (handle_) ::dlclose(handle_);
}

void* SharedLibrary::find(const char* name) const { return ::dlsym(handle_, name); }

void* SharedLibrary::require(const char* name) const {
    void* p = find(name);
    if (!p) throw Error(ErrorKind::Usage, what_ + " (" + path_ + ") has no " + name);
    return p;
}

}  // namespace ib
