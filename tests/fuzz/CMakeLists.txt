# tests/fuzz — the sanitizer build of pamesh: the whole library, its C++ and
# C tests and CLI (the main project, pulled in below) compiled with clang and
# one sanitizer set, plus the libFuzzer harnesses and the multi-threaded test.
#
#   PAMESH_SANITIZE=address  ASan + UBSan (no recovery), coverage-instrumented
#                            for libFuzzer; builds the fuzzers
#   PAMESH_SANITIZE=thread   TSan; builds the thread test
#
# It is its own project (scripts/sanitize.sh configures it) so the normal
# build keeps its flags and never needs clang.
cmake_minimum_required(VERSION 3.22)
project(pamesh_sanitize LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)

set(PAMESH_SANITIZE "address" CACHE STRING "address (ASan+UBSan and the fuzzers) or thread (TSan)")
set_property(CACHE PAMESH_SANITIZE PROPERTY STRINGS address thread)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the sanitizer build needs clang (libFuzzer): configure with CMAKE_CXX_COMPILER=clang++")
endif()

if(PAMESH_SANITIZE STREQUAL "address")
  # vptr is left out: the C tests link with the C driver, which does not pull
  # in UBSan's C++ runtime that the vptr check needs.
  set(_san -fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=all
    -fsanitize=fuzzer-no-link)
elseif(PAMESH_SANITIZE STREQUAL "thread")
  set(_san -fsanitize=thread)
else()
  message(FATAL_ERROR "PAMESH_SANITIZE must be address or thread, not '${PAMESH_SANITIZE}'")
endif()
add_compile_options(${_san} -fno-omit-frame-pointer -g1)
add_link_options(${_san})
if(PAMESH_SANITIZE STREQUAL "thread")
  # The Swift toolchain's TSan runtime intercepts libdispatch and needs it
  # (and the blocks runtime) at link time: take them from that toolchain.
  include(CheckCSourceCompiles)
  set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=thread)
  check_c_source_compiles("int main(void) { return 0; }" PAMESH_TSAN_LINKS_ALONE)
  if(NOT PAMESH_TSAN_LINKS_ALONE)
    get_filename_component(_cc_dir ${CMAKE_C_COMPILER} DIRECTORY)
    find_library(PAMESH_DISPATCH_LIB dispatch HINTS ${_cc_dir}/../lib/swift/linux NO_DEFAULT_PATH)
    find_library(PAMESH_BLOCKS_LIB BlocksRuntime HINTS ${_cc_dir}/../lib/swift/linux NO_DEFAULT_PATH)
    if(NOT PAMESH_DISPATCH_LIB OR NOT PAMESH_BLOCKS_LIB)
      message(FATAL_ERROR "-fsanitize=thread does not link, and no libdispatch/BlocksRuntime next to ${CMAKE_C_COMPILER}")
    endif()
    get_filename_component(_dispatch_dir ${PAMESH_DISPATCH_LIB} DIRECTORY)
    add_link_options(${PAMESH_DISPATCH_LIB} ${PAMESH_BLOCKS_LIB} -Wl,-rpath,${_dispatch_dir})
  endif()
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
endif()

# The journal checks its accounting invariant after every operation here.
set(PAMESH_JOURNAL_CHECKS ON CACHE BOOL "" FORCE)
set(PAMESH_BUILD_PYTHON OFF CACHE BOOL "" FORCE)
set(PAMESH_BUILD_BENCH OFF CACHE BOOL "" FORCE)
get_filename_component(PAMESH_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
enable_testing()
add_subdirectory(${PAMESH_ROOT} pamesh)
# clang leaves the sanitizer runtime out of shared libraries (the executable
# that loads them provides it), so the library's --no-undefined cannot hold
# here; -z undefs comes after it on the link line and wins.
target_link_options(pamesh PRIVATE -Wl,-z,undefs)
# The normal build (GCC) holds the tests to -Werror; clang warns about more
# in test code (e.g. designated initializers that leave a field to its
# default), which must not stop the sanitizer runs.
target_compile_options(pamesh_cpp_tests PRIVATE -Wno-error)

if(PAMESH_SANITIZE STREQUAL "address")
  # One harness per reader, one from polygon arrays to a PAM and back, one
  # of random C ABI operation sequences. The readers link the core objects
  # (they call libpam directly); the others go through libpamesh, as a user.
  set(_fuzz_flags -fsanitize=fuzzer)
  foreach(_name fuzz_obj fuzz_ply fuzz_off)
    add_executable(${_name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_reader.cpp $<TARGET_OBJECTS:pamesh_core>)
    string(REPLACE "fuzz_" "" _format ${_name})
    target_compile_definitions(${_name} PRIVATE PAMESH_FUZZ_FORMAT="${_format}")
    target_link_libraries(${_name} PRIVATE pamesh_core ${OSD_CPU_LIBRARY})
    target_link_options(${_name} PRIVATE ${_fuzz_flags})
    target_compile_options(${_name} PRIVATE -Wall -Wextra -Werror)
  endforeach()
  foreach(_name fuzz_polygons fuzz_ops)
    add_executable(${_name} ${CMAKE_CURRENT_SOURCE_DIR}/${_name}.cpp)
    target_link_libraries(${_name} PRIVATE pamesh)
    target_link_options(${_name} PRIVATE ${_fuzz_flags})
    target_compile_options(${_name} PRIVATE -Wall -Wextra -Werror)
    set_target_properties(${_name} PROPERTIES BUILD_RPATH ${CMAKE_BINARY_DIR}/lib)
  endforeach()
  add_custom_target(fuzzers DEPENDS fuzz_obj fuzz_ply fuzz_off fuzz_polygons fuzz_ops)
endif()

# Several threads, each with its own meshes, doing real work at once (the
# ABI's promise: different handles are independent; error messages are per
# thread). Built in both modes; TSan is what makes it a race detector.
find_package(Threads REQUIRED)
add_executable(pamesh_thread_test ${PAMESH_ROOT}/tests/threads/thread_test.c)
target_link_libraries(pamesh_thread_test PRIVATE pamesh Threads::Threads m)
target_compile_options(pamesh_thread_test PRIVATE -Wall -Wextra -Werror -pedantic)
set_target_properties(pamesh_thread_test PROPERTIES BUILD_RPATH ${CMAKE_BINARY_DIR}/lib)
add_test(NAME threads COMMAND pamesh_thread_test)
