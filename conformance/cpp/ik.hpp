/// \file ik.hpp
/// \brief The property cases of the robust IK solver (fixtures/ik/*.json; format in
/// conformance/ik/README.md), checked against mr::IkSolver of the backend being built
/// (the C++ library, or the Rust solver through the C ABI's header-only layer).
#ifndef MR_CONFORMANCE_IK_HPP
#define MR_CONFORMANCE_IK_HPP

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "check.hpp"

namespace mrconf {

/// \brief The function name of the IK property fixtures.
inline const char* const kIkFunction = "IKSolver";

/// \brief What the IK cases of one run found.
struct IkRun {
  std::size_t files = 0;       ///< IK fixture files read
  Stats stats;                 ///< the IKSolver row
  std::vector<json> failures;  ///< one record per failure (the runner's JSON format)
  std::vector<json> errors;    ///< unreadable files
  std::map<std::string, Stats> analytic;  ///< the analytic IK rows (Subproblem1..4, IKinAnalytic)
};

/// \brief Runs the cases of one parsed IK fixture document.
/// \param[in] file its path, for messages
/// \param[in] doc the document
/// \param[in,out] run the accumulated results
void run_ik_doc(const std::string& file, const json& doc, IkRun& run);

/// \brief Runs every *.json in `dir` (when it exists).
/// \param[in] dir the fixtures' ik/ directory
/// \param[in,out] run the accumulated results
void run_ik_dir(const std::filesystem::path& dir, IkRun& run);

}  // namespace mrconf

#endif  // MR_CONFORMANCE_IK_HPP
