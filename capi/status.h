#pragma once
// The C API's error boundary: every exported function runs its body through
// `guarded`, which turns each exception into a status and the thread's
// last-error message, so none crosses into C.

#include <string>
#include <utility>

#include "capi/brownout.h"

namespace brownout::capi {

// A refused argument: the status to return and what to say.
struct ArgumentError {
  brownout_status status;
  std::string message;
};

// Throws ArgumentError(BROWNOUT_ERROR_NULL_ARGUMENT) naming `name` when p is null.
void require_pointer(const void* p, const char* function, const char* name);
// Throws ArgumentError(BROWNOUT_ERROR_INVALID_ARGUMENT) with `function: what` unless ok.
void require_argument(bool ok, const char* function, const std::string& what);

void set_last_error(const std::string& message);

// Runs body(); maps what it throws to a status (InputError: bad input,
// SystemError and a diverged wake: system, std::invalid_argument: invalid
// argument, anything else: internal), prefixed with the function's name.
brownout_status guard_exception(const char* function);

template <class Body>
brownout_status guarded(const char* function, Body&& body) noexcept {
  try {
    std::forward<Body>(body)();
    set_last_error("");
    return BROWNOUT_OK;
  } catch (...) {
    return guard_exception(function);
  }
}

}  // namespace brownout::capi
