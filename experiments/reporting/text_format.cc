#include "experiments/reporting/text_format.h"

#include <cstdarg>
#include <cstdio>

namespace rcdpr::experiments {

std::string StringPrintf(const char* format, ...) {
  char buffer[1024];
  va_list arguments;
  va_start(arguments, format);
  std::vsnprintf(buffer, sizeof(buffer), format, arguments);
  va_end(arguments);
  return buffer;
}

std::string Join(const std::vector<std::string>& items, const std::string& separator) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i) text += (i > 0 ? separator : "") + items[i];
  return text;
}

}  // namespace rcdpr::experiments
