#pragma once

#include <string>

namespace rcdpr::systems::internal {

// Text helpers for GraphViz output: a double-quoted string, and a record-label field with the
// characters that structure records escaped.
std::string QuoteForGraphviz(const std::string& text);
std::string EscapeRecordField(const std::string& text);

}  // namespace rcdpr::systems::internal
