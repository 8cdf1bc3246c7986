cmake_minimum_required(VERSION 3.18)
project(ancf VERSION 0.2.0 LANGUAGES C)

# Gradient-deficient ANCF beams and shells (Liu, Tian, Hu, Nonlinear Dyn 2012)
# on SUNDIALS (KINSOL, IDA), SuiteSparse KLU and libyaml, Debian packages only.

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra -Wpedantic -Werror)
# ASan + UBSan build of everything (library, CLI, tests): the test suite's
# second pass in tools/test-all.sh. Any finding aborts (no recovery).
option(ANCF_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(ANCF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_definitions(_DEFAULT_SOURCE)

find_package(SUNDIALS 6 REQUIRED CONFIG)
include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)

# The library, layer by layer (docs/architecture.md); every .c file of a
# layer's folder is part of it, so a new element type, constraint kind,
# solver or load type is its own file plus its registry line, nothing here.
file(GLOB ANCF_LIBRARY_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/engine/base/*.c
  ${CMAKE_CURRENT_SOURCE_DIR}/elements/*.c
  ${CMAKE_CURRENT_SOURCE_DIR}/constraints/*.c
  ${CMAKE_CURRENT_SOURCE_DIR}/engine/linalg/*.c
  ${CMAKE_CURRENT_SOURCE_DIR}/engine/core/*.c
  ${CMAKE_CURRENT_SOURCE_DIR}/engine/core/loads/*.c
  ${CMAKE_CURRENT_SOURCE_DIR}/engine/core/forces/*.c
  ${CMAKE_CURRENT_SOURCE_DIR}/engine/core/contact/*.c
  ${CMAKE_CURRENT_SOURCE_DIR}/engine/solvers/*.c
  ${CMAKE_CURRENT_SOURCE_DIR}/engine/case/*.c
  ${CMAKE_CURRENT_SOURCE_DIR}/engine/output/*.c
  ${CMAKE_CURRENT_SOURCE_DIR}/engine/api/*.c)
# Compiled once, as position-independent code, and packed twice: into
# libancf.so (the `ancf` target; what the CLI, the tests and a program
# linking ancf::ancf use) and into libancf.a (ancf_static; ancf::ancf_static
# for a program that wants no run-time dependency on libancf).
add_library(ancf_objects OBJECT ${ANCF_LIBRARY_SOURCES})
set_target_properties(ancf_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(ancf SHARED $<TARGET_OBJECTS:ancf_objects>)
add_library(ancf_static STATIC $<TARGET_OBJECTS:ancf_objects>)
# Both files are libancf: `-lancf` picks the .so, `-l:libancf.a` or
# pkg-config --static with -Wl,-Bstatic the archive. Every symbol of the .so
# stays visible: the CLI and the internal C tests link it and call the
# engine's own functions (engine/api/ancf.h), not only include/ancf/ancf.h.
set_target_properties(ancf PROPERTIES
  OUTPUT_NAME ancf VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME ancf)
set_target_properties(ancf_static PROPERTIES OUTPUT_NAME ancf EXPORT_NAME ancf_static)
# Element kernels: let the compiler fuse a*b + c into FMA where the CPU has
# it (the x86-64-v3 clone of elements/dense.h); ISO C mode turns it off.
if(CMAKE_C_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(elements/beam.c elements/beam_exact.c
                              elements/shell.c PROPERTIES
                              COMPILE_OPTIONS "-ffp-contract=fast")
endif()

find_package(Threads REQUIRED)
# zlib: the compressed binary VTU output (engine/output/vtu_writer.c)
find_package(ZLIB REQUIRED)
# ARPACK-ng: the Lanczos eigensolver of solver.type: modal
# (engine/solvers/modal.c, its C interface arpack/arpack.h)
find_library(ARPACK_LIBRARY arpack REQUIRED)
find_path(ARPACK_INCLUDE_DIR arpack/arpack.h REQUIRED)
# The dependencies, per target. In the build tree every target that links
# the library sees the engine's headers (the source root: "engine/...") and
# the dependencies' headers they include. Installed, the shared library
# needs nothing from its user (its DT_NEEDED entries pull SUNDIALS, KLU,
# libyaml in, and include/ancf/ancf.h includes only <stddef.h>), so those
# requirements are BUILD_INTERFACE only there; the static library needs
# every dependency on its user's link line, so ancf::ancf_static carries
# them (ancfConfig.cmake finds them again: cmake/ancfConfig.cmake.in).
set(ANCF_DEPENDENCIES
  SUNDIALS::kinsol_shared
  SUNDIALS::ida_shared
  SUNDIALS::sunlinsolklu_shared
  SUNDIALS::sunmatrixsparse_shared
  SUNDIALS::nvecserial_shared
  PkgConfig::YAML
  Threads::Threads
  ZLIB::ZLIB
  ${ARPACK_LIBRARY}
  m)
# (include/ too: the library's own sources may include <ancf/ancf.h> as
# its users do.)
target_include_directories(ancf_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                               ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ancf_objects PUBLIC ${ANCF_DEPENDENCIES})
target_include_directories(ancf_objects PRIVATE ${ARPACK_INCLUDE_DIR})
foreach(target ancf ancf_static)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
endforeach()
foreach(dependency ${ANCF_DEPENDENCIES})
  target_link_libraries(ancf PUBLIC $<BUILD_INTERFACE:${dependency}>)
endforeach()
target_link_libraries(ancf_static PUBLIC ${ANCF_DEPENDENCIES})
# Optional SuiteSparse back ends of solver.linear_solver (GPL-2+: linking
# either makes the binaries GPL; the sources stay BSD-3,
# third_party_notes.md): UMFPACK (multifrontal LU) and CHOLMOD (supernodal
# Cholesky, whose Supernodal module is GPL-2+). -DANCF_WITH_UMFPACK=OFF
# -DANCF_WITH_CHOLMOD=OFF builds with KLU only.
option(ANCF_WITH_UMFPACK "link SuiteSparse UMFPACK (GPL-2+)" ON)
option(ANCF_WITH_CHOLMOD "link SuiteSparse CHOLMOD (GPL-2+ Supernodal module)" ON)
# ANCF_PC_LIBS_PRIVATE collects the -l flags of ancf.pc's Libs.private.
set(ANCF_PC_LIBS_PRIVATE "")
function(ancf_optional_suitesparse option library header)
  if(${option})
    find_library(${option}_LIBRARY ${library} REQUIRED)
    find_path(${option}_INCLUDE_DIR ${header} PATH_SUFFIXES suitesparse REQUIRED)
    target_compile_definitions(ancf_objects PUBLIC ${option})
    target_include_directories(ancf_objects PRIVATE ${${option}_INCLUDE_DIR})
    target_compile_definitions(ancf PUBLIC $<BUILD_INTERFACE:${option}>)
    target_compile_definitions(ancf_static PUBLIC $<BUILD_INTERFACE:${option}>)
    target_link_libraries(ancf PUBLIC $<BUILD_INTERFACE:${${option}_LIBRARY}>)
    target_link_libraries(ancf_static PUBLIC ${${option}_LIBRARY})
    set(ANCF_PC_LIBS_PRIVATE "${ANCF_PC_LIBS_PRIVATE} -l${library}" PARENT_SCOPE)
  endif()
endfunction()
ancf_optional_suitesparse(ANCF_WITH_UMFPACK umfpack umfpack.h)
ancf_optional_suitesparse(ANCF_WITH_CHOLMOD cholmod cholmod.h)

add_executable(ancf_cli engine/cli/main.c engine/cli/bench.c
               engine/cli/bench_write.c engine/cli/bench_kernels.c
               engine/cli/compare.c engine/cli/runner.c)
# Installed to bin/, it finds the installed libancf.so in ../lib whatever
# the prefix (the build tree's own binary keeps CMake's build RPATH).
file(RELATIVE_PATH ANCF_BIN_TO_LIB
     ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(ancf_cli PROPERTIES
  OUTPUT_NAME ancf
  INSTALL_RPATH "$ORIGIN/${ANCF_BIN_TO_LIB}")
target_link_libraries(ancf_cli PRIVATE ancf)

# Measurements, not tests (docs/performance.md): the cost of contact
# detection against the element count.
add_executable(bench_broad_phase bench/broad_phase.c)
target_link_libraries(bench_broad_phase PRIVATE ancf_static m)
add_executable(bench_ida_contact bench/ida_contact_events.c)
target_link_libraries(bench_ida_contact PRIVATE ancf_static m)

# ---- install: header, libraries, CLI, pkg-config file, CMake package ----
include(CMakePackageConfigHelpers)
set(ANCF_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ancf)
install(TARGETS ancf ancf_static EXPORT ancfTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ancf_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Only the umbrella header: the engine's own headers are not an interface.
install(FILES include/ancf/ancf.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ancf)
install(EXPORT ancfTargets NAMESPACE ancf:: DESTINATION ${ANCF_CMAKE_DIR})
configure_package_config_file(cmake/ancfConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/ancfConfig.cmake
  INSTALL_DESTINATION ${ANCF_CMAKE_DIR})
# 0.x: a minor version may change the interface, so only 0.2.* matches 0.2.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ancfConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ancfConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/ancfConfigVersion.cmake
        DESTINATION ${ANCF_CMAKE_DIR})
# Plain -l flags: Debian ships no .pc files for SUNDIALS or SuiteSparse,
# and naming libyaml's (yaml-0.1) in Requires.private would make even a
# shared-library user's `pkg-config --cflags ancf` fail without libyaml-dev.
set(ANCF_PC_LIBS_PRIVATE "-lsundials_kinsol -lsundials_ida \
-lsundials_sunlinsolklu -lsundials_sunmatrixsparse -lsundials_nvecserial \
-lklu${ANCF_PC_LIBS_PRIVATE} -lyaml -lz -larpack -lpthread -lm")
file(RELATIVE_PATH ANCF_PC_TO_PREFIX
     ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" ANCF_PC_TO_PREFIX "${ANCF_PC_TO_PREFIX}")
foreach(dir LIBDIR INCLUDEDIR)
  if(IS_ABSOLUTE "${CMAKE_INSTALL_${dir}}")
    set(ANCF_PC_${dir} "${CMAKE_INSTALL_${dir}}")
  else()
    set(ANCF_PC_${dir} "\${prefix}/${CMAKE_INSTALL_${dir}}")
  endif()
endforeach()
configure_file(cmake/ancf.pc.in ${CMAKE_CURRENT_BINARY_DIR}/ancf.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ancf.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(ANCF_PYTHON) # the Python package (python/CMakeLists.txt, docs/python.md)
  add_subdirectory(python)
endif()
