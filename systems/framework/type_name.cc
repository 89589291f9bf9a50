#include "systems/framework/type_name.h"

#include <cxxabi.h>

#include <cstdlib>
#include <memory>

namespace rcdpr::systems {

std::string ReadableTypeName(const std::type_info& type) {
  int status = 0;
  const std::unique_ptr<char, void (*)(void*)> demangled(abi::__cxa_demangle(type.name(), nullptr, nullptr, &status),
                                                         std::free);
  return status == 0 && demangled != nullptr ? std::string(demangled.get()) : std::string(type.name());
}

}  // namespace rcdpr::systems
