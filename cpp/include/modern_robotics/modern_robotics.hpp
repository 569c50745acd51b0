/// \file modern_robotics.hpp
/// \brief The umbrella header of `mr`, the C++ Modern Robotics library on Armadillo:
/// every function of the reference `modern_robotics` 1.1.1 under its textbook name, with
/// the reference's argument order (Lynch & Park, *Modern Robotics*, 2017).
///
/// | chapter | header |
/// |---|---|
/// | 3 rigid-body motions (and NearZero, Normalize) | rigid_body.hpp |
/// | 4 forward kinematics | forward_kinematics.hpp |
/// | 5 velocity kinematics | velocity_kinematics.hpp |
/// | 6 inverse kinematics | inverse_kinematics.hpp |
/// | 8 dynamics of open chains | dynamics.hpp |
/// | 9 trajectory generation | trajectory.hpp |
/// | 11 robot control | control.hpp |
/// | 6 every analytic IK solution of a 6R arm (Paden–Kahan subproblems, mr::AnalyticIkSolver) | analytic_ik.hpp |
/// | exceptions | errors.hpp |
/// | mr::Model, a robot prepared once for repeated allocation-free FK/Jacobian/dynamics | model.hpp |
#ifndef MODERN_ROBOTICS_MODERN_ROBOTICS_HPP
#define MODERN_ROBOTICS_MODERN_ROBOTICS_HPP

#include "modern_robotics/errors.hpp"
#include "modern_robotics/rigid_body.hpp"
#include "modern_robotics/forward_kinematics.hpp"
#include "modern_robotics/velocity_kinematics.hpp"
#include "modern_robotics/inverse_kinematics.hpp"
#include "modern_robotics/dynamics.hpp"
#include "modern_robotics/trajectory.hpp"
#include "modern_robotics/control.hpp"
#include "modern_robotics/model.hpp"
#include "modern_robotics/robot.hpp"
#include "modern_robotics/ik_robust.hpp"
#include "modern_robotics/analytic_ik.hpp"

#endif  // MODERN_ROBOTICS_MODERN_ROBOTICS_HPP
