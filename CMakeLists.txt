# modern-robotics: the C++ library (cpp/), the C ABI over the Rust crate (capi/),
# their tests, the conformance runners and the benchmarks.
cmake_minimum_required(VERSION 3.16...3.25)
project(modern_robotics VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(MR_BUILD_TESTS "Build the tests" ON)
option(MR_BUILD_CAPI "Build the C ABI over the Rust crate (needs cargo)" ON)
option(MR_BUILD_CONFORMANCE "Build the conformance runners" ON)
option(MR_BUILD_BENCH "Build the benchmarks" OFF)
set(MR_SANITIZE "" CACHE STRING "Sanitizers for tests, e.g. address,undefined")

set(MR_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/modern_robotics)

if(MR_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(cpp)
if(MR_BUILD_CAPI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/capi/CMakeLists.txt)
  add_subdirectory(capi)
endif()
# The API check against each backend and the C++ tests run through the Rust backend.
include(cmake/mr_backend_checks.cmake)
if(MR_BUILD_CONFORMANCE)
  foreach(runner cpp capi)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/conformance/${runner}/CMakeLists.txt)
      add_subdirectory(conformance/${runner})
    endif()
  endforeach()
endif()
if(MR_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# The package: find_package(modern_robotics CONFIG REQUIRED) gives
# modern_robotics::cpp, modern_robotics::capi and modern_robotics::rust (whichever were
# installed). Each subdirectory installs its own modern_robotics-<part>-targets.cmake.
configure_package_config_file(cmake/modern_robotics-config.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/modern_robotics-config.cmake
  INSTALL_DESTINATION ${MR_CMAKE_INSTALL_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/modern_robotics-config-version.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/modern_robotics-config.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/modern_robotics-config-version.cmake
        DESTINATION ${MR_CMAKE_INSTALL_DIR})
