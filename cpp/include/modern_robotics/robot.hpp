// Robots from URDF: mr::Robot and mr::RobotFromURDF (docs/SPEC.md §8), the URDF checked by
// expat and read with tinyxml2. The same types and functions as the header-only layer over
// the C ABI (capi/cpp/include/modern_robotics/robot.hpp), so a program builds against
// either backend.
#ifndef MODERN_ROBOTICS_ROBOT_HPP
#define MODERN_ROBOTICS_ROBOT_HPP

#include <armadillo>
#include <cstddef>
#include <string>
#include <vector>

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

/// Imports the chain from `base` to `tip` of a URDF robot (docs/SPEC.md §8).
/// \param[in] text_or_path the URDF document itself if it contains a '<', else the path
///            of a URDF file
/// \param[in] base the base link ("" = the root link)
/// \param[in] tip the tip link ("" = the single leaf below the base)
/// \throws mr::invalid_value (a std::invalid_argument) naming the element and its line for
///         every malformed input of SPEC §8 (including elements nested more than 64
///         deep, checked before any XML parser reads the document), or if the path is
///         not a regular file, is larger than 64 MiB or cannot be read. Inertias are
///         checked `strict`ly.
Robot RobotFromURDF(const std::string& text_or_path, const std::string& base = "",
                    const std::string& tip = "");

/// Imports the chain from `options.base` to `options.tip` of a URDF robot (docs/SPEC.md §8),
/// checking inertias as `options.inertia` says (rule 5: `strict`, the default, refuses a
/// non-physical inertia on a link that carries dynamics; `as_is` loads it as written).
/// \param[in] text_or_path the URDF document itself if it contains a '<', else the path
///            of a URDF file (a regular file of at most 64 MiB, rule 11)
/// \param[in] options base and tip links ("" = the default) and the inertia check
/// \throws mr::invalid_value (a std::invalid_argument) naming the element and its line for
///         every malformed input of SPEC §8 (not XML, elements nested more than 64 deep,
///         a robot that is not finite, ...), or if the path is not a regular file, is
///         larger than 64 MiB or cannot be read; never std::bad_alloc.
Robot RobotFromURDF(const std::string& text_or_path, const UrdfOptions& options);

}  // namespace mr

#endif  // MODERN_ROBOTICS_ROBOT_HPP
