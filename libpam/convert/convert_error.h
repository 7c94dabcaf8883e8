// libpam/convert — the conversion's error type now lives with the other
// exception types in mesh/errors.h; this header stays for its includers.
#pragma once

#include "mesh/errors.h"
