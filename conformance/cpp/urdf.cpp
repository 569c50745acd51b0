// The URDF-import fixtures (fixtures/urdf/, Pinocchio as the oracle) through mr::Robot:
// RobotFromURDF checks the importer's M, Slist, Blist, n and limits (or the rejection of a
// malformed file); RobotFromURDFStates runs FKinSpace, JacobianSpace, InverseDynamics,
// MassMatrix and ForwardDynamics on the imported robot at the rows of thetamat, dthetamat,
// ddthetamat, taumat. Built into both C++ runners: mr:: is the C++ library or the layer
// over the C ABI.
#include "urdf.hpp"

#include <modern_robotics/modern_robotics.hpp>

namespace mrconf {
namespace {

Out matrix_out(const arma::mat& m) {
  std::vector<double> d;
  d.reserve(m.n_elem);
  for (arma::uword i = 0; i < m.n_rows; ++i)
    for (arma::uword j = 0; j < m.n_cols; ++j) d.push_back(m(i, j));
  return Out::of_matrix(m.n_rows, m.n_cols, std::move(d));
}

Out vector_out(const arma::vec& v) { return Out::of_vector(std::vector<double>(v.begin(), v.end())); }

std::string opt_string(const Inputs& in, const std::string& name) {
  const json& v = in.get(name);
  if (v.is_null()) return "";
  if (!v.is_string()) throw FixtureError{"input " + name + " is not a string"};
  return v.get<std::string>();
}

mr::Robot load(const Inputs& in) {
  const json& text = in.get("urdf");
  if (!text.is_string()) throw FixtureError{"input urdf is not a string"};
  const std::string t = text.get<std::string>();
  // RobotFromURDF reads a path when the argument has no '<': the fixtures always give the
  // document itself, so an empty or '<'-free document is passed as an XML-free text that
  // the importer rejects the same way.
  if (t.find('<') == std::string::npos) return mr::RobotFromURDF("<" + t, "", "");
  mr::UrdfOptions options;
  options.base = opt_string(in, "base");
  options.tip = opt_string(in, "tip");
  const std::string inertia = in.has("inertia") ? opt_string(in, "inertia") : "";
  if (inertia == "as_is")
    options.inertia = mr::InertiaCheck::as_is;
  else if (!inertia.empty() && inertia != "strict")
    throw FixtureError{"input inertia is neither strict nor as_is"};
  return mr::RobotFromURDF(t, options);
}

UrdfOutputs import_case(const Inputs& in) {
  const mr::Robot r = load(in);
  return {{"n", Out::of_scalar(static_cast<double>(r.dof()))},
          {"M", matrix_out(r.M)},
          {"Slist", matrix_out(r.Slist)},
          {"Blist", matrix_out(r.Blist)},
          {"lower", vector_out(r.lower)},
          {"upper", vector_out(r.upper)},
          {"velocity", vector_out(r.velocity)},
          {"effort", vector_out(r.effort)}};
}

UrdfOutputs states_case(const Inputs& in) {
  const mr::Robot r = load(in);
  const std::size_t n = r.dof();
  const arma::mat th = in.mat("thetamat", n), dth = in.mat("dthetamat", n),
                  ddth = in.mat("ddthetamat", n), tau = in.mat("taumat", n);
  for (const arma::mat* m : {&th, &dth, &ddth, &tau})
    if (m->n_cols != n || m->n_rows != th.n_rows)
      throw FixtureError{"the state matrices do not have the robot's n columns and equal rows"};
  const arma::vec ftip(6, arma::fill::zeros);
  std::vector<Out> fk, js, id, mm, fd;
  for (arma::uword k = 0; k < th.n_rows; ++k) {
    const arma::vec q = th.row(k).t(), dq = dth.row(k).t(), ddq = ddth.row(k).t(),
                    t = tau.row(k).t();
    fk.push_back(matrix_out(mr::FKinSpace(r.M, r.Slist, q)));
    js.push_back(matrix_out(mr::JacobianSpace(r.Slist, q)));
    id.push_back(vector_out(mr::InverseDynamics(q, dq, ddq, r.g, ftip, r.Mlist, r.Glist, r.Slist)));
    mm.push_back(matrix_out(mr::MassMatrix(q, r.Mlist, r.Glist, r.Slist)));
    fd.push_back(vector_out(mr::ForwardDynamics(q, dq, t, r.g, ftip, r.Mlist, r.Glist, r.Slist)));
  }
  return {{"FKinSpace", Out::of_frames(std::move(fk))},
          {"JacobianSpace", Out::of_frames(std::move(js))},
          {"InverseDynamics", Out::of_frames(std::move(id))},
          {"MassMatrix", Out::of_frames(std::move(mm))},
          {"ForwardDynamics", Out::of_frames(std::move(fd))}};
}

}  // namespace

const std::map<std::string, std::function<UrdfOutputs(const Inputs&)>>& urdf_dispatch() {
  static const std::map<std::string, std::function<UrdfOutputs(const Inputs&)>> table = {
      {"RobotFromURDF", import_case},
      {"RobotFromURDFStates", states_case},
  };
  return table;
}

}  // namespace mrconf
