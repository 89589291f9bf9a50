#include "learning/checkpoint.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "systems/io/atomic_file.h"

namespace rcdpr::learning {
namespace {

std::string KindName(uint32_t kind) {
  switch (kind) {
    case static_cast<uint32_t>(CheckpointKind::kTraining):
      return "a training checkpoint";
    case static_cast<uint32_t>(CheckpointKind::kPolicy):
      return "a policy file";
    default:
      return "of unknown kind " + std::to_string(kind);
  }
}

std::string Hex(uint64_t value) {
  char buffer[24];
  std::snprintf(buffer, sizeof(buffer), "0x%016llx", static_cast<unsigned long long>(value));
  return buffer;
}

template <typename T>
T Load(const std::string& bytes, size_t offset) {
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof(T));
  return value;
}

template <typename T>
void Store(T value, std::string* bytes) {
  bytes->append(reinterpret_cast<const char*>(&value), sizeof(T));
}

std::string ErrnoText() { return std::strerror(errno); }

}  // namespace

void CheckpointMetadata::WriteTo(BinaryWriter* writer) const {
  writer->WriteU64(strings.size());
  for (const auto& [key, value] : strings) {
    writer->WriteString(key);
    writer->WriteString(value);
  }
  writer->WriteU64(vectors.size());
  for (const auto& [key, value] : vectors) {
    writer->WriteString(key);
    writer->WriteFloats(value.data(), value.size());
  }
}

CheckpointMetadata CheckpointMetadata::ReadFrom(BinaryReader* reader) {
  CheckpointMetadata metadata;
  const uint64_t num_strings = reader->ReadU64("metadata string count");
  for (uint64_t i = 0; i < num_strings; ++i) {
    std::string key = reader->ReadString("metadata key");
    metadata.strings[key] = reader->ReadString("metadata string");
  }
  const uint64_t num_vectors = reader->ReadU64("metadata vector count");
  for (uint64_t i = 0; i < num_vectors; ++i) {
    std::string key = reader->ReadString("metadata key");
    metadata.vectors[key] = reader->ReadFloatVector("metadata vector");
  }
  return metadata;
}

bool CheckpointMetadata::operator==(const CheckpointMetadata& other) const {
  if (strings != other.strings || vectors.size() != other.vectors.size()) return false;
  for (const auto& [key, value] : vectors) {
    const auto found = other.vectors.find(key);
    if (found == other.vectors.end() || found->second.size() != value.size() || found->second != value) return false;
  }
  return true;
}

uint64_t Fnv1a64(const char* data, size_t size) {
  uint64_t hash = 0xcbf29ce484222325ULL;
  for (size_t i = 0; i < size; ++i) {
    hash ^= static_cast<unsigned char>(data[i]);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

void WriteCheckpointFile(const std::string& path, CheckpointKind kind, const std::string& payload,
                         const std::string& caller) {
  std::string bytes;
  bytes.reserve(kCheckpointHeaderBytes + payload.size() + sizeof(uint64_t));
  bytes.append(kCheckpointMagic, sizeof(kCheckpointMagic));
  Store<uint32_t>(kCheckpointFormatVersion, &bytes);
  Store<uint32_t>(static_cast<uint32_t>(kind), &bytes);
  Store<uint64_t>(payload.size(), &bytes);
  bytes += payload;
  Store<uint64_t>(Fnv1a64(bytes.data(), bytes.size()), &bytes);

  systems::WriteFileAtomically(path, bytes, caller);
}

std::string ReadCheckpointFile(const std::string& path, CheckpointKind kind, const std::string& caller) {
  const std::string where = caller + ": file '" + path + "'";
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error(where + " cannot be opened (" + ErrnoText() + ")");
  const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (file.bad()) throw std::runtime_error(where + " could not be read");
  constexpr size_t kMinimumBytes = kCheckpointHeaderBytes + sizeof(uint64_t);
  if (bytes.size() >= sizeof(kCheckpointMagic) &&
      std::memcmp(bytes.data(), kCheckpointMagic, sizeof(kCheckpointMagic)) != 0) {
    throw std::runtime_error(where + " is not an rcdpr checkpoint (wrong magic, expected \"RCDPRTD3\")");
  }
  if (bytes.size() < kMinimumBytes) {
    throw std::runtime_error(where + " is truncated (expected at least " + std::to_string(kMinimumBytes) +
                             " bytes, got " + std::to_string(bytes.size()) + ")");
  }
  const auto version = Load<uint32_t>(bytes, 8);
  if (version != kCheckpointFormatVersion) {
    throw std::runtime_error(where + " has unsupported format version (expected " +
                             std::to_string(kCheckpointFormatVersion) + ", got " + std::to_string(version) + ")");
  }
  const auto stored_kind = Load<uint32_t>(bytes, 12);
  if (stored_kind != static_cast<uint32_t>(kind)) {
    throw std::runtime_error(where + " has the wrong kind (expected " + KindName(static_cast<uint32_t>(kind)) +
                             ", got " + KindName(stored_kind) + ")");
  }
  const auto payload_size = Load<uint64_t>(bytes, 16);
  const uint64_t available = bytes.size() - kMinimumBytes;
  if (payload_size != available) {
    throw std::runtime_error(where + (payload_size > available ? " is truncated" : " has trailing bytes") +
                             " (expected " + std::to_string(payload_size + kMinimumBytes) + " bytes, got " +
                             std::to_string(bytes.size()) + ")");
  }
  const size_t checked = kCheckpointHeaderBytes + payload_size;
  const uint64_t stored_checksum = Load<uint64_t>(bytes, checked);
  const uint64_t checksum = Fnv1a64(bytes.data(), checked);
  if (checksum != stored_checksum) {
    throw std::runtime_error(where + " is corrupted: checksum mismatch (expected " + Hex(stored_checksum) + ", got " +
                             Hex(checksum) + ")");
  }
  return bytes.substr(kCheckpointHeaderBytes, payload_size);
}

}  // namespace rcdpr::learning
