#include "experiments/training/training_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace rcdpr::experiments {
namespace {

// What a run writes beside its checkpoint (TrainAgent, TrainImitation).
constexpr const char* kRunOutputs[] = {"best.policy",     "policy.policy", "learning_curve.csv",
                                       "evaluations.csv", "training.txt",  "learning_curve.png"};

}  // namespace

TrainingFolder::TrainingFolder(const std::string& directory, const std::string& resume, bool overwrite) {
  namespace fs = std::filesystem;
  fs::create_directories(directory);
  const std::string lock = (fs::path(directory) / ".rcdpr-train.lock").string();
  lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) throw std::runtime_error(lock + ": cannot open the lock file (" + std::strerror(errno) + ")");
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    const bool busy = errno == EWOULDBLOCK;
    const std::string reason = std::strerror(errno);
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw std::runtime_error(busy ? directory + ": another training run is writing to this folder"
                                  : lock + ": cannot lock (" + reason + ")");
  }
  const fs::path checkpoint = fs::path(directory) / "checkpoint.ckpt";
  std::error_code error;
  const bool continues = !resume.empty() && fs::equivalent(resume, checkpoint, error);
  if (continues || overwrite) return;
  if (fs::exists(checkpoint)) {
    Release();
    throw std::runtime_error(directory + ": holds a training run (" + checkpoint.string() +
                             "); continue it with --resume " + checkpoint.string() + ", or replace it with --force");
  }
  std::string outputs;
  for (const char* name : kRunOutputs) {
    if (fs::exists(fs::path(directory) / name)) outputs += (outputs.empty() ? "" : ", ") + std::string(name);
  }
  if (!outputs.empty()) {
    Release();
    throw std::runtime_error(directory + ": holds the outputs of an earlier run (" + outputs +
                             ") and no checkpoint.ckpt to continue it from; replace them with --force, or choose "
                             "another --out");
  }
}

void TrainingFolder::Release() {
  ::close(lock_fd_);
  lock_fd_ = -1;
}

TrainingFolder::~TrainingFolder() {
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

}  // namespace rcdpr::experiments
