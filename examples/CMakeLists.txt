# The examples, built against an installed libancf (not part of the main
# build):
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build build-examples
#   build-examples/step_pendulum cases/benchmarks/flexible_pendulum.yaml
cmake_minimum_required(VERSION 3.18)
project(ancf_examples LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
find_package(ancf 0.2 REQUIRED)

# ancf::ancf is libancf.so; ancf::ancf_static is libancf.a, which brings
# its dependencies (SUNDIALS, KLU, libyaml, ...) onto the link line.
option(ANCF_EXAMPLES_STATIC "link libancf.a (ancf::ancf_static)" OFF)
set(ancf_target ancf::ancf)
if(ANCF_EXAMPLES_STATIC)
  set(ancf_target ancf::ancf_static)
endif()

add_executable(step_pendulum step_pendulum.c)
target_compile_options(step_pendulum PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(step_pendulum PRIVATE ${ancf_target})
# Runs without LD_LIBRARY_PATH: CMake puts the directory of the linked
# libancf.so into the build tree binary's RPATH, and an installed copy
# (cmake --install) keeps it through INSTALL_RPATH_USE_LINK_PATH.
set_target_properties(step_pendulum PROPERTIES INSTALL_RPATH_USE_LINK_PATH ON)
install(TARGETS step_pendulum)
