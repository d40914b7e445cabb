// Invariant checks: IB_CHECK is always on and throws an Internal error (the
// library never aborts or exits the process).
#pragma once

#include "core/error.h"

#define IB_CHECK(cond)                                                        \
    do {                                                                      \
        if (!(cond))                                                          \
            throw ::ib::Error(::ib::ErrorKind::Internal,                      \
                              std::string("check failed: " #cond " at ") +   \
                                  __FILE__ + ":" + std::to_string(__LINE__)); \
    } while (0)

