#include "capi/status.h"

#include <exception>
#include <new>
#include <stdexcept>

#include "common/error.h"
#include "physics/free_wake.h"

namespace brownout::capi {
namespace {

// One message per thread, so threads driving their own states never see
// each other's errors.
thread_local std::string last_error;

}  // namespace

void set_last_error(const std::string& message) {
  // Assigning may allocate; an error message that cannot be stored is
  // dropped rather than thrown into C.
  try {
    last_error = message;
  } catch (...) {
    last_error.clear();
  }
}

void require_pointer(const void* p, const char* function, const char* name) {
  if (!p)
    throw ArgumentError{BROWNOUT_ERROR_NULL_ARGUMENT,
                        std::string(function) + ": " + name + " is NULL"};
}

void require_argument(bool ok, const char* function, const std::string& what) {
  if (!ok)
    throw ArgumentError{BROWNOUT_ERROR_INVALID_ARGUMENT, std::string(function) + ": " + what};
}

brownout_status guard_exception(const char* function) {
  // Called inside a catch block: rethrow to learn what was caught.
  const std::string prefix = std::string(function) + ": ";
  try {
    throw;
  } catch (const ArgumentError& e) {
    set_last_error(e.message);
    return e.status;
  } catch (const InputError& e) {
    set_last_error(prefix + e.what());
    return BROWNOUT_ERROR_BAD_INPUT;
  } catch (const SystemError& e) {
    set_last_error(prefix + e.what());
    return BROWNOUT_ERROR_SYSTEM;
  } catch (const physics::WakeDivergence& e) {
    set_last_error(prefix + e.what());
    return BROWNOUT_ERROR_SYSTEM;
  } catch (const std::invalid_argument& e) {
    set_last_error(prefix + e.what());
    return BROWNOUT_ERROR_INVALID_ARGUMENT;
  } catch (const std::bad_alloc&) {
    set_last_error(prefix + "out of memory");
    return BROWNOUT_ERROR_INTERNAL;
  } catch (const std::exception& e) {
    set_last_error(prefix + "internal error: " + e.what());
    return BROWNOUT_ERROR_INTERNAL;
  } catch (...) {
    set_last_error(prefix + "internal error: an unknown exception");
    return BROWNOUT_ERROR_INTERNAL;
  }
}

}  // namespace brownout::capi

extern "C" {

const char* brownout_last_error(void) { return brownout::capi::last_error.c_str(); }

const char* brownout_status_name(brownout_status status) {
  switch (status) {
    case BROWNOUT_OK:
      return "BROWNOUT_OK";
    case BROWNOUT_ERROR_NULL_ARGUMENT:
      return "BROWNOUT_ERROR_NULL_ARGUMENT";
    case BROWNOUT_ERROR_INVALID_ARGUMENT:
      return "BROWNOUT_ERROR_INVALID_ARGUMENT";
    case BROWNOUT_ERROR_BAD_INPUT:
      return "BROWNOUT_ERROR_BAD_INPUT";
    case BROWNOUT_ERROR_BUFFER_TOO_SMALL:
      return "BROWNOUT_ERROR_BUFFER_TOO_SMALL";
    case BROWNOUT_ERROR_SYSTEM:
      return "BROWNOUT_ERROR_SYSTEM";
    case BROWNOUT_ERROR_INTERNAL:
      return "BROWNOUT_ERROR_INTERNAL";
  }
  return "unknown brownout_status";
}

const char* brownout_version(void) { return BROWNOUT_VERSION_STRING; }

}  // extern "C"
