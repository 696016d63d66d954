# A user's own model script and element class, built out of tree against abut:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<abut prefix> && cmake --build build
# (or -Dabut_DIR=<abut build dir> against a build tree). No CMAKE_CXX_STANDARD:
# abut::abut carries its C++20 requirement.
cmake_minimum_required(VERSION 3.20)
project(my_model LANGUAGES CXX)
find_package(abut REQUIRED)
add_executable(my_model my_model.cpp)
target_link_libraries(my_model PRIVATE abut::abut)

# The element under the library's contract test suite (shipped with the package).
find_package(GTest REQUIRED)
add_executable(storey_shear_spring_test storey_shear_spring_test.cpp)
target_link_libraries(storey_shear_spring_test PRIVATE abut::abut GTest::gtest GTest::gtest_main)
