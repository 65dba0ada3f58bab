// The C interface's statuses and messages.
#include <facedrive/core/quoted_text.h>
#include <facedrive/version.h>
#include "handles.h"

namespace fd::c {
namespace {
thread_local std::string lastError;
}

fd_status statusOf(ErrorCode code) {
    switch (code) {
        case ErrorCode::InvalidInput: return FD_INVALID_INPUT;
        case ErrorCode::IoError: return FD_IO_ERROR;
        case ErrorCode::Singular: return FD_SINGULAR;
        case ErrorCode::Unsupported: return FD_UNSUPPORTED;
        case ErrorCode::Device: return FD_DEVICE_ERROR;
    }
    return FD_INTERNAL_ERROR;
}

fd_status fail(std::string* slot, fd_status status, std::string message) {
    (slot ? *slot : lastError) = printable(message);
    return status;
}

fd_status checkCount(std::string* slot, const char* call, size_t count, size_t expected) {
    if (count == expected) return FD_OK;
    return fail(slot, FD_INVALID_ARGUMENT, std::string(call) + ": count is " + std::to_string(count) + ", and the call takes " + std::to_string(expected));
}

}  // namespace fd::c

extern "C" {

uint32_t fd_version(void) { return FD_HEADER_VERSION; }
const char* fd_version_string(void) { return FACEDRIVE_VERSION_STRING; }
const char* fd_last_error(void) { return fd::c::lastError.c_str(); }

}  // extern "C"
