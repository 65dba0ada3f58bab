#pragma once
// facedrive's errors as Python exceptions: facedrive.Error (a RuntimeError) carrying the
// library's message, prefixed by the keyword argument it is about where there is one.
#include <stdexcept>
#include <string>

#include <facedrive/core/result.h>

namespace fd::python {

/// Thrown by the bindings, raised in Python as facedrive.Error.
struct FacedriveError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// The keyword argument of the Python API that the library's option name means ("" where none).
std::string keywordOf(const std::string& option);

/// Throws `error` as FacedriveError.
[[noreturn]] void raise(const Error& error);

template <class T>
T unwrap(Result<T> result) {
    if (!result) raise(result.error());
    if constexpr (!std::is_void_v<T>) return std::move(*result);
}

}  // namespace fd::python
