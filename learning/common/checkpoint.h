#pragma once

#include <cstdint>
#include <map>
#include <string>

#include <Eigen/Core>

#include "learning/common/binary_reader.h"
#include "learning/common/binary_writer.h"

// The checkpoint file format shared by training checkpoints (OffPolicyTrainer::SaveCheckpoint, everything
// needed to resume) and policy files (ActorPolicy::Save, the actor alone, for deployment):
//
//   offset 0   8 bytes  magic "RCDPRTD3"
//          8   u32      format version (kCheckpointFormatVersion)
//         12   u32      kind (CheckpointKind)
//         16   u64      payload size P
//         24   P bytes  payload (BinaryWriter encoding, little-endian)
//     24 + P   u64      FNV-1a 64 checksum of bytes [0, 24 + P)
//
// Writes are atomic (systems::WriteFileAtomically: a temporary file beside `path`, fsync'ed, then
// renamed over it, then the directory fsync'ed), so a reader sees the old file or the new one,
// never a partial one. Reads check, in this order, that the file opens and is a regular file, has
// the magic, is long enough, has the version, a known kind, a payload size equal to what the file
// holds, the checksum and the expected kind, and throw std::runtime_error naming the file and the
// problem otherwise; a damaged header field is reported as corrupt by itself (no size from the
// file is trusted before it is compared with the file's length).
namespace rcdpr::learning {

// kTraining: OffPolicyTrainer; kPolicy: ActorPolicy; kImitation: DaggerTrainer.
enum class CheckpointKind : uint32_t { kTraining = 1, kPolicy = 2, kImitation = 3 };

inline constexpr uint32_t kCheckpointFormatVersion = 1;
inline constexpr char kCheckpointMagic[8] = {'R', 'C', 'D', 'P', 'R', 'T', 'D', '3'};
inline constexpr size_t kCheckpointHeaderBytes = 24;

// Free-form data stored with a checkpoint or policy, e.g. strings {"agent": "tau", "config":
// <the configuration file's path>} and vectors {"observation_scale": ...}.
struct CheckpointMetadata {
  void WriteTo(BinaryWriter* writer) const;
  static CheckpointMetadata ReadFrom(BinaryReader* reader);
  bool operator==(const CheckpointMetadata& other) const;

  std::map<std::string, std::string> strings;
  std::map<std::string, Eigen::VectorXf> vectors;
};

// FNV-1a, 64 bits.
uint64_t Fnv1a64(const char* data, size_t size);

// The whole file for `payload`: header, payload and checksum.
std::string CheckpointFileBytes(CheckpointKind kind, const std::string& payload);
// Writes CheckpointFileBytes(kind, payload) to `path` atomically; `caller` prefixes error messages.
void WriteCheckpointFile(const std::string& path, CheckpointKind kind, const std::string& payload,
                         const std::string& caller);

// Validates the file at `path` (see above) and returns its payload; `caller` prefixes errors.
std::string ReadCheckpointFile(const std::string& path, CheckpointKind kind, const std::string& caller);
// The same checks on the bytes of a whole file; `where` ("caller: file 'path'") prefixes errors.
std::string CheckpointPayload(const std::string& bytes, CheckpointKind kind, const std::string& where);

}  // namespace rcdpr::learning
