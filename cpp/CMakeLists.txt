# The C++ library `mr` on Armadillo (namespace mr, headers <modern_robotics/...>).
#
# Targets:
#   modern_robotics_cpp          shared library   (alias modern_robotics::cpp)
#   modern_robotics_cpp_static   static library   (alias modern_robotics::cpp_static)
#   mr_cpp_tests                 the Catch2 tests (ctest label "cpp")
#
# Both libraries are exported as modern_robotics::cpp / modern_robotics::cpp_static in
# <libdir>/cmake/modern_robotics/modern_robotics-cpp-targets.cmake, included by the
# top-level package config. A pkg-config file modern_robotics_cpp.pc is installed too.
#
# Sources are globbed (CONFIGURE_DEPENDS), so a new chapter file in src/ or a new test
# file in tests/ joins the build without editing this file.

find_package(Armadillo REQUIRED)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

set(MR_CPP_WARNINGS -Wall -Wextra -Werror)

# Sanitizers (MR_SANITIZE, e.g. "address,undefined"): the library and the tests.
set(MR_CPP_SANITIZE_COMPILE "")
set(MR_CPP_SANITIZE_LINK "")
if(MR_SANITIZE)
  set(MR_CPP_SANITIZE_COMPILE -fsanitize=${MR_SANITIZE} -fno-omit-frame-pointer
                              -fno-sanitize-recover=all)
  set(MR_CPP_SANITIZE_LINK -fsanitize=${MR_SANITIZE})
endif()

find_library(MR_TINYXML2_LIBRARY tinyxml2 REQUIRED)
# expat checks every URDF document before tinyxml2 builds its tree (src/urdf_xml.cpp):
# a private dependency, found again by the package config for the static library.
find_package(EXPAT REQUIRED)
file(GLOB MR_CPP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB MR_CPP_PUBLIC_HEADERS CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/include/modern_robotics/*.hpp)

# One set of position-independent objects, linked into both libraries.
add_library(modern_robotics_cpp_objects OBJECT ${MR_CPP_SOURCES})
set_target_properties(modern_robotics_cpp_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(modern_robotics_cpp_objects
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(modern_robotics_cpp_objects SYSTEM PUBLIC ${ARMADILLO_INCLUDE_DIRS})
target_link_libraries(modern_robotics_cpp_objects PRIVATE EXPAT::EXPAT)
target_compile_options(modern_robotics_cpp_objects PRIVATE ${MR_CPP_WARNINGS}
                       ${MR_CPP_SANITIZE_COMPILE})
# The library checks every shape itself before indexing; in Release, Armadillo's own
# bounds checks are switched off for speed (they stay on in Debug and in the sanitizer
# build, which runs the same tests).
target_compile_definitions(modern_robotics_cpp_objects PRIVATE
                           $<$<CONFIG:Release>:ARMA_NO_DEBUG>)

foreach(_kind shared static)
  if(_kind STREQUAL "shared")
    set(_tgt modern_robotics_cpp)
    set(_export_name cpp)
    add_library(${_tgt} SHARED $<TARGET_OBJECTS:modern_robotics_cpp_objects>)
    set_target_properties(${_tgt} PROPERTIES VERSION ${PROJECT_VERSION}
                          SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  else()
    set(_tgt modern_robotics_cpp_static)
    set(_export_name cpp_static)
    add_library(${_tgt} STATIC $<TARGET_OBJECTS:modern_robotics_cpp_objects>)
  endif()
  set_target_properties(${_tgt} PROPERTIES OUTPUT_NAME modern_robotics_cpp
                        EXPORT_NAME ${_export_name})
  target_compile_features(${_tgt} PUBLIC cxx_std_17)
  target_include_directories(${_tgt} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  # Armadillo by absolute library path, so the exported target links downstream without
  # an imported Armadillo target (CMake's FindArmadillo defines none).
  target_link_libraries(${_tgt} PUBLIC ${ARMADILLO_LIBRARIES})
  # tinyxml2 reads URDF (src/robot.cpp), also by absolute path.
  target_link_libraries(${_tgt} PRIVATE ${MR_TINYXML2_LIBRARY} EXPAT::EXPAT)
  if(MR_SANITIZE)
    target_link_options(${_tgt} PUBLIC $<BUILD_INTERFACE:${MR_CPP_SANITIZE_LINK}>)
  endif()
  add_library(modern_robotics::${_export_name} ALIAS ${_tgt})
endforeach()
unset(_tgt)
unset(_export_name)
unset(_kind)

# --- install: libraries, headers, CMake export, pkg-config -------------------------------
install(TARGETS modern_robotics_cpp modern_robotics_cpp_static
        EXPORT modern_robotics-cpp-targets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${MR_CPP_PUBLIC_HEADERS}
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/modern_robotics)
install(EXPORT modern_robotics-cpp-targets
        FILE modern_robotics-cpp-targets.cmake
        NAMESPACE modern_robotics::
        DESTINATION ${MR_CMAKE_INSTALL_DIR})

# Relocatable: the prefix is found from the .pc file's own directory.
set(MR_PC_DIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(MR_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
  string(REGEX REPLACE "[^/]+" ".." _mr_up "${MR_PC_DIR}")
  set(MR_PC_PREFIX "\${pcfiledir}/${_mr_up}")
  unset(_mr_up)
endif()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/cmake/modern_robotics_cpp.pc.in
               ${CMAKE_CURRENT_BINARY_DIR}/modern_robotics_cpp.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/modern_robotics_cpp.pc
        DESTINATION ${MR_PC_DIR})

# --- tests -------------------------------------------------------------------------------
if(MR_BUILD_TESTS)
  find_package(Catch2 REQUIRED)
  include(Catch)
  file(GLOB MR_CPP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  add_executable(mr_cpp_tests ${MR_CPP_TEST_SOURCES})
  find_package(Threads REQUIRED)
  target_link_libraries(mr_cpp_tests PRIVATE modern_robotics_cpp Catch2::Catch2 Threads::Threads)
  # tests/ for the shared helpers; src/ so unit tests can reach the private kernels.
  target_include_directories(mr_cpp_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests
                             ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_options(mr_cpp_tests PRIVATE ${MR_CPP_WARNINGS} ${MR_CPP_SANITIZE_COMPILE})
  target_compile_definitions(mr_cpp_tests PRIVATE
    MR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catch_discover_tests(mr_cpp_tests
    TEST_PREFIX "cpp: "
    PROPERTIES LABELS cpp)

  # No heap allocation per joint (interposes the allocator, so not with sanitizers).
  if(NOT MR_SANITIZE AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
    add_executable(mr_cpp_alloc_check ${CMAKE_CURRENT_SOURCE_DIR}/tests/alloc/alloc_check.cpp)
    target_link_libraries(mr_cpp_alloc_check PRIVATE modern_robotics_cpp ${CMAKE_DL_LIBS})
    target_compile_options(mr_cpp_alloc_check PRIVATE ${MR_CPP_WARNINGS})
    add_test(NAME "cpp: no heap allocation per joint (FK, Jacobians, dynamics, Model)" COMMAND mr_cpp_alloc_check)
    set_tests_properties("cpp: no heap allocation per joint (FK, Jacobians, dynamics, Model)"
                         PROPERTIES LABELS cpp)
  endif()
endif()
