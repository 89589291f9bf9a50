#pragma once

#include <string>
#include <typeinfo>

namespace rcdpr::systems {

// The readable name of a C++ type ("std::__cxx11::basic_string<char, ...>" rather than the
// compiler's mangled "NSt7__cxx1112basic_string..."), for the messages of abstract ports, states
// and parameters.
std::string ReadableTypeName(const std::type_info& type);

}  // namespace rcdpr::systems
