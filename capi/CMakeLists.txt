# The C ABI over the Rust crate (crate modern_robotics_capi, built by cargo) and the
# header-only C++ layer over it.
#
# Targets (all INTERFACE targets wrapping the libraries cargo builds):
#   modern_robotics_capi         the static library + system libs     (alias modern_robotics::capi)
#   modern_robotics_capi_shared  the shared library                   (alias modern_robotics::capi_shared)
#   modern_robotics_rust         the C++ mr:: API over the C ABI:      (alias modern_robotics::rust)
#                                capi + Armadillo + capi/cpp/include
#   modern_robotics_capi_cargo   the custom target running `cargo build --release`
#
# Installed: lib/libmodern_robotics_capi.{a,so}, include/modern_robotics.h, the C++ layer
# as include/modern_robotics_rust/modern_robotics/ (the shared *.hpp declarations, this
# backend's backend.hpp, rust/*.hxx and detail/), the export file
# <libdir>/cmake/modern_robotics/modern_robotics-capi-targets.cmake (modern_robotics::capi,
# ::capi_shared, ::rust; included by the top-level package config) and
# <libdir>/pkgconfig/modern_robotics_capi.pc.

find_program(MR_CARGO cargo HINTS "$ENV{HOME}/.cargo/bin" DOC "cargo, to build the C ABI")
if(NOT MR_CARGO)
  message(FATAL_ERROR "cargo not found: install Rust (rustup) or configure with -DMR_BUILD_CAPI=OFF")
endif()
find_package(Armadillo REQUIRED)

set(MR_CARGO_TARGET_DIR "${PROJECT_SOURCE_DIR}/target" CACHE PATH
    "CARGO_TARGET_DIR for the C ABI build (default: the workspace's target/)")
set(MR_CAPI_LIB_DIR "${MR_CARGO_TARGET_DIR}/release")
set(MR_CAPI_STATIC_LIB "${MR_CAPI_LIB_DIR}/libmodern_robotics_capi.a")
set(MR_CAPI_SHARED_LIB "${MR_CAPI_LIB_DIR}/libmodern_robotics_capi.so")
# What a Rust staticlib needs from the system (`--print native-static-libs`, minus libc and
# libgcc_s, which the compiler driver links anyway).
set(MR_CAPI_SYSTEM_LIBS pthread dl m)

# cargo decides what is stale, so the target always runs and is quick when nothing changed.
add_custom_target(modern_robotics_capi_cargo ALL
  COMMAND ${CMAKE_COMMAND} -E env "CARGO_TARGET_DIR=${MR_CARGO_TARGET_DIR}"
          ${MR_CARGO} build --release --locked -p modern_robotics_capi
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  BYPRODUCTS ${MR_CAPI_STATIC_LIB} ${MR_CAPI_SHARED_LIB}
  COMMENT "cargo build --release -p modern_robotics_capi"
  VERBATIM USES_TERMINAL)

