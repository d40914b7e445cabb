// Invariant checks: IB_CHECK is always on and throws an Internal error (the
// library never aborts or exits the process); IB_DCHECK only in debug builds.
#pragma once

#include "core/error.h"

#define IB_CHECK(cond)                                                        \
    do {                                                                      \
        if (!(cond))                                                          \
            throw ::ib::Error(::ib::ErrorKind::Internal,                      \
                              std::string("check failed: " #cond " at ") +   \
                                  __FILE__ + ":" + std::to_string(__LINE__)); \
    } while (0)

#ifndef NDEBUG
#define IB_DCHECK(cond) IB_CHECK(cond)
#else
#define IB_DCHECK(cond) \
    do {                \
    } while (0)
#endif
