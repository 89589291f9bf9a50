#pragma once

#include <map>
#include <string>
#include <vector>

namespace rcdpr::experiments {

// The ETA that RunSweep prints after each job: the jobs not ended yet (the running ones counted
// whole), each at the mean duration of the finished jobs of its training, spread over `parallel`
// workers. A training none of whose jobs has ended is named instead of estimated: the trainings'
// durations differ by a factor of 50, so another training's mean would be no estimate.
//
// `remaining` holds the training name of each job not ended, `durations` the seconds of the
// finished jobs by training, `of` what the ETA is of ("the sweep", "the rank's jobs"). Returns ""
// before any job has a duration, else ", ETA of <of> <s> s[ + the <names> jobs (none ended yet)]"
// or ", ETA of <of> unknown (no <names> job has ended yet)".
std::string DescribeSweepEta(const std::vector<std::string>& remaining,
                             const std::map<std::string, std::vector<double>>& durations, int parallel,
                             const std::string& of);

}  // namespace rcdpr::experiments
