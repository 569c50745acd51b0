/// \file backend.hpp
/// \brief The Rust backend's backend selector (see the C++ library's backend.hpp): this
/// include directory comes first on modern_robotics::rust's include path, so the shared
/// `mr::` headers find this file and include the header-only bodies over the C ABI.
#ifndef MODERN_ROBOTICS_BACKEND_HPP
#define MODERN_ROBOTICS_BACKEND_HPP

/// 1: the bodies are the header-only layer over `<modern_robotics.h>` (modern_robotics/rust/*.hxx).
#define MR_BACKEND_RUST 1

#endif  // MODERN_ROBOTICS_BACKEND_HPP
