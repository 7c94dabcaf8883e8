# pamesh — Polar-Annular Meshes: the library, its C ABI, tests, benchmarks,
# command-line tool and the SWIG Python module.
cmake_minimum_required(VERSION 3.22)

file(STRINGS include/pam.h _pam_version_lines REGEX "#define PAM_VERSION_(MAJOR|MINOR|PATCH) ")
foreach(_line IN LISTS _pam_version_lines)
  string(REGEX MATCH "PAM_VERSION_(MAJOR|MINOR|PATCH) ([0-9]+)" _m "${_line}")
  set(PAM_VERSION_${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
endforeach()
project(pamesh
  VERSION ${PAM_VERSION_MAJOR}.${PAM_VERSION_MINOR}.${PAM_VERSION_PATCH}
  LANGUAGES C CXX)

option(PAMESH_BUILD_TESTS "Build the C++ and C tests" ON)
option(PAMESH_BUILD_BENCH "Build the benchmarks" ON)
option(PAMESH_BUILD_PYTHON "Build the SWIG Python module" ON)
option(PAMESH_BUILD_CLI "Build the pamesh command-line tool" ON)
# The usual CMake switch: OFF builds the static archive libpamesh.a instead of
# libpamesh.so.<major> (its users get PAM_STATIC, see include/pam.h).
option(BUILD_SHARED_LIBS "Build libpamesh as a shared library (OFF: a static archive)" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
include(GNUInstallDirs)

# --- dependencies (Debian packages) ----------------------------------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json REQUIRED)
# Debian's OpenSubdiv CMake config names a static libosdCPU.a it does not
# ship, so find_package(OpenSubdiv) fails: find the library and headers directly.
find_library(OSD_CPU_LIBRARY NAMES osdCPU REQUIRED)
find_path(OSD_INCLUDE_DIR NAMES opensubdiv/far/topologyRefiner.h REQUIRED)

# Our own code builds with every warning as an error; dependency headers are
# included as system headers so their warnings do not count.
set(PAMESH_WARNINGS -Wall -Wextra -Werror)
# GCC 12 reports a false -Wrestrict inside libstdc++'s std::string operators
# at -O2 and above (GCC bug 105329); it is not about our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND PAMESH_WARNINGS -Wno-restrict)
endif()

# --- the core, as objects shared by the library and the C++ tests ----------
file(GLOB PAMESH_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/libpam/mesh/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/libpam/ops/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/libpam/convert/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/libpam/examples/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/libpam/process/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/libpam/rig/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/libpam/sculpt/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/libpam/journal/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/libpam/io/*.cpp)
add_library(pamesh_core OBJECT ${PAMESH_CORE_SOURCES})
target_include_directories(pamesh_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/libpam ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(pamesh_core SYSTEM PUBLIC ${OSD_INCLUDE_DIR})
target_link_libraries(pamesh_core PUBLIC Eigen3::Eigen OpenMeshCore TinyGLTF::TinyGLTF
  nlohmann_json::nlohmann_json)
# OpenMesh and Eigen headers are system headers for us.
get_target_property(_om_inc OpenMeshCore INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(pamesh_core SYSTEM PUBLIC ${_om_inc})
target_compile_definitions(pamesh_core PUBLIC _USE_MATH_DEFINES PAMESH_BUILDING)
# Test builds (the sanitizer suite) check the undo journal's accounting
# invariant after every journal operation.
option(PAMESH_JOURNAL_CHECKS "Check the journal's accounting after every operation" OFF)
if(PAMESH_JOURNAL_CHECKS)
  target_compile_definitions(pamesh_core PUBLIC PAMESH_JOURNAL_CHECKS)
endif()
target_compile_options(pamesh_core PRIVATE ${PAMESH_WARNINGS})

# --- the library with the C ABI ----------------------------------------------
# Shared by default: libpamesh.so.<major> exports only pam_* symbols, each
# carrying the version node PAMESH_<major> of libpam/capi/exports.map. With
# -DBUILD_SHARED_LIBS=OFF it is the static archive libpamesh.a, and PAM_STATIC
# (an INTERFACE definition, also in the static pamesh.pc) makes PAM_API empty
# for its users.
if(BUILD_SHARED_LIBS)
  set(PAMESH_LIBRARY_TYPE SHARED)
else()
  set(PAMESH_LIBRARY_TYPE STATIC)
endif()
# Debian ships osdCPU without a usable CMake package (see above): an imported
# target of our own, re-created by pameshConfig.cmake for static users.
add_library(pamesh::osdCPU UNKNOWN IMPORTED)
set_target_properties(pamesh::osdCPU PROPERTIES IMPORTED_LOCATION ${OSD_CPU_LIBRARY})
file(GLOB PAMESH_CAPI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/libpam/capi/*.cpp)
add_library(pamesh ${PAMESH_LIBRARY_TYPE} ${PAMESH_CAPI_SOURCES} $<TARGET_OBJECTS:pamesh_core>)
add_library(pamesh::pamesh ALIAS pamesh)
# The header is include/pam.h in the source tree and <prefix>/include/pamesh/pam.h
# once installed; build/include/pamesh/pam.h forwards to it so that
# #include <pamesh/pam.h> works in the build tree as well.
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/include/pamesh/pam.h
  CONTENT "/* Generated: the build tree's <pamesh/pam.h>. */\n#include \"${CMAKE_CURRENT_SOURCE_DIR}/include/pam.h\"\n")
target_include_directories(pamesh PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(pamesh PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/libpam)
# The core's objects are inside the library, and the header-only
# dependencies are only needed to compile it: BUILD_INTERFACE keeps them out
# of the exported target. The real libraries stay PRIVATE, which a static
# archive exports as link-only dependencies (found again by pameshConfig.cmake).
target_link_libraries(pamesh PRIVATE $<BUILD_INTERFACE:pamesh_core> $<BUILD_INTERFACE:Eigen3::Eigen>
  $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> OpenMeshCore TinyGLTF::TinyGLTF pamesh::osdCPU)
target_compile_options(pamesh PRIVATE ${PAMESH_WARNINGS})
set_target_properties(pamesh PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
if(BUILD_SHARED_LIBS)
  # Only pam_* symbols leave the library, whatever the dependencies' headers
  # instantiate (tests/check_symbols.sh), under the version node PAMESH_<major>
  # (a SONAME bump renames the node; tests/abi checks the ABI against a baseline).
  set(PAMESH_EXPORTS_MAP ${CMAKE_CURRENT_SOURCE_DIR}/libpam/capi/exports.map)
  file(STRINGS ${PAMESH_EXPORTS_MAP} _pamesh_node REGEX "^PAMESH_${PROJECT_VERSION_MAJOR} ")
  if(NOT _pamesh_node)
    message(FATAL_ERROR "libpam/capi/exports.map must name the version node PAMESH_${PROJECT_VERSION_MAJOR}")
  endif()
  target_link_options(pamesh PRIVATE -Wl,--version-script=${PAMESH_EXPORTS_MAP} -Wl,--no-undefined)
  set_target_properties(pamesh PROPERTIES LINK_DEPENDS ${PAMESH_EXPORTS_MAP})
  # abidw reads the ABI's types from DWARF: the C ABI's own translation units
  # (not the core) carry debug info so tests/abi can compare struct layouts.
  # -g changes no generated code; only types are needed, so GCC skips the
  # costly variable tracking (about +10% compile time instead of +45%), and
  # the sections are compressed. `cmake --install --strip` drops them.
  option(PAMESH_ABI_DEBUG_INFO "Compile libpam/capi with -g so abidw sees the C ABI's types" ON)
  if(PAMESH_ABI_DEBUG_INFO)
    target_compile_options(pamesh PRIVATE -g
      $<$<CXX_COMPILER_ID:GNU>:-fno-var-tracking -fno-var-tracking-assignments>)
    target_link_options(pamesh PRIVATE -Wl,--compress-debug-sections=zlib)
  endif()
else()
  target_compile_definitions(pamesh PUBLIC PAM_STATIC)
endif()

# --- install: library, header, pkg-config and CMake package ------------------
# Everything installed is relocatable: pamesh.pc finds its prefix from its own
# folder (${pcfiledir}), pameshConfig.cmake from its own, and the CLI finds
# libpamesh through a RUNPATH relative to itself. tests/install checks a
# moved install prefix.
set(PAMESH_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/pamesh)
install(TARGETS pamesh EXPORT pameshTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES include/pam.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pamesh)
install(EXPORT pameshTargets NAMESPACE pamesh:: DESTINATION ${PAMESH_INSTALL_CMAKEDIR})
include(CMakePackageConfigHelpers)
if(BUILD_SHARED_LIBS)
  set(PAMESH_CONFIG_STATIC OFF)
else()
  set(PAMESH_CONFIG_STATIC ON)
endif()
configure_package_config_file(cmake/pameshConfig.cmake.in ${CMAKE_BINARY_DIR}/pameshConfig.cmake
  INSTALL_DESTINATION ${PAMESH_INSTALL_CMAKEDIR}
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/pameshConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/pameshConfig.cmake ${CMAKE_BINARY_DIR}/pameshConfigVersion.cmake
  DESTINATION ${PAMESH_INSTALL_CMAKEDIR})
include(cmake/pameshPkgConfig.cmake)

# --- command-line tool ------------------------------------------------------
if(PAMESH_BUILD_CLI)
  # One file per command plus the shared option parser, progress and file helpers.
  file(GLOB PAMESH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
  add_executable(pamesh_cli ${PAMESH_CLI_SOURCES})
  target_link_libraries(pamesh_cli PRIVATE pamesh)
  # `pamesh render` draws with cairo (libcairo2-dev).
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(PAMESH_CAIRO REQUIRED IMPORTED_TARGET cairo)
  target_link_libraries(pamesh_cli PRIVATE PkgConfig::PAMESH_CAIRO)
  target_compile_options(pamesh_cli PRIVATE ${PAMESH_WARNINGS})
  set_target_properties(pamesh_cli PROPERTIES OUTPUT_NAME pamesh
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
    BUILD_RPATH ${CMAKE_BINARY_DIR}/lib)
  # The installed tool finds libpamesh relative to itself ($ORIGIN/../lib),
  # wherever the prefix is moved.
  file(RELATIVE_PATH _pamesh_bin_to_lib ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
  set_target_properties(pamesh_cli PROPERTIES INSTALL_RPATH "$ORIGIN/${_pamesh_bin_to_lib}")
  install(TARGETS pamesh_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# --- tests -----------------------------------------------------------------
if(PAMESH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB PAMESH_CPP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/cpp/*.cpp)
  add_executable(pamesh_cpp_tests ${PAMESH_CPP_TESTS} $<TARGET_OBJECTS:pamesh_core>)
  target_link_libraries(pamesh_cpp_tests PRIVATE pamesh_core GTest::gtest GTest::gtest_main
    ${OSD_CPU_LIBRARY})
  target_compile_options(pamesh_cpp_tests PRIVATE ${PAMESH_WARNINGS})
  target_compile_definitions(pamesh_cpp_tests PRIVATE
    PAMESH_SHARED_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../shared/data")
  add_test(NAME cpp COMMAND pamesh_cpp_tests)

  file(GLOB PAMESH_C_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/c/*.c)
  add_executable(pamesh_c_tests ${PAMESH_C_TESTS})
  target_link_libraries(pamesh_c_tests PRIVATE pamesh m)
  target_compile_options(pamesh_c_tests PRIVATE -Wall -Wextra -Werror -pedantic)
  set_target_properties(pamesh_c_tests PROPERTIES BUILD_RPATH ${CMAKE_BINARY_DIR}/lib)
  add_test(NAME c_abi COMMAND pamesh_c_tests ${CMAKE_BINARY_DIR}/c_test_output)

  # One bad file per class (tests/bad_input), each with its status and message.
  add_executable(pamesh_bad_input tests/bad_input/check_bad_input.c)
  target_link_libraries(pamesh_bad_input PRIVATE pamesh)
  target_compile_options(pamesh_bad_input PRIVATE -Wall -Wextra -Werror -pedantic)
  set_target_properties(pamesh_bad_input PROPERTIES BUILD_RPATH ${CMAKE_BINARY_DIR}/lib)
  add_test(NAME bad_input COMMAND pamesh_bad_input ${CMAKE_CURRENT_SOURCE_DIR}/tests/bad_input
    ${CMAKE_BINARY_DIR}/bad_input_output)

  if(BUILD_SHARED_LIBS)
    add_test(NAME exported_symbols
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_symbols.sh $<TARGET_FILE:pamesh>)
    # The built ABI against tests/abi/libpamesh.abi (abidw/abidiff); skipped
    # (77) when abigail-tools is not installed.
    add_test(NAME abi COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/abi/check_abi.sh
      $<TARGET_FILE:pamesh> ${CMAKE_BINARY_DIR}/abi_test_output)
    set_tests_properties(abi PROPERTIES SKIP_RETURN_CODE 77)
  endif()
  # Installs this build into a temporary prefix, moves it, and builds and
  # runs a CMake and a pkg-config consumer and the installed CLI from there.
  if(PAMESH_BUILD_CLI)
    add_test(NAME install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/install/check_install.sh
      ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/install_test_output)
    set_tests_properties(install PROPERTIES TIMEOUT 300)
    # The same for a static libpamesh.a, configured and built from these
    # sources in install_static_test_output/static-build: the first run
    # compiles the whole library again (minutes), hence opt-in.
    option(PAMESH_TEST_STATIC_INSTALL "Also test a static build's moved install (slow on first run)" OFF)
    if(PAMESH_TEST_STATIC_INSTALL)
      add_test(NAME install_static COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/install/check_install.sh
        ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/install_static_test_output --static)
      set_tests_properties(install_static PROPERTIES TIMEOUT 1800)
    endif()
  endif()
  if(PAMESH_BUILD_CLI)
    add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_cli.sh
      $<TARGET_FILE:pamesh_cli> ${CMAKE_BINARY_DIR}/cli_test_output)
  endif()
endif()

# --- benchmarks --------------------------------------------------------------
if(PAMESH_BUILD_BENCH)
  file(GLOB PAMESH_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  foreach(_bench IN LISTS PAMESH_BENCHES)
    get_filename_component(_name ${_bench} NAME_WE)
    add_executable(${_name} ${_bench} $<TARGET_OBJECTS:pamesh_core>)
    target_link_libraries(${_name} PRIVATE pamesh_core ${OSD_CPU_LIBRARY})
    target_compile_options(${_name} PRIVATE ${PAMESH_WARNINGS})
    target_compile_definitions(${_name} PRIVATE PAMESH_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    set_target_properties(${_name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
  endforeach()
endif()

# --- Python module (SWIG over pam.h) ---------------------------------------
if(PAMESH_BUILD_PYTHON AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bindings/CMakeLists.txt)
  add_subdirectory(bindings)
endif()
