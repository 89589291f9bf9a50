#include "systems/framework/graphviz_text.h"

namespace rcdpr::systems::internal {

std::string QuoteForGraphviz(const std::string& text) {
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

std::string EscapeRecordField(const std::string& text) {
  std::string escaped;
  for (char c : text) {
    if (c == '{' || c == '}' || c == '|' || c == '<' || c == '>' || c == '"' || c == '\\') escaped += '\\';
    escaped += c;
  }
  return escaped;
}

}  // namespace rcdpr::systems::internal
