// The library's number formatting lives with the headers both backends share
// (modern_robotics/detail/format.hpp); the sources of the C++ library include it from here.
#ifndef MODERN_ROBOTICS_SRC_DETAIL_FORMAT_HPP
#define MODERN_ROBOTICS_SRC_DETAIL_FORMAT_HPP

#include "modern_robotics/detail/format.hpp"

#endif  // MODERN_ROBOTICS_SRC_DETAIL_FORMAT_HPP
