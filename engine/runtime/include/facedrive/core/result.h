#pragma once
/// \file result.h
/// Error values returned across facedrive's public API (no exceptions cross it).

#include <cassert>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

namespace fd {

/// What kind of failure an Error reports.
enum class ErrorCode {
    InvalidInput,  ///< malformed or inconsistent input data
    IoError,       ///< a file could not be opened, read or written
    Singular,      ///< a linear system cannot be solved (e.g. coincident feature points)
    Unsupported,   ///< valid input that this version does not handle
    Device,        ///< a Vulkan call failed
};

/// A failure: a code and a message naming the input, the place and the problem.
struct Error {
    ErrorCode code = ErrorCode::InvalidInput;
    std::string message;
    /// For ErrorCode::Device: the VkResult of the failed call (VK_ERROR_DEVICE_LOST = -4,
    /// VK_ERROR_OUT_OF_DEVICE_MEMORY = -2, ...), so a caller can tell a lost device from
    /// exhausted memory; 0 where no Vulkan call returned one.
    int32_t vkResult = 0;
    /// The option whose value the failure is about, by its name in facedrive's options
    /// structs ("neutralFrame", "stabilize", "captureUnits", "landmarks", ...), or empty:
    /// the message says what to change in the caller's words; a command line adds its
    /// flag, a Python binding its keyword.
    std::string option;
};

/// Either a value or an Error, like std::expected.
template <class T>
class [[nodiscard]] Result {
public:
    Result(T value) : m_value(std::move(value)) {}
    Result(Error error) : m_error(std::move(error)) {}

    bool ok() const { return m_value.has_value(); }
    explicit operator bool() const { return ok(); }

    T& value() & {
        assert(ok());
        return *m_value;
    }
    const T& value() const& {
        assert(ok());
        return *m_value;
    }
    T&& value() && {
        assert(ok());
        return std::move(*m_value);
    }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }

    const Error& error() const {
        assert(!ok());
        return m_error;
    }

private:
    std::optional<T> m_value;
    Error m_error;
};

/// Result of an operation that yields nothing but may fail.
template <>
class [[nodiscard]] Result<void> {
public:
    Result() = default;
    Result(Error error) : m_failed(true), m_error(std::move(error)) {}

    bool ok() const { return !m_failed; }
    explicit operator bool() const { return ok(); }
    const Error& error() const {
        assert(m_failed);
        return m_error;
    }

private:
    bool m_failed = false;
    Error m_error;
};

/// Shorthand for building an Error.
inline Error makeError(ErrorCode code, std::string message) { return Error{code, std::move(message), 0, {}}; }

/// An Error about the value of option `option` (Error::option).
inline Error makeOptionError(ErrorCode code, std::string option, std::string message) { return Error{code, std::move(message), 0, std::move(option)}; }

/// `error` with `prefix` before its message, everything else kept.
inline Error prefixed(Error error, const std::string& prefix) {
    error.message = prefix + error.message;
    return error;
}

}  // namespace fd
