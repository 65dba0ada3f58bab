#pragma once
// Reading liblo's received arguments in the tests: they lie in the message 4-byte aligned,
// lo_arg's members need 8, so values are copied out rather than read through it.
#include <cstring>

#include <lo/lo.h>

namespace fd::test {

template <class T>
T oscValue(const lo_arg* argument) {
    T value;
    std::memcpy(&value, argument, sizeof value);
    return value;
}

inline const char* oscString(const lo_arg* argument) { return reinterpret_cast<const char*>(argument); }

}  // namespace fd::test
