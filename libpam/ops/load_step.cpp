// libpam/ops — loading into an existing mesh as one step (load_step.h).
#include "ops/load_step.h"

#include "io/mesh_files.h"

namespace pam {

void load_step(Mesh& pam, Journal* journal, const std::string& path, const LabelOptions& options) {
  Mesh loaded = load_mesh(path, options);
  if (journal)
    journal->replace(pam, std::move(loaded), "load " + path);
  else
    pam = std::move(loaded);
}

}  // namespace pam
