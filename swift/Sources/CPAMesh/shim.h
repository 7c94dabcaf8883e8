/* Pulls the public C ABI into the CPAMesh module. pam.h is located on the
 * include path given by pkg-config's Cflags for `pamesh`. */
#ifndef CPAMESH_SHIM_H
#define CPAMESH_SHIM_H
#include <pam.h>
#endif
