// libpam/ops — replacing a mesh by a file's contents as one journaled step.
#pragma once

#include "journal/journal.h"
#include "mesh/label.h"
#include "mesh/mesh.h"

#include <string>

namespace pam {

// Read `path` (OBJ/PLY/OFF), label it and put it in place of `pam` as one
// snapshot step (ids renumbered). Throws as load_mesh (IoError, NotPamError,
// AmbiguousLabellingError, NonFiniteError); `pam` is then unchanged. Cost
// O(file size + n log n).
void load_step(Mesh& pam, Journal* journal, const std::string& path,
               const LabelOptions& options = {});

}  // namespace pam