set(_mr_capi_include $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

add_library(modern_robotics_capi INTERFACE)
target_include_directories(modern_robotics_capi INTERFACE ${_mr_capi_include})
target_link_libraries(modern_robotics_capi INTERFACE
  $<BUILD_INTERFACE:${MR_CAPI_STATIC_LIB}>
  $<INSTALL_INTERFACE:$<INSTALL_PREFIX>/${CMAKE_INSTALL_LIBDIR}/libmodern_robotics_capi.a>
  ${MR_CAPI_SYSTEM_LIBS})
add_dependencies(modern_robotics_capi modern_robotics_capi_cargo)
set_target_properties(modern_robotics_capi PROPERTIES EXPORT_NAME capi)
add_library(modern_robotics::capi ALIAS modern_robotics_capi)

add_library(modern_robotics_capi_shared INTERFACE)
target_include_directories(modern_robotics_capi_shared INTERFACE ${_mr_capi_include})
target_link_libraries(modern_robotics_capi_shared INTERFACE
  $<BUILD_INTERFACE:${MR_CAPI_SHARED_LIB}>
  $<INSTALL_INTERFACE:$<INSTALL_PREFIX>/${CMAKE_INSTALL_LIBDIR}/libmodern_robotics_capi.so>)
add_dependencies(modern_robotics_capi_shared modern_robotics_capi_cargo)
set_target_properties(modern_robotics_capi_shared PROPERTIES EXPORT_NAME capi_shared)
add_library(modern_robotics::capi_shared ALIAS modern_robotics_capi_shared)

# The C++ mr:: API over the C ABI: same header names as modern_robotics::cpp.
add_library(modern_robotics_rust INTERFACE)
# capi/cpp/include (the bodies, and a backend.hpp selecting them) before the shared
# declarations in cpp/include.
target_include_directories(modern_robotics_rust INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/cpp/include>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/cpp/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/modern_robotics_rust>)
target_include_directories(modern_robotics_rust SYSTEM INTERFACE ${ARMADILLO_INCLUDE_DIRS})
target_link_libraries(modern_robotics_rust INTERFACE modern_robotics_capi ${ARMADILLO_LIBRARIES})
target_compile_features(modern_robotics_rust INTERFACE cxx_std_17)
set_target_properties(modern_robotics_rust PROPERTIES EXPORT_NAME rust)
add_library(modern_robotics::rust ALIAS modern_robotics_rust)
unset(_mr_capi_include)

# --- install -----------------------------------------------------------------------------
install(TARGETS modern_robotics_capi modern_robotics_capi_shared modern_robotics_rust
        EXPORT modern_robotics-capi-targets)
install(FILES ${MR_CAPI_STATIC_LIB} ${MR_CAPI_SHARED_LIB}
        DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/include/modern_robotics.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/cpp/include/modern_robotics
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/modern_robotics_rust
        FILES_MATCHING PATTERN "*.hpp" PATTERN "backend.hpp" EXCLUDE)
# The Rust backend adds only its selector and its bodies (rust/*.hxx, detail/): every
# declaration header above is the shared one, never replaced by a file of this directory.
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/cpp/include/modern_robotics/backend.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/modern_robotics_rust/modern_robotics)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/cpp/include/modern_robotics/rust
                  ${CMAKE_CURRENT_SOURCE_DIR}/cpp/include/modern_robotics/detail
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/modern_robotics_rust/modern_robotics
        FILES_MATCHING PATTERN "*.hpp" PATTERN "*.hxx")
install(EXPORT modern_robotics-capi-targets
        FILE modern_robotics-capi-targets.cmake
        NAMESPACE modern_robotics::
        DESTINATION ${MR_CMAKE_INSTALL_DIR})

# pkg-config, relocatable: the prefix is found from the .pc file's own directory.
set(_mr_pc_dir ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(MR_CAPI_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
  string(REGEX REPLACE "[^/]+" ".." _mr_up "${_mr_pc_dir}")
  set(MR_CAPI_PC_PREFIX "\${pcfiledir}/${_mr_up}")
  unset(_mr_up)
endif()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/modern_robotics_capi.pc.in
               ${CMAKE_CURRENT_BINARY_DIR}/modern_robotics_capi.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/modern_robotics_capi.pc DESTINATION ${_mr_pc_dir})
unset(_mr_pc_dir)

# --- tests: the C test programs and the C++-layer test (ctest label "capi") ---------------
if(MR_BUILD_TESTS)
  find_package(Threads REQUIRED)
  file(GLOB MR_CAPI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.c)
  foreach(_src ${MR_CAPI_TEST_SOURCES})
    get_filename_component(_name ${_src} NAME_WE)
    add_executable(capi_${_name} ${_src})
    set_target_properties(capi_${_name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                          C_EXTENSIONS OFF)
    target_compile_options(capi_${_name} PRIVATE -Wall -Wextra -Werror -pedantic)
    target_link_libraries(capi_${_name} PRIVATE modern_robotics_capi Threads::Threads)
    add_test(NAME "capi: ${_name}" COMMAND capi_${_name})
    # The URDF files by absolute path, so ctest passes from any working directory.
    set_tests_properties("capi: ${_name}" PROPERTIES LABELS capi ENVIRONMENT
                         "RUST_BACKTRACE=0;MR_URDF_DIR=${PROJECT_SOURCE_DIR}/fixtures/robots/urdf")
  endforeach()
  unset(_src)
  unset(_name)
  # The C++ layer through the in-tree modern_robotics::rust target.
  add_executable(capi_test_cpp_layer ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_cpp_layer.cpp)
  target_compile_options(capi_test_cpp_layer PRIVATE -Wall -Wextra -Werror -pedantic)
  target_link_libraries(capi_test_cpp_layer PRIVATE modern_robotics::rust Threads::Threads)
  add_test(NAME "capi: test_cpp_layer" COMMAND capi_test_cpp_layer)
  set_tests_properties("capi: test_cpp_layer" PROPERTIES LABELS capi)
endif()
