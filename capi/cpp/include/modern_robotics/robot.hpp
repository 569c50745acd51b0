/// \file robot.hpp
/// \brief `mr::Robot` and `mr::RobotFromURDF` over the C ABI's `mr_robot`: the same types
/// and function as the C++ library's `<modern_robotics/robot.hpp>`, so a program using them
/// builds against `modern_robotics::cpp` and `modern_robotics::rust` alike.
#ifndef MODERN_ROBOTICS_RUST_ROBOT_HPP
#define MODERN_ROBOTICS_RUST_ROBOT_HPP

#include <armadillo>
#include <cstddef>
#include <string>
#include <vector>

#include "modern_robotics/detail/capi_bridge.hpp"
#include "modern_robotics/errors.hpp"
#include "modern_robotics/model.hpp"

namespace mr {

/// The type of a joint of a Robot's chain (fixed joints are folded away).
enum class JointType {
  Revolute,    ///< URDF `revolute`: rotation with position limits
  Continuous,  ///< URDF `continuous`: rotation without position limits
  Prismatic,   ///< URDF `prismatic`: translation
};

/// An open chain imported from URDF in Modern Robotics form (docs/SPEC.md §8). Every
/// matrix is in the base link's frame; `g` is [0, 0, −9.81].
struct Robot {
  std::string name;                 ///< `<robot name>`
  std::string base;                 ///< the base link (the space frame {0})
  std::string tip;                  ///< the tip link (the end-effector frame of M)
  std::vector<std::string> joints;  ///< the n joint names, base to tip
  std::vector<JointType> types;     ///< the n joint types
  arma::mat M;                      ///< home configuration of the tip, 4×4 (Eq. 4.13)
  arma::mat Slist;                  ///< space-frame screw axes, 6×n (Eq. 4.14)
  arma::mat Blist;                  ///< body-frame screw axes, 6×n (Eq. 4.16)
  std::vector<arma::mat> Mlist;     ///< n+1 frames M_{i−1,i} at the centres of mass, 4×4
  std::vector<arma::mat> Glist;     ///< n spatial inertias diag(I_com, m·I₃), 6×6 (Eq. 8.32)
  arma::vec g;                      ///< gravity in the base frame, 3
  arma::vec lower;                  ///< lower position limits (−∞ for continuous joints)
  arma::vec upper;                  ///< upper position limits (+∞ for continuous joints)
  arma::vec velocity;               ///< velocity limits (+∞ where the URDF gives none)
  arma::vec effort;                 ///< effort limits (+∞ where the URDF gives none)

