#include "learning/common/checkpoint.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "systems/io/atomic_file.h"

namespace rcdpr::learning {
namespace {

const char* KindName(CheckpointKind kind) {
  switch (kind) {
    case CheckpointKind::kTraining: return "a training checkpoint";
    case CheckpointKind::kPolicy: return "a policy file";
    case CheckpointKind::kImitation: return "an imitation checkpoint";
  }
  return "an unknown kind";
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

// `text` with every byte outside printable ASCII written as \xNN.
std::string Printable(const std::string& text) {
  std::string shown;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f && c != '\\' && c != '"') {
      shown += c;
    } else {
      char escaped[8];
      std::snprintf(escaped, sizeof(escaped), "\\x%02x", byte);
      shown += escaped;
    }
  }
  return shown;
}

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

std::string CheckpointFileBytes(CheckpointKind kind, const std::string& payload) {
  std::string bytes;
  bytes.reserve(kCheckpointHeaderBytes + payload.size() + sizeof(uint64_t));
  bytes.append(kCheckpointMagic, sizeof(kCheckpointMagic));
  Store<uint32_t>(kCheckpointFormatVersion, &bytes);
  Store<uint32_t>(static_cast<uint32_t>(kind), &bytes);
  Store<uint64_t>(payload.size(), &bytes);
  bytes += payload;
  Store<uint64_t>(Fnv1a64(bytes.data(), bytes.size()), &bytes);
  return bytes;
}

void WriteCheckpointFile(const std::string& path, CheckpointKind kind, const std::string& payload,
                         const std::string& caller) {
  const std::string bytes = CheckpointFileBytes(kind, payload);

  systems::WriteFileAtomically(path, bytes, caller);
}

std::string CheckpointPayload(const std::string& bytes, CheckpointKind kind, const std::string& where) {
  constexpr size_t kMinimumBytes = kCheckpointHeaderBytes + sizeof(uint64_t);
  if (bytes.size() >= sizeof(kCheckpointMagic) &&
      std::memcmp(bytes.data(), kCheckpointMagic, sizeof(kCheckpointMagic)) != 0) {
    throw std::runtime_error(where + " is not an rcdpr checkpoint (wrong magic, expected \"RCDPRTD3\", got \"" +
                             Printable(bytes.substr(0, sizeof(kCheckpointMagic))) + "\"), or its header is corrupt");
  }
  if (bytes.size() < kMinimumBytes) {
    throw std::runtime_error(where + " is truncated (expected at least " + std::to_string(kMinimumBytes) +
                             " bytes, got " + std::to_string(bytes.size()) + ")");
  }
  // The header fields, each checked on its own before any is used: a damaged field is named, and
  // no size from the file enters arithmetic or an allocation before it is bounded by the file.
  const auto version = Load<uint32_t>(bytes, 8);
  if (version != kCheckpointFormatVersion) {
    throw std::runtime_error(where + " is corrupt or from another rcdpr: unsupported format version (expected " +
                             std::to_string(kCheckpointFormatVersion) + ", got " + std::to_string(version) + ")");
  }
  const auto stored_kind = Load<uint32_t>(bytes, 12);
  if (stored_kind != static_cast<uint32_t>(CheckpointKind::kTraining) &&
      stored_kind != static_cast<uint32_t>(CheckpointKind::kPolicy) &&
      stored_kind != static_cast<uint32_t>(CheckpointKind::kImitation)) {
    throw std::runtime_error(where + " is corrupt: unknown kind " + std::to_string(stored_kind) +
                             " in its header (expected 1, a training checkpoint, 2, a policy file, or 3, an "
                             "imitation checkpoint)");
  }
  const auto payload_size = Load<uint64_t>(bytes, 16);
  const uint64_t available = bytes.size() - kMinimumBytes;
  if (payload_size > available) {
    throw std::runtime_error(where + " is truncated or corrupt: its header gives a payload of " +
                             std::to_string(payload_size) + " bytes, but the file has " + std::to_string(available) +
                             " bytes between header and checksum (file size " + std::to_string(bytes.size()) + ")");
  }
  if (payload_size < available) {
    throw std::runtime_error(where + " is corrupt: its header gives a payload of " + std::to_string(payload_size) +
                             " bytes, but the file has " + std::to_string(available) +
                             " bytes between header and checksum (trailing bytes, file size " +
                             std::to_string(bytes.size()) + ")");
  }
  const size_t checked = kCheckpointHeaderBytes + payload_size;
  const uint64_t stored_checksum = Load<uint64_t>(bytes, checked);
  const uint64_t checksum = Fnv1a64(bytes.data(), checked);
  if (checksum != stored_checksum) {
    throw std::runtime_error(where + " is corrupt: checksum mismatch (stored " + Hex(stored_checksum) + ", computed " +
                             Hex(checksum) + ")");
  }
  // Only an intact file can be of the wrong kind (a damaged kind field fails the checksum).
  if (stored_kind != static_cast<uint32_t>(kind)) {
    throw std::runtime_error(where + " has the wrong kind (expected " + std::string(KindName(kind)) + ", got " +
                             KindName(static_cast<CheckpointKind>(stored_kind)) + ")");
  }
  return bytes.substr(kCheckpointHeaderBytes, payload_size);
}

std::string ReadCheckpointFile(const std::string& path, CheckpointKind kind, const std::string& caller) {
  const std::string where = caller + ": file '" + path + "'";
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(where + " cannot be opened (" + ErrnoText() + ")");
  struct stat status {};
  if (::fstat(fd, &status) != 0 || !S_ISREG(status.st_mode)) {
    const bool directory = S_ISDIR(status.st_mode);
    ::close(fd);
    throw std::runtime_error(where + (directory ? " is a directory" : " is not a regular file") + ", not a checkpoint");
  }
  // Read to the end rather than trusting st_size (the file may change while it is read).
  std::string bytes;
  char buffer[65536];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string reason = ErrnoText();
      ::close(fd);
      throw std::runtime_error(where + " could not be read (" + reason + ")");
    }
    if (n == 0) break;
    bytes.append(buffer, static_cast<size_t>(n));
  }
  ::close(fd);
  return CheckpointPayload(bytes, kind, where);
}

}  // namespace rcdpr::learning
