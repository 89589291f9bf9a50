#pragma once

#include <string>
#include <vector>

namespace rcdpr::tool {

// `rcdpr convert-policy`: records in a policy file written before policy files did the robot and
// control period it was trained with (experiments::DeploymentFields); see its --help.
int RunConvertPolicy(const std::string& program, const std::vector<std::string>& arguments);

}  // namespace rcdpr::tool
