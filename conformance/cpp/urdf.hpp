// The URDF-import fixtures (fixtures/urdf/) in the C++ runner: RobotFromURDF and
// RobotFromURDFStates, dispatched like the reference's functions (see urdf.cpp).
#ifndef MR_CONFORMANCE_URDF_HPP
#define MR_CONFORMANCE_URDF_HPP

#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "check.hpp"
#include "inputs.hpp"

namespace mrconf {

/// Named outputs of one call.
using UrdfOutputs = std::vector<std::pair<std::string, Out>>;

/// The two fixture functions of the URDF importer, keyed by name.
const std::map<std::string, std::function<UrdfOutputs(const Inputs&)>>& urdf_dispatch();

}  // namespace mrconf

#endif  // MR_CONFORMANCE_URDF_HPP
