/// \file modern_robotics.hpp
/// \brief The whole `mr::` API of Modern Robotics — Rust backend (CMake target
/// modern_robotics::rust): the same declarations, header names and exceptions as the C++
/// library (modern_robotics::cpp), implemented header-only over the C ABI of the Rust crate
/// (`<modern_robotics.h>`, library modern_robotics::capi). A program switches backend by
/// linking the other target; no source change. `MR_BACKEND_RUST` is defined to 1 here so
/// a program can report which one it was built with.
#ifndef MODERN_ROBOTICS_RUST_MODERN_ROBOTICS_HPP
#define MODERN_ROBOTICS_RUST_MODERN_ROBOTICS_HPP

/// \brief Defined (to 1) by the Rust backend's umbrella header only.
#define MR_BACKEND_RUST 1

#include "modern_robotics/errors.hpp"
#include "modern_robotics/rigid_body.hpp"
#include "modern_robotics/forward_kinematics.hpp"
#include "modern_robotics/velocity_kinematics.hpp"
#include "modern_robotics/inverse_kinematics.hpp"
#include "modern_robotics/dynamics.hpp"
#include "modern_robotics/trajectory.hpp"
#include "modern_robotics/control.hpp"
#include "modern_robotics/model.hpp"
#include "modern_robotics/ik_robust.hpp"

#endif  // MODERN_ROBOTICS_RUST_MODERN_ROBOTICS_HPP
