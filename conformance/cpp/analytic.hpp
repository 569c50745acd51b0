/// \file analytic.hpp
/// \brief The analytic IK fixtures (fixtures/ik/Subproblems.json, kind
/// "subproblem_solutions"; fixtures/ik/IKinAnalytic.json, kind "ik_all_solutions"; format
/// in conformance/ik/README.md, "Analytic IK"), checked against mr::Subproblem1..4 and
/// mr::AnalyticIkSolver of the backend being built (one header, both backends).
#ifndef MR_CONFORMANCE_ANALYTIC_HPP
#define MR_CONFORMANCE_ANALYTIC_HPP

#include <map>
#include <string>
#include <vector>

#include "check.hpp"

namespace mrconf {

/// \brief Runs one analytic document; its rows (Subproblem1..4, IKinAnalytic) go to `stats`.
/// \param[in] file its path, for messages
/// \param[in] doc the document (kind subproblem_solutions or ik_all_solutions)
/// \param[in,out] stats per-function rows
/// \param[in,out] failures one record per failure
/// \param[in,out] errors unreadable documents
void run_analytic_doc(const std::string& file, const json& doc,
                      std::map<std::string, Stats>& stats, std::vector<json>& failures,
                      std::vector<json>& errors);

}  // namespace mrconf

#endif  // MR_CONFORMANCE_ANALYTIC_HPP
