#include "experiments/reporting/output_folder.h"

#include <fnmatch.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "systems/io/atomic_file.h"

namespace rcdpr::experiments {
namespace {

namespace fs = std::filesystem;

// The files an earlier manifest lists ("file: NAME" lines); names with a path are not the manifest's own.
std::vector<std::string> ListedFiles(const fs::path& manifest) {
  std::vector<std::string> files;
  std::ifstream in(manifest);
  const std::string prefix = "file: ";
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(prefix, 0) != 0) continue;
    const std::string name = line.substr(prefix.size());
    if (!name.empty() && name.find('/') == std::string::npos && name != "." && name != "..") files.push_back(name);
  }
  return files;
}

// The output a file stands for: itself, or for WriteFileAtomically's temporary of an output
// ("<output>.tmp.<process id>", left by a run cut off) that output.
std::string OutputOf(const std::string& name) {
  const std::size_t at = name.rfind(".tmp.");
  if (at == std::string::npos || at + 5 == name.size()) return name;
  const bool process_id = name.find_first_not_of("0123456789", at + 5) == std::string::npos;
  return process_id ? name.substr(0, at) : name;
}

void RemoveOutput(const fs::path& file) {
  std::error_code error;
  if (fs::is_directory(fs::symlink_status(file, error))) return;  // a folder is never an output
  fs::remove(file, error);
  if (error) {
    throw std::runtime_error("--out: cannot remove the earlier output '" + file.string() + "' (" + error.message() +
                             ")");
  }
}

}  // namespace

OutputFolder::OutputFolder(fs::path directory, std::string command, std::vector<std::string> patterns)
    : directory_(std::move(directory)), command_(std::move(command)), patterns_(std::move(patterns)) {
  std::error_code error;
  fs::create_directories(directory_, error);
  if (error || !fs::is_directory(directory_)) {
    throw std::runtime_error("--out: cannot create the folder '" + directory_.string() + "'" +
                             (error ? " (" + error.message() + ")" : std::string(" (a file of that name exists)")));
  }
  const fs::path manifest = directory_ / kManifest;
  for (const std::string& name : ListedFiles(manifest)) RemoveOutput(directory_ / name);
  for (const std::string& name : OwnFiles()) RemoveOutput(directory_ / name);
  WriteManifest("running", {});
}

std::vector<std::string> OutputFolder::OwnFiles() const {
  std::vector<std::string> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(directory_)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = entry.path().filename().string();
    const std::string output = OutputOf(name);
    const bool matches = std::any_of(patterns_.begin(), patterns_.end(), [&output](const std::string& pattern) {
      return fnmatch(pattern.c_str(), output.c_str(), 0) == 0;
    });
    if (matches) files.push_back(name);
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::string> OutputFolder::Finish() const {
  std::vector<std::string> files = OwnFiles();
  WriteManifest("complete", files);
  return files;
}

void OutputFolder::WriteManifest(const std::string& status, const std::vector<std::string>& files) const {
  std::ostringstream text;
  text << "# What the last run wrote into this folder; the next run into it removes these files first.\n"
       << "command: " << command_ << "\nstatus: " << status << "\n";
  for (const std::string& file : files) text << "file: " << file << "\n";
  systems::WriteFileAtomically((directory_ / kManifest).string(), text.str(), "--out");
}

}  // namespace rcdpr::experiments
