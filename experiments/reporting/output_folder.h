#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace rcdpr::experiments {

// The output folder of one run of a reporting command (compare, simulate, robustness): the run
// owns what it writes there, so that nothing an earlier run wrote sits beside its results looking
// as if it were one of them (the first run's claims.csv and trajectory_pi1..4.csv next to a later
// `--only pi0` run's summary.csv).
//
// Claiming the folder (the constructor; once the run's inputs are known to be good, before it
// writes anything) removes every earlier output: the files the manifest of the run before lists
// (`outputs.txt`, whatever command wrote it), and the files named as this command's outputs are
// (`patterns`, e.g. "trajectory_*", and the atomic-write temporaries of such files that a run cut
// off left), manifest or not. It then writes the manifest with "status:
// running". Finish() rewrites it with "status: complete" and the files this run wrote, which are
// the ones matching `patterns` now. Files of other names are never touched; a run cut off leaves
// "running" in the manifest.
class OutputFolder {
 public:
  static constexpr const char* kManifest = "outputs.txt";

  // `command` is the command line recorded in the manifest. Throws std::runtime_error ("--out:
  // ...") when the folder cannot be created or an earlier output cannot be removed.
  OutputFolder(std::filesystem::path directory, std::string command, std::vector<std::string> patterns);

  // Records the run's outputs in the manifest; returns their names (sorted).
  std::vector<std::string> Finish() const;

 private:
  std::vector<std::string> OwnFiles() const;
  void WriteManifest(const std::string& status, const std::vector<std::string>& files) const;

  std::filesystem::path directory_;
  std::string command_;
  std::vector<std::string> patterns_;
};

}  // namespace rcdpr::experiments
