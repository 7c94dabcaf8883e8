// libpam/capi — the undo journal (pam.h "The undo journal").
#include "capi/boundary.h"

using namespace pam::capi;

namespace {

void require_no_group(const pam::Journal& j) {
  if (j.group_depth() > 0) raise(PAM_ERR_GROUP_STATE, "a journal group is open; end it first");
}

}  // namespace

extern "C" {

pam_status pam_journal_undo(pam_mesh* mesh) {
  return guarded("pam_journal_undo", [&]() -> pam_status {
    pam_mesh& m = PAM_NEED_MESH();
    require_no_group(m.journal);
    if (!m.journal.undo(m.mesh)) raise(PAM_ERR_NOTHING_TO_UNDO, "the journal has nothing to undo");
    return PAM_OK;
  });
}

pam_status pam_journal_redo(pam_mesh* mesh) {
  return guarded("pam_journal_redo", [&]() -> pam_status {
    pam_mesh& m = PAM_NEED_MESH();
    require_no_group(m.journal);
    if (!m.journal.redo(m.mesh)) raise(PAM_ERR_NOTHING_TO_REDO, "the journal has nothing to redo");
    return PAM_OK;
  });
}

pam_status pam_journal_begin_group(pam_mesh* mesh, const char* name) {
  return guarded("pam_journal_begin_group", [&]() -> pam_status {
    PAM_NEED_MESH().journal.begin_group(name ? name : "group");
    return PAM_OK;
  });
}

pam_status pam_journal_end_group(pam_mesh* mesh) {
  return guarded("pam_journal_end_group", [&]() -> pam_status {
    pam_mesh& m = PAM_NEED_MESH();
    if (m.journal.group_depth() == 0) raise(PAM_ERR_GROUP_STATE, "no journal group is open");
    if (m.open_edits > 0 && m.journal.group_depth() <= m.edit_group_depth)
      raise(PAM_ERR_GROUP_STATE, "the open group belongs to a branch edit; paste or cancel the edit");
    m.journal.end_group();
    return PAM_OK;
  });
}

pam_status pam_journal_get_info(pam_journal_info* out, const pam_mesh* mesh) {
  return guarded("pam_journal_get_info", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    const pam::Journal& j = PAM_NEED_MESH().journal;
    check_output(out, "out");
    write_output(out, pam_journal_info{0, j.undo_count(), j.redo_count(), j.bytes(), j.budget(),
                                       j.group_depth()});
    return PAM_OK;
  });
}

pam_status pam_journal_set_budget(pam_mesh* mesh, size_t bytes) {
  return guarded("pam_journal_set_budget", [&]() -> pam_status {
    pam_mesh& m = PAM_NEED_MESH();
    m.journal.set_budget(bytes);
    return PAM_OK;
  });
}

pam_status pam_journal_clear(pam_mesh* mesh) {
  return guarded("pam_journal_clear", [&]() -> pam_status {
    pam_mesh& m = PAM_NEED_MESH();
    require_no_group(m.journal);
    m.journal.clear();
    return PAM_OK;
  });
}

pam_status pam_journal_get_undo_name(char* out, size_t capacity, size_t* out_length,
                                     const pam_mesh* mesh) {
  return guarded("pam_journal_get_undo_name", [&]() -> pam_status {
    const pam::Journal& j = PAM_NEED_MESH().journal;
    PAM_REQUIRE(out_length, "out_length is NULL");
    const std::string* name = j.undo_name();
    if (!name) raise(PAM_ERR_NOTHING_TO_UNDO, "the journal has nothing to undo");
    *out_length = name->size();
    // capacity counts bytes including the terminating NUL
    check_buffers({{out, capacity, name->size() + 1, "name"}});
    if (out) std::memcpy(out, name->c_str(), name->size() + 1);
    return PAM_OK;
  });
}

}  // extern "C"
