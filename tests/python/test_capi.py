"""The SWIG mirror pamesh.capi: version, constants and buffer typemaps."""

import array

import numpy as np
import pytest

import pamesh
from pamesh import capi


def test_version():
    expected = f"{capi.PAM_VERSION_MAJOR}.{capi.PAM_VERSION_MINOR}.{capi.PAM_VERSION_PATCH}"
    assert pamesh.__version__ == capi.pam_version() == expected
    assert capi.pam_version_number() == capi.PAM_VERSION_NUMBER
    assert capi.PAM_VERSION_NUMBER == (
        capi.PAM_VERSION_MAJOR * 10000 + capi.PAM_VERSION_MINOR * 100 + capi.PAM_VERSION_PATCH
    )


def test_names_of_statuses_and_rules():
    assert capi.pam_status_name(capi.PAM_ERR_NOT_PAM) == "PAM_ERR_NOT_PAM"
    assert capi.pam_status_name(capi.PAM_OK) == "PAM_OK"
    for rule in pamesh.Rule:
        assert capi.pam_rule_name(rule) == f"PAM_RULE_{rule.name}"


@pytest.fixture
def handle():
    status, mesh = capi.pam_mesh_create_capsule(None)
    assert status == capi.PAM_OK and mesh is not None
    yield mesh
    capi.pam_mesh_destroy(mesh)


def test_query_then_fill(handle):
    status, count = capi.pam_mesh_get_positions(None, handle)
    assert (status, count) == (capi.PAM_OK, 34)
    out = np.full((count, 3), -7.0)
    status, count = capi.pam_mesh_get_positions(out, handle)
    assert (status, count) == (capi.PAM_OK, 34)
    assert not np.any(out == -7.0)
    # A flat buffer of the same size is as good as an (n, 3) one.
    flat = np.empty(3 * count)
    assert capi.pam_mesh_get_positions(flat, handle)[0] == capi.PAM_OK
    assert np.array_equal(flat.reshape(-1, 3), out)
    # array.array supports the buffer protocol too.
    poles = array.array("I", [0, 0])
    assert capi.pam_mesh_get_poles(poles, handle) == [capi.PAM_OK, 2]
    assert list(poles) == [0, 33]


def test_too_small_buffers_are_reported_and_untouched(handle):
    small = np.full((33, 3), 5.0)
    status, count = capi.pam_mesh_get_positions(small, handle)
    assert status == capi.PAM_ERR_BUFFER_TOO_SMALL and count == 34
    assert np.all(small == 5.0)
    assert capi.pam_last_error_message()
    # Two buffers sharing one capacity: the smaller one decides.
    status, edges = capi.pam_mesh_get_edges(None, None, handle)
    vertices = np.zeros((edges, 2), dtype=np.uint32)
    kinds = np.zeros(edges - 1, dtype=np.uint8)
    status, _ = capi.pam_mesh_get_edges(vertices, kinds, handle)
    assert status == capi.PAM_ERR_BUFFER_TOO_SMALL
    assert not vertices.any()
    name = bytearray(0)
    capi.pam_mesh_set_positions(handle, None, np.zeros((34, 3)))
    status, length = capi.pam_journal_get_undo_name(name, handle)
    assert status == capi.PAM_ERR_BUFFER_TOO_SMALL and length > 0


def test_buffers_of_the_wrong_type_are_refused(handle):
    with pytest.raises(TypeError, match="float64"):
        capi.pam_mesh_get_positions(np.empty((34, 3), dtype=np.float32), handle)
    with pytest.raises(TypeError, match="uint32"):
        capi.pam_mesh_get_poles(np.empty(2, dtype=np.int32), handle)
    with pytest.raises(TypeError, match="uint32"):
        capi.pam_mesh_get_poles(np.empty(2, dtype=np.uint64), handle)
    with pytest.raises(TypeError, match="int32"):
        capi.pam_mesh_get_edge_rib_loops(np.empty(100, dtype=np.uint32), handle)
    with pytest.raises(TypeError):
        capi.pam_mesh_get_positions(np.empty((34, 6))[:, ::2], handle)  # not contiguous
    with pytest.raises(TypeError, match="writable"):
        readonly = np.empty((34, 3))
        readonly.flags.writeable = False
        capi.pam_mesh_get_positions(readonly, handle)
    with pytest.raises(TypeError):
        capi.pam_mesh_get_positions(b"\0" * (34 * 24), handle)  # bytes are read-only
    with pytest.raises(TypeError):
        capi.pam_mesh_get_positions([0.0] * 102, handle)
    with pytest.raises(ValueError, match="multiple of 3"):
        capi.pam_mesh_get_positions(np.empty(100), handle)
    with pytest.raises(ValueError, match="multiple of 2"):
        capi.pam_skeleton_get_arcs(np.empty(5, dtype=np.uint32), handle)
    with pytest.raises(ValueError, match="ids but"):
        capi.pam_mesh_set_positions(handle, np.array([0, 1], dtype=np.uint32), np.zeros((3, 3)))
    with pytest.raises(ValueError, match="16"):
        capi.pam_mesh_transform(handle, np.eye(3).reshape(-1))
    with pytest.raises(TypeError):
        capi.pam_mesh_transform(handle, np.eye(4, dtype=np.float32).reshape(-1))
    with pytest.raises(TypeError):
        capi.pam_mesh_save(handle, 42)


def test_null_arguments_are_invalid_not_crashes(handle):
    assert capi.pam_mesh_get_positions(None, None)[0] == capi.PAM_ERR_INVALID_ARGUMENT
    assert capi.pam_mesh_save(handle, None) == capi.PAM_ERR_INVALID_ARGUMENT
    assert capi.pam_journal_undo(None) == capi.PAM_ERR_INVALID_ARGUMENT
    assert capi.pam_mesh_transform(handle, None) == capi.PAM_ERR_INVALID_ARGUMENT
    capi.pam_mesh_destroy(None)


def test_structs(handle):
    counts = capi.pam_counts()
    assert counts.struct_size == 0  # zero-initialised: the current size
    assert capi.pam_mesh_get_counts(counts, handle) == capi.PAM_OK
    assert (counts.vertices, counts.faces, counts.poles) == (34, 40, 2)
    violation = capi.pam_violation()
    capi.pam_violation_init(violation)
    assert violation.rule == capi.PAM_RULE_NONE
    assert violation.ids == (-1, -1)
    assert violation.message == ""
    with pytest.raises(AttributeError):
        violation.rule = capi.PAM_RULE_EMPTY
