# The C++ conformance runner, one source (runner.cpp) built once per C++ backend:
#
#   mr_conformance_cpp    against modern_robotics::cpp  (the Armadillo library, cpp/)
#   mr_conformance_capi   against modern_robotics::rust (the header-only mr:: layer over the
#                         C ABI, capi/) — the "capi" column of the conformance report
#
# Both take a fixture directory and --json OUT (see conformance/RUNNERS.md). The list of
# runners configured here is written to ${CMAKE_CURRENT_BINARY_DIR}/backends.txt, so
# `make conformance` knows which backends must produce results.
#
# Tests: the Catch2 unit tests of the pass rule and the input conversion (check.hpp,
# inputs.hpp; ctest label "conformance"),
# and each runner over the committed fixtures/ (label "conformance-fixtures").

find_package(nlohmann_json 3 REQUIRED)
find_package(Armadillo REQUIRED)

set(MR_CONFORMANCE_WARNINGS -Wall -Wextra -Werror)
set(MR_CONFORMANCE_BACKENDS "")

function(mr_conformance_runner name backend target)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/runner.cpp ${CMAKE_CURRENT_SOURCE_DIR}/urdf.cpp ${CMAKE_CURRENT_SOURCE_DIR}/ik.cpp ${CMAKE_CURRENT_SOURCE_DIR}/analytic.cpp)
  set_target_properties(${name} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
                        CXX_EXTENSIONS OFF)
  target_link_libraries(${name} PRIVATE ${target} nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE MR_CONFORMANCE_BACKEND="${backend}")
  target_compile_options(${name} PRIVATE ${MR_CONFORMANCE_WARNINGS})
  if(MR_BUILD_TESTS)
    add_test(NAME "conformance: ${backend} runner over fixtures/"
             COMMAND ${name} ${PROJECT_SOURCE_DIR}/fixtures --quiet)
    set_tests_properties("conformance: ${backend} runner over fixtures/"
                         PROPERTIES LABELS conformance-fixtures)
  endif()
endfunction()

if(TARGET modern_robotics::cpp)
  mr_conformance_runner(mr_conformance_cpp cpp modern_robotics::cpp)
  list(APPEND MR_CONFORMANCE_BACKENDS cpp)
endif()
if(TARGET modern_robotics::rust)
  mr_conformance_runner(mr_conformance_capi capi modern_robotics::rust)
  list(APPEND MR_CONFORMANCE_BACKENDS capi)
endif()

string(REPLACE ";" "\n" _mr_backends "${MR_CONFORMANCE_BACKENDS}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/backends.txt "${_mr_backends}\n")
unset(_mr_backends)

if(MR_BUILD_TESTS)
  find_package(Catch2 REQUIRED)
  include(Catch)
  add_executable(mr_conformance_check_tests ${CMAKE_CURRENT_SOURCE_DIR}/check_tests.cpp)
  set_target_properties(mr_conformance_check_tests PROPERTIES CXX_STANDARD 17
                        CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_link_libraries(mr_conformance_check_tests PRIVATE Catch2::Catch2
                        nlohmann_json::nlohmann_json ${ARMADILLO_LIBRARIES})
  target_include_directories(mr_conformance_check_tests SYSTEM PRIVATE ${ARMADILLO_INCLUDE_DIRS})
  target_compile_options(mr_conformance_check_tests PRIVATE ${MR_CONFORMANCE_WARNINGS})
  catch_discover_tests(mr_conformance_check_tests TEST_PREFIX "conformance: "
                       PROPERTIES LABELS conformance)
endif()
