#pragma once

#include <string>
#include <vector>

namespace rcdpr::experiments {

// `<program> convert-policy`: records in a policy file written before policy files did the robot
// and control period it was trained with (DeploymentFields); see its --help. Throws UsageError for a
// wrong command line.
int RunConvertPolicyCommand(const std::string& program, const std::vector<std::string>& arguments);

}  // namespace rcdpr::experiments
