#pragma once
/// \file file_reading.h
/// Whole-file reads with the errors every reader gives the same way.

#include <string>

#include <facedrive/core/result.h>

namespace fd {

/// The bytes of `path`; fails naming the path when it is a directory ("is a directory,
/// not <what>") or cannot be opened or read.
Result<std::string> readWholeFile(const std::string& path, const std::string& what);

}  // namespace fd
