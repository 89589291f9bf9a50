#include "experiments/parallel/rank_work.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace rcdpr::experiments {
namespace {

// A rank's message to rank 0: its status (1 byte: 'R' all records, 'E' an error after them), then
// frames of length (4 bytes) and bytes: the records, and the error's text last.
void AppendFrame(std::string* message, const std::string& bytes) {
  const auto length = static_cast<std::uint32_t>(bytes.size());
  message->append(reinterpret_cast<const char*>(&length), sizeof(length));
  message->append(bytes);
}

std::vector<std::string> SplitFrames(const std::string& message, std::size_t at, int rank) {
  std::vector<std::string> frames;
  while (at < message.size()) {
    std::uint32_t length;
    if (message.size() - at < sizeof(length))
      throw std::runtime_error("rank " + std::to_string(rank) + " sent a cut frame");
    std::memcpy(&length, message.data() + at, sizeof(length));
    at += sizeof(length);
    if (message.size() - at < length) throw std::runtime_error("rank " + std::to_string(rank) + " sent a cut frame");
    frames.push_back(message.substr(at, length));
    at += length;
  }
  return frames;
}

}  // namespace

void RunWorkOnRanks(const ProcessGroup& group, const std::function<void(int worker, const EmitRecord& emit)>& work,
                    const std::function<void(int worker, const std::string& record)>& receive) {
  std::string message = "R";
  try {
    work(group.Rank(), [&message](const std::string& record) { AppendFrame(&message, record); });
  } catch (const std::exception& e) {
    message[0] = 'E';
    AppendFrame(&message, e.what());
  }
  const std::vector<std::string> gathered = group.GatherToRoot(message);
  if (message[0] == 'E' && !group.IsRoot()) {
    throw std::runtime_error("rank " + std::to_string(group.Rank()) + ": " +
                             SplitFrames(message, 1, group.Rank()).back());
  }
  std::string failure;
  for (int rank = 0; rank < static_cast<int>(gathered.size()); ++rank) {
    const std::string& from = gathered[rank];
    if (from.empty()) throw std::runtime_error("rank " + std::to_string(rank) + " sent nothing");
    std::vector<std::string> frames = SplitFrames(from, 1, rank);
    if (from[0] == 'E') {
      if (failure.empty()) failure = "rank " + std::to_string(rank) + ": " + frames.back();
      frames.pop_back();
    }
    for (const std::string& record : frames) receive(rank, record);
  }
  if (!failure.empty()) throw std::runtime_error(failure);
}

}  // namespace rcdpr::experiments
