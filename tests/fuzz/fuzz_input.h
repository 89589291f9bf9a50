#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "learning/common/checkpoint.h"

namespace rcdpr::fuzz {

// How the binary fuzzers read their input: the first byte chooses what the rest is. Even: a whole
// file, as found on disk (this reaches the header checks). Odd: a payload, which the harness wraps
// in a valid header and checksum (CheckpointFileBytes), so that mutations reach the payload
// parsers behind the checksum that random bytes almost never match.
inline std::string FileBytes(const uint8_t* data, size_t size, learning::CheckpointKind kind) {
  if (size == 0) return {};
  const std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  return (data[0] & 1) != 0 ? learning::CheckpointFileBytes(kind, rest) : rest;
}

}  // namespace rcdpr::fuzz
