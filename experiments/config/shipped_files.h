#pragma once

#include <string>

namespace rcdpr::experiments {

// The files rcdpr ships (the robot configurations and the trained policies), where a program finds
// them by default. `relative` is e.g. "config/default.yaml" or "policies". In order:
//  1. under the folder the environment variable RCDPR_DATA_DIR names, when it is set (whether or not
//     the file is there: a missing file is then reported there);
//  2. under <prefix>/share/rcdpr beside the running executable (<prefix>/bin/program), as for the
//     installed rcdpr tool;
//  3. under the installation prefix this library was built for (CMAKE_INSTALL_PREFIX/share/rcdpr);
//  4. in the examples/ folder of the source tree this library was built from.
// Otherwise the first that exists; when none does, the source tree's path (whose absence the caller's
// error then names). CMake projects get the installed folders as RCDPR_CONFIG_DIR and
// RCDPR_POLICY_DIR and can pass them explicitly.
std::string ShippedPath(const std::string& relative);

}  // namespace rcdpr::experiments
