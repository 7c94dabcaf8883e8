# The Python package `pamesh`: the SWIG module pamesh.capi over pam.h and the
# pure-Python layer from python/src/pamesh.
#
# Build tree: <build>/python/pamesh/ holds the whole package (the copied
# pure-Python files, the generated capi.py and the extension
# _capi.<SOABI>.so, which finds libpamesh through its build rpath), so
#     PYTHONPATH=<build>/python python3 -m pytest tests/python
# tests a build without installing anything (ctest runs exactly that).
#
# Installing: under scikit-build-core (`pip install ./python`, SKBUILD set)
# the extension, capi.py and libpamesh.so.<major> go into the wheel's pamesh/
# folder, the extension finding the library through an $ORIGIN rpath;
# scikit-build-core copies the pure-Python files itself (wheel.packages), and
# only the `python` install component is installed. A plain `cmake --install`
# puts the whole package into PAMESH_PYTHON_INSTALL_DIR, the extension
# finding libpamesh in CMAKE_INSTALL_LIBDIR through a relative rpath.

find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(SWIG 4.0 REQUIRED COMPONENTS python)
include(UseSWIG)

set(PAMESH_PY_SOURCE_DIR ${PROJECT_SOURCE_DIR}/python/src/pamesh)
set(PAMESH_PY_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/pamesh)

# --- the extension module ----------------------------------------------------
set_property(SOURCE pam.i PROPERTY SWIG_MODULE_NAME capi)
# SWIG does not track what pam.i includes; rerun it when the header changes.
set_property(SOURCE pam.i PROPERTY DEPENDS ${PROJECT_SOURCE_DIR}/include/pam.h)
swig_add_library(pamesh_python
  TYPE MODULE
  LANGUAGE python
  OUTPUT_DIR ${PAMESH_PY_PACKAGE_DIR}
  OUTFILE_DIR ${CMAKE_CURRENT_BINARY_DIR}/swig
  SOURCES pam.i)
target_link_libraries(pamesh_python PRIVATE pamesh Python::Module)
set_target_properties(pamesh_python PROPERTIES
  # SWIG's include path comes from the target, i.e. the pamesh include folder.
  SWIG_USE_TARGET_INCLUDE_DIRECTORIES ON
  OUTPUT_NAME capi
  PREFIX "_"
  # Without an explicit suffix the module would build untagged (_capi.so).
  SUFFIX ".${Python_SOABI}${CMAKE_SHARED_MODULE_SUFFIX}"
  LIBRARY_OUTPUT_DIRECTORY ${PAMESH_PY_PACKAGE_DIR})
# The generated wrappers never use their `self` parameter; every other
# warning is an error as in the rest of the project.
target_compile_options(pamesh_python PRIVATE -Wall -Wextra -Werror -Wno-unused-parameter)

# --- the pure-Python files, copied next to the module ------------------------
# py.typed marks the package as typed (PEP 561).
file(GLOB PAMESH_PY_SOURCES CONFIGURE_DEPENDS ${PAMESH_PY_SOURCE_DIR}/*.py ${PAMESH_PY_SOURCE_DIR}/py.typed)
set(_pamesh_py_copies)
foreach(_source IN LISTS PAMESH_PY_SOURCES)
  get_filename_component(_name ${_source} NAME)
  add_custom_command(OUTPUT ${PAMESH_PY_PACKAGE_DIR}/${_name}
    COMMAND ${CMAKE_COMMAND} -E copy ${_source} ${PAMESH_PY_PACKAGE_DIR}/${_name}
    DEPENDS ${_source}
    COMMENT "Copying python/src/pamesh/${_name}"
    VERBATIM)
  list(APPEND _pamesh_py_copies ${PAMESH_PY_PACKAGE_DIR}/${_name})
endforeach()
add_custom_target(pamesh_python_files ALL DEPENDS ${_pamesh_py_copies})
add_dependencies(pamesh_python pamesh_python_files)

# --- install -------------------------------------------------------------------
if(SKBUILD)
  # Paths are relative to the wheel's platlib folder.
  set(_pamesh_py_dest pamesh)
  set_target_properties(pamesh_python PROPERTIES INSTALL_RPATH "$ORIGIN")
  # The library under its SONAME only, the name the extension asks the loader
  # for: a wheel cannot hold symlinks, so installing the target would ship
  # libpamesh.so.<version> and a second full copy named by its SONAME.
  install(FILES $<TARGET_FILE:pamesh>
    DESTINATION ${_pamesh_py_dest}
    RENAME $<TARGET_SONAME_FILE_NAME:pamesh>
    COMPONENT python)
else()
  set(PAMESH_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages"
    CACHE PATH "Where `cmake --install` puts the pamesh Python package (relative to the prefix)")
  set(_pamesh_py_dest ${PAMESH_PYTHON_INSTALL_DIR}/pamesh)
  if(IS_ABSOLUTE "${_pamesh_py_dest}")
    set(_pamesh_py_abs ${_pamesh_py_dest})
  else()
    set(_pamesh_py_abs ${CMAKE_INSTALL_PREFIX}/${_pamesh_py_dest})
  endif()
  file(RELATIVE_PATH _pamesh_py_to_lib ${_pamesh_py_abs} ${CMAKE_INSTALL_FULL_LIBDIR})
  set_target_properties(pamesh_python PROPERTIES INSTALL_RPATH "$ORIGIN/${_pamesh_py_to_lib}")
  install(FILES ${PAMESH_PY_SOURCES} DESTINATION ${_pamesh_py_dest} COMPONENT python)
endif()
install(TARGETS pamesh_python LIBRARY DESTINATION ${_pamesh_py_dest} COMPONENT python)
install(FILES ${PAMESH_PY_PACKAGE_DIR}/capi.py DESTINATION ${_pamesh_py_dest} COMPONENT python)

# --- tests -----------------------------------------------------------------------
if(PAMESH_BUILD_TESTS)
  add_test(NAME python
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(python PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
endif()