  /// The number of joints n.
  std::size_t dof() const { return joints.size(); }
  /// The chain as an `mr::Model(M, Slist, Mlist, Glist)`.
  Model model() const { return Model(M, Slist, Mlist, Glist); }
};

/// How RobotFromURDF treats a non-physical inertia on a link that carries dynamics.
enum class InertiaCheck { strict, as_is };
/// The options of RobotFromURDF besides the document.
struct UrdfOptions {
  std::string base;                             ///< "" = the root link
  std::string tip;                              ///< "" = the single leaf below the base
  InertiaCheck inertia = InertiaCheck::strict;  ///< see docs/SPEC.md §8 rule 5
};

namespace detail {

/// Owns an `mr_robot` for the duration of a conversion.
class RobotHandle {
 public:
  RobotHandle() = default;
  RobotHandle(const RobotHandle&) = delete;
  RobotHandle& operator=(const RobotHandle&) = delete;
  ~RobotHandle() { mr_robot_free(p); }
  mr_robot* p = nullptr;  ///< the handle (null until a successful import)
};

/// One of the robot's strings through the two-step (size, then copy) getters.
template <typename Getter>
std::string robot_string(Getter get) {
  std::size_t len = 0;
  check(get(nullptr, 0, &len));
  std::string s(len + 1, '\0');
  check(get(&s[0], s.size(), &len));
  s.resize(len);
  return s;
}

}  // namespace detail

namespace detail {

/// The parts of an imported robot, copied out of the handle.
inline Robot robot_of(const RobotHandle& h) {
  Robot r;
  std::size_t n = 0;
  check(mr_robot_dof(h.p, &n));
  r.name = detail::robot_string(
      [&](char* buf, std::size_t cap, std::size_t* len) { return mr_robot_name(h.p, buf, cap, len); });
  r.base = detail::robot_string(
      [&](char* buf, std::size_t cap, std::size_t* len) { return mr_robot_base(h.p, buf, cap, len); });
  r.tip = detail::robot_string(
      [&](char* buf, std::size_t cap, std::size_t* len) { return mr_robot_tip(h.p, buf, cap, len); });
  for (std::size_t i = 0; i < n; ++i)
    r.joints.push_back(detail::robot_string([&](char* buf, std::size_t cap, std::size_t* len) {
      return mr_robot_joint_name(h.p, i, buf, cap, len);
    }));
  std::vector<mr_joint_type> types(n);
  detail::check(mr_robot_types(h.p, types.data(), n));
  for (mr_joint_type ty : types)
    r.types.push_back(ty == MR_JOINT_REVOLUTE     ? JointType::Revolute
                      : ty == MR_JOINT_CONTINUOUS ? JointType::Continuous
                                                  : JointType::Prismatic);
  r.M.set_size(4, 4);
  detail::check(mr_robot_m(h.p, r.M.memptr(), r.M.n_elem));
  r.Slist.set_size(6, n);
  detail::check(mr_robot_slist(h.p, r.Slist.memptr(), r.Slist.n_elem));
  r.Blist.set_size(6, n);
  detail::check(mr_robot_blist(h.p, r.Blist.memptr(), r.Blist.n_elem));
  std::vector<double> buf(36 * (n + 1));
  detail::check(mr_robot_mlist(h.p, buf.data(), buf.size()));
  for (std::size_t i = 0; i <= n; ++i) r.Mlist.emplace_back(&buf[16 * i], 4, 4);
  detail::check(mr_robot_glist(h.p, buf.data(), buf.size()));
  for (std::size_t i = 0; i < n; ++i) r.Glist.emplace_back(&buf[36 * i], 6, 6);
  r.g.set_size(3);
  detail::check(mr_robot_g(h.p, r.g.memptr(), 3));
  r.lower.set_size(n);
  r.upper.set_size(n);
  r.velocity.set_size(n);
  r.effort.set_size(n);
  detail::check(mr_robot_limits(h.p, r.lower.memptr(), r.upper.memptr(), r.velocity.memptr(),
                                r.effort.memptr(), n));
  return r;
}

}  // namespace detail

/// Imports a chain of a URDF robot with the given options (docs/SPEC.md §8).
/// \param[in] text_or_path the URDF document itself if it contains a '<', else the path
///            of a URDF file (a regular file of at most 64 MiB)
/// \param[in] options the base link, the tip link ("" = the defaults) and the inertia check
///            (InertiaCheck::strict rejects a non-physical inertia on a link that carries
///            dynamics, InertiaCheck::as_is loads it as written)
/// \throws mr::invalid_value (a std::invalid_argument) naming the element and its line for
///         every malformed input of SPEC §8 (including elements nested more than 64
///         deep, checked before any parser recurses), for an inertia value that is neither
///         strict nor as_is, or if the path is not a regular file, is larger than 64 MiB or
///         cannot be read.
inline Robot RobotFromURDF(const std::string& text_or_path, const UrdfOptions& options) {
  mr_urdf_options o;
  detail::check(mr_urdf_options_default(&o));
  o.base = options.base.empty() ? nullptr : options.base.c_str();
  o.tip = options.tip.empty() ? nullptr : options.tip.c_str();
  o.inertia = options.inertia == InertiaCheck::strict  ? MR_INERTIA_STRICT
              : options.inertia == InertiaCheck::as_is ? MR_INERTIA_AS_IS
                                                       : -1;
  detail::RobotHandle h;
  if (text_or_path.find('<') != std::string::npos)
    detail::check(mr_robot_from_urdf_opts(text_or_path.c_str(), &o, &h.p));
  else
    detail::check(mr_robot_from_urdf_file_opts(text_or_path.c_str(), &o, &h.p));
  return detail::robot_of(h);
}

/// Imports the chain from `base` to `tip` of a URDF robot (docs/SPEC.md §8).
/// \param[in] text_or_path the URDF document itself if it contains a '<', else the path
///            of a URDF file (a regular file of at most 64 MiB)
/// \param[in] base the base link ("" = the root link)
/// \param[in] tip the tip link ("" = the single leaf below the base)
/// \throws mr::invalid_value (a std::invalid_argument) naming the element and its line for
///         every malformed input of SPEC §8 (including elements nested more than 64
///         deep, checked before any parser recurses), or if the path is not a regular
///         file, is larger than 64 MiB or cannot be read.
inline Robot RobotFromURDF(const std::string& text_or_path, const std::string& base = "",
                           const std::string& tip = "") {
  UrdfOptions options;
  options.base = base;
  options.tip = tip;
  return RobotFromURDF(text_or_path, options);
}

}  // namespace mr

#endif  // MODERN_ROBOTICS_RUST_ROBOT_HPP
