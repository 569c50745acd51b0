/// \file robot.hpp
/// \brief Robots from URDF (docs/SPEC.md §8): mr::Robot, mr::RobotFromURDF, and the robot
/// JSON (mr::RobotToJSON, mr::RobotFromJSON).
///
/// Declared once for both backends: the C++ library (modern_robotics::cpp) checks the URDF
/// with expat and reads it with tinyxml2; the Rust backend (modern_robotics::rust) calls
/// the Rust crate's importer through the C ABI (`mr_robot`). Both return the same robot
/// (to rounding: the importers' doubles may differ in the last digits), refuse the same
/// documents with the same messages (the XML parser's own description of a document that
/// is not XML aside, SPEC §8 rule 8), and write the same JSON for the same robot, byte for
/// byte.
#ifndef MODERN_ROBOTICS_ROBOT_HPP
#define MODERN_ROBOTICS_ROBOT_HPP

#include <armadillo>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <modern_robotics/backend.hpp>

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
///
/// A plain value type (copyable and movable, as its Armadillo members are) on both backends; the importer and
/// RobotFromJSON return only robots that satisfy SPEC §8 rule 9.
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
  /// \throws mr::dimension_mismatch if the fields were changed to disagree in shape
  Model model() const { return Model(M, Slist, Mlist, Glist); }
};

/// How RobotFromURDF treats a non-physical inertia on a link that carries dynamics.
enum class InertiaCheck {
  strict,  ///< a non-physical inertia is an error naming the link (the default)
  as_is    ///< inertias are loaded as written, as Pinocchio does (a negative mass is still an error)
};

/// The options of RobotFromURDF besides the document (Rust `UrdfOptions`, Python's
/// `base=`, `tip=`, `inertia=`, `lock=`, C `mr_urdf_options`).
struct UrdfOptions {
  std::string base;                             ///< "" = the root link
  std::string tip;                              ///< "" = the single leaf below the base
  InertiaCheck inertia = InertiaCheck::strict;  ///< see docs/SPEC.md §8 rule 5
  /// \brief Side-branch joints held at a value other than 0 (rad or m), by joint name
  /// (SPEC §8 rule 4; Rust `UrdfOptions::lock`). A name that is no joint, a joint on the
  /// chain, a non-finite value, a value outside a revolute or prismatic joint's
  /// `[lower, upper]`, or a value other than 0 for a fixed, floating or planar joint is
  /// mr::invalid_value from RobotFromURDF. The joints are checked in the map's order.
  std::map<std::string, double> lock{};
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

/// The robot JSON of SPEC §8 rule 9, byte for byte what the Rust crate's `Robot::to_json`
/// and the `mr-urdf` tool print for the same robot: the keys `name`, `base`, `tip`, `n`,
/// `joints`, `types`, `M`, `Slist`, `Blist`, `Mlist`, `Glist`, `lower`, `upper`,
/// `velocity`, `effort` (`null` where unbounded: ±∞ in `robot`) and `g`, in that order;
/// matrices as row-major nested lists; every number in its shortest round-trip form
/// (`0.1`, `2.0`, `-0.0`, `1e-7`), so RobotFromJSON reads back the same doubles.
/// \param[in] robot a robot whose fields agree in shape (as RobotFromURDF returns them)
/// \return the JSON text, ending in a newline
/// \throws mr::dimension_mismatch if the fields disagree in shape (Slist or Blist not 6×n,
///         M not 4×4, Mlist not n+1 4×4 frames, Glist not n 6×6 matrices, a list of types
///         or limits not n entries, g not 3)
/// \throws mr::invalid_value `RobotToJSON: …` if a number that is not a limit is not
///         finite, or a limit is NaN, a lower limit +∞ or an upper, velocity or effort limit
///         −∞ (JSON has no such number), or a name is not valid UTF-8; then, with RobotFromJSON's message
///         (`RobotFromJSON: …`), if RobotFromJSON would refuse the robot written (a frame
///         that is not rigid, `Blist` not `[Ad_{M⁻¹}] Slist`, …): only a robot that reads
///         back is written.
std::string RobotToJSON(const Robot& robot);

/// Reads the robot JSON that RobotToJSON writes, checking what RobotFromURDF guarantees
/// (SPEC §8 rule 9), so the robot returned is one the importer could have built: exactly
/// the keys above (a missing or an unknown key is an error naming it), `n` equal to the
/// lengths of the lists and the column counts, every number finite except the limits
/// (`null`: ±∞), joint types `revolute`, `continuous` or `prismatic`, `lower ≤ upper`,
/// velocity and effort ≥ 0, `M` and every `Mlist` frame rigid, each `Slist` column a unit
/// screw of its joint's type, `Blist = [Ad_{M⁻¹}] Slist`, each `Glist` matrix symmetric with
/// one non-negative mass.
/// \param[in] text the JSON document
/// \return the robot
/// \throws mr::invalid_value (a std::invalid_argument), `RobotFromJSON: …`, with the Rust
///         crate's message, for every document it refuses: a text that is not valid UTF-8
///         (`RobotFromJSON: json is not valid UTF-8`), or not JSON (`RobotFromJSON: not
///         JSON: …`, the parser's own description, which may differ between the backends; a
///         NUL character is not JSON), and every rule above.
Robot RobotFromJSON(const std::string& text);

}  // namespace mr

#if MR_BACKEND_RUST
#include "modern_robotics/rust/robot.hxx"
#endif

#endif  // MODERN_ROBOTICS_ROBOT_HPP
