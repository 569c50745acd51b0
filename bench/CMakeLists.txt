# The benchmark harness of our C++ library (added by the top-level CMakeLists.txt when
# MR_BUILD_BENCH=ON): the "cpp" and "cpp_model" worker of the interleaved driver
# (mr_cpp_bench --worker), or Google Benchmark alone. The Pinocchio harness is a separate
# project (bench/pinocchio), built without -march=native; the Rust and C ABI contestants
# live in the Rust worker (bench/rust, binary mr_bench_worker).
find_package(benchmark REQUIRED)
find_package(nlohmann_json REQUIRED)

add_executable(mr_cpp_bench cpp/cpp_bench.cpp)
target_include_directories(mr_cpp_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(mr_cpp_bench PRIVATE modern_robotics::cpp_static benchmark::benchmark
                      nlohmann_json::nlohmann_json)
target_compile_options(mr_cpp_bench PRIVATE -O3 -Wall -Wextra -Werror)
target_compile_definitions(mr_cpp_bench PRIVATE ARMA_NO_DEBUG)
