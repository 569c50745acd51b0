# Every IK solution of the UR5 from its URDF, built against the installed package as a
# downstream project does: -DMR_BACKEND=cpp (the C++ library) or rust (the Rust crate
# through the C ABI); the C program links the C ABI.
cmake_minimum_required(VERSION 3.16)
project(mr_all_ik LANGUAGES C CXX)
set(MR_BACKEND cpp CACHE STRING "cpp or rust")
find_package(modern_robotics REQUIRED)
add_executable(all_ik_ur5_cpp all_ik_ur5.cpp)
target_link_libraries(all_ik_ur5_cpp PRIVATE modern_robotics::${MR_BACKEND})
target_compile_features(all_ik_ur5_cpp PRIVATE cxx_std_17)
add_executable(all_ik_ur5_c all_ik_ur5.c)
target_link_libraries(all_ik_ur5_c PRIVATE modern_robotics::capi)
