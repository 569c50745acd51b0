// Robots from URDF: mr::Robot and mr::RobotFromURDF (docs/SPEC.md §8), the URDF read with
// tinyxml2. The same types and function as the header-only layer over the C ABI
// (capi/cpp/include/modern_robotics/robot.hpp), so a program builds against either backend.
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

/// Imports the chain from `base` to `tip` of a URDF robot (docs/SPEC.md §8).
/// \param[in] text_or_path the URDF document itself if it contains a '<', else the path
///            of a URDF file
/// \param[in] base the base link ("" = the root link)
/// \param[in] tip the tip link ("" = the single leaf below the base)
/// \throws mr::invalid_value (a std::invalid_argument) naming the element and its line for
///         every malformed input of SPEC §8 (including elements nested more than 64
///         deep, checked before tinyxml2 parses), or if the file cannot be read.
Robot RobotFromURDF(const std::string& text_or_path, const std::string& base = "",
                    const std::string& tip = "");

}  // namespace mr

#endif  // MODERN_ROBOTICS_ROBOT_HPP
