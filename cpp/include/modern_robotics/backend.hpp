/// \file backend.hpp
/// \brief Which backend gives the bodies of the `mr::` API declared in these headers.
///
/// The declarations and their documentation exist once (cpp/include/modern_robotics). This
/// file, in the C++ library's include directory (modern_robotics::cpp), sets
/// `MR_BACKEND_RUST` to 0: the bodies are compiled into the library. The Rust backend
/// (modern_robotics::rust) has its own `<modern_robotics/backend.hpp>`, found first on its
/// include path, that sets it to 1: each header then includes the header-only bodies over
/// the C ABI (`modern_robotics/rust/*.hxx`). A program may test `MR_BACKEND_RUST` to
/// report which backend it was built with.
#ifndef MODERN_ROBOTICS_BACKEND_HPP
#define MODERN_ROBOTICS_BACKEND_HPP

/// 0: the C++ library on Armadillo provides the bodies.
#define MR_BACKEND_RUST 0

#endif  // MODERN_ROBOTICS_BACKEND_HPP
