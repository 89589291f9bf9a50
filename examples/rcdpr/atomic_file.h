#pragma once

#include <string>

namespace rcdpr::tool {

// Writes `contents` to `path` atomically: to "path.tmp" in the same directory first, then renamed
// over `path`, so a reader never sees a partial file. Throws std::runtime_error naming the path.
void WriteFileAtomically(const std::string& path, const std::string& contents);
// Renames a finished temporary file over `path` (for files written by other programs).
void ReplaceAtomically(const std::string& temporary_path, const std::string& path);

}  // namespace rcdpr::tool
