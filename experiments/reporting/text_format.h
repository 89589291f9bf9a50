#pragma once

#include <string>
#include <vector>

namespace rcdpr::experiments {

// printf into a std::string (for table rows and progress lines; at most 1,023 characters).
std::string StringPrintf(const char* format, ...) __attribute__((format(printf, 1, 2)));

// "a, b, c" (with separator ", ").
std::string Join(const std::vector<std::string>& items, const std::string& separator);

}  // namespace rcdpr::experiments
