/* Pulls the public C ABI into the CPAMesh module. The header is
 * <prefix>/include/pamesh/pam.h once installed (and the build tree's
 * pamesh.pc provides the same name), so it is included by that path. */
#ifndef CPAMESH_SHIM_H
#define CPAMESH_SHIM_H
#include <pamesh/pam.h>
#endif
