// Files that are either whole or absent: write to a temporary beside the target, fsync,
// rename. A run killed at any point never leaves a half-written result.
#pragma once

#include <string>
#include <string_view>

namespace depbench::report {

/// Writes `contents` to `path` atomically. False with a message on failure.
bool WriteFileAtomic(const std::string& path, std::string_view contents, std::string* error);

/// Reads a whole file. False with a message on failure.
bool ReadFile(const std::string& path, std::string* contents, std::string* error);

}  // namespace depbench::report
