# pamesh.pc for the install and for the build tree (included by the top-level
# CMakeLists.txt after the pamesh target is defined).
#
# The installed pamesh.pc names no absolute path: its prefix is its own folder
# (pkg-config's ${pcfiledir}) followed by the way back up from
# <libdir>/pkgconfig, so a prefix that is moved, copied or unpacked elsewhere
# keeps working. Only an absolute CMAKE_INSTALL_LIBDIR or _INCLUDEDIR is
# written as given.

if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(PAMESH_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
  set(PAMESH_PC_LIBDIR "${CMAKE_INSTALL_LIBDIR}")
else()
  # e.g. lib/pkgconfig -> ../.., lib/x86_64-linux-gnu/pkgconfig -> ../../..
  file(RELATIVE_PATH _pamesh_pc_up "/pamesh-prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/pamesh-prefix")
  string(REGEX REPLACE "/$" "" _pamesh_pc_up "${_pamesh_pc_up}")
  set(PAMESH_PC_PREFIX "\${pcfiledir}/${_pamesh_pc_up}")
  set(PAMESH_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
endif()
if(IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(PAMESH_PC_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}")
else()
  set(PAMESH_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()

# A static libpamesh.a needs what libpamesh.so would have recorded itself
# (DT_NEEDED): the dependencies that are real libraries and the C++ runtime,
# since a C program is linked by the C driver. They go into Libs.private
# (`pkg-config --static --libs pamesh`); a shared build needs none.
if(BUILD_SHARED_LIBS)
  set(PAMESH_PC_LIBS_PRIVATE "")
  set(PAMESH_PC_CFLAGS "")
else()
  set(PAMESH_PC_LIBS_PRIVATE "\nLibs.private: -lOpenMeshCore -ltinygltf -losdCPU -lstdc++ -lm")
  set(PAMESH_PC_CFLAGS " -DPAM_STATIC")
endif()

configure_file(${PROJECT_SOURCE_DIR}/libpam/capi/pamesh.pc.in ${PROJECT_BINARY_DIR}/pamesh.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/pamesh.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The build tree's pamesh.pc (not installed), for SwiftPM (swift/test.sh) and
# local C builds: absolute paths into this build (no rpath: SwiftPM refuses it), and
# both <pam.h> and <pamesh/pam.h>.
set(PAMESH_BUILD_INCLUDEDIR ${PROJECT_SOURCE_DIR}/include)
set(PAMESH_BUILD_GENERATED_INCLUDEDIR ${PROJECT_BINARY_DIR}/include)
set(PAMESH_BUILD_LIBDIR ${PROJECT_BINARY_DIR}/lib)
configure_file(${PROJECT_SOURCE_DIR}/libpam/capi/pamesh-build.pc.in
  ${PROJECT_BINARY_DIR}/pkgconfig/pamesh.pc @ONLY)
