"""Exceptions: classes per status, the library's messages, no half edits."""

import numpy as np
import pytest

import pamesh
from pamesh import Status


ERROR_CLASSES = {
    Status.INVALID_ARGUMENT: pamesh.InvalidArgumentError,
    Status.OUT_OF_RANGE: pamesh.OutOfRangeError,
    Status.BUFFER_TOO_SMALL: pamesh.BufferTooSmallError,
    Status.INVALID_MESH: pamesh.InvalidMeshError,
    Status.NOT_PAM: pamesh.NotPamError,
    Status.AMBIGUOUS_LABELLING: pamesh.AmbiguousLabellingError,
    Status.NON_FINITE: pamesh.NonFiniteError,
    Status.IO: pamesh.PamIOError,
    Status.NOTHING_TO_UNDO: pamesh.NothingToUndoError,
    Status.NOTHING_TO_REDO: pamesh.NothingToRedoError,
    Status.GROUP_STATE: pamesh.GroupStateError,
    Status.CANCELLED: pamesh.CancelledError,
    Status.OUT_OF_MEMORY: pamesh.OutOfMemoryError,
    Status.CONVERSION_FAILED: pamesh.ConversionFailedError,
    Status.INTERNAL: pamesh.InternalError,
}


def test_every_status_has_its_class():
    assert set(ERROR_CLASSES) == set(Status) - {Status.OK}
    for status, cls in ERROR_CLASSES.items():
        assert pamesh.error_class(status) is cls
        assert issubclass(cls, pamesh.Error)
        assert cls.status == status
        assert cls("why").status_name == pamesh.capi.pam_status_name(status)
    # The numbers are part of the ABI.
    assert [int(s) for s in Status] == [0, -1, -2, -3, -4, -5, -6, -7, -8, -9, -10, -11, -12, -13, -14, -99]
    assert pamesh.error_class(-1234) is pamesh.Error
    # Built-in bases where they mean the same.
    assert issubclass(pamesh.PamIOError, OSError)
    assert issubclass(pamesh.OutOfRangeError, IndexError)
    assert issubclass(pamesh.OutOfMemoryError, MemoryError)
    assert issubclass(pamesh.InvalidArgumentError, ValueError)
    assert pamesh.OutOfMemory is pamesh.OutOfMemoryError


def test_nan_positions_raise_non_finite_and_change_nothing():
    with pamesh.capsule() as mesh:
        before = mesh.positions
        bad = before.copy()
        bad[3, 0] = np.nan
        with pytest.raises(pamesh.NonFiniteError) as info:
            mesh.positions = bad
        assert info.value.status == Status.NON_FINITE
        assert info.value.message and str(info.value) == info.value.message
        with pytest.raises(pamesh.NonFiniteError):
            mesh.set_positions([1, 2], [[0.0, 0.0, np.inf], [1.0, 1.0, 1.0]])
        assert np.array_equal(mesh.positions, before)
        assert mesh.journal_info.undo_steps == 0


def test_bad_ids_raise_out_of_range_and_change_nothing():
    with pamesh.capsule() as mesh:
        before = mesh.positions
        n = before.shape[0]
        with pytest.raises(pamesh.OutOfRangeError) as info:
            mesh.set_positions([0, n], [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]])
        assert info.value.status == Status.OUT_OF_RANGE
        assert info.value.message  # the library names the id
        with pytest.raises(pamesh.OutOfRangeError):
            mesh.set_positions([-1], [[1.0, 2.0, 3.0]])
        with pytest.raises(IndexError):
            mesh.edge_kind(mesh.counts.edges)
        with pytest.raises(pamesh.OutOfRangeError):
            mesh.find_edge(0, n + 5)
        # The two poles of a capsule are not adjacent.
        south, north = mesh.poles.tolist()
        with pytest.raises(pamesh.OutOfRangeError):
            mesh.find_edge(south, north)
        assert np.array_equal(mesh.positions, before)
        assert mesh.journal_info.undo_steps == 0


def test_undo_and_redo_on_an_empty_journal():
    with pamesh.capsule() as mesh:
        with pytest.raises(pamesh.NothingToUndoError) as info:
            mesh.undo()
        assert info.value.status == Status.NOTHING_TO_UNDO and info.value.message
        with pytest.raises(pamesh.NothingToRedoError) as info:
            mesh.redo()
        assert info.value.status == Status.NOTHING_TO_REDO and info.value.message


def test_group_state_errors():
    with pamesh.capsule() as mesh:
        with pytest.raises(pamesh.GroupStateError) as info:
            mesh.end_group()
        assert info.value.message
        mesh.set_positions([0], [[0.0, 0.0, -3.0]])
        mesh.begin_group("drag")
        with pytest.raises(pamesh.GroupStateError):
            mesh.undo()
        with pytest.raises(pamesh.GroupStateError):
            mesh.clear_journal()
        mesh.end_group()
        mesh.undo()
        with pytest.raises(TypeError):
            mesh.begin_group(17)
        with pytest.raises(ValueError):
            mesh.begin_group("a\0b")
        assert mesh.journal_info.group_depth == 0


def test_transform_errors():
    with pamesh.capsule() as mesh:
        before = mesh.positions
        projective = np.eye(4)
        projective[3, 0] = 1.0
        with pytest.raises(pamesh.InvalidArgumentError):
            mesh.transform(projective)
        with pytest.raises(pamesh.InvalidArgumentError):
            mesh.transform(np.diag([1.0, 0.0, 1.0, 1.0]))  # singular
        infinite = np.eye(4)
        infinite[0, 3] = np.inf
        with pytest.raises(pamesh.NonFiniteError):
            mesh.transform(infinite)
        with pytest.raises(ValueError):
            mesh.transform(np.eye(3))
        with pytest.raises(TypeError):
            mesh.transform([["a"] * 4] * 4)
        assert np.array_equal(mesh.positions, before)
        assert mesh.journal_info.undo_steps == 0


def test_files_that_do_not_exist(tmp_path):
    missing = tmp_path / "missing.obj"
    with pytest.raises(pamesh.PamIOError) as info:
        pamesh.load(missing)
    assert isinstance(info.value, OSError)
    assert info.value.status == Status.IO and info.value.message
    with pamesh.capsule() as mesh:
        before = mesh.positions
        with pytest.raises(pamesh.PamIOError):
            mesh.load_into(missing)
        assert np.array_equal(mesh.positions, before)
        assert mesh.journal_info.undo_steps == 0
        with pytest.raises(pamesh.PamIOError):
            mesh.save(tmp_path / "no" / "such" / "folder" / "x.obj")
        with pytest.raises(pamesh.PamIOError):
            mesh.save(tmp_path / "unknown.format")
        with pytest.raises(ValueError):
            mesh.save("bad\0name.obj")


def test_shape_and_type_errors_never_reach_c():
    with pamesh.capsule() as mesh:
        n = mesh.counts.vertices
        with pytest.raises(ValueError):
            mesh.positions = np.zeros((n, 2))
        with pytest.raises(ValueError):
            mesh.positions = np.zeros(3 * n)
        with pytest.raises(ValueError):
            mesh.set_positions([0, 1, 2], np.zeros((2, 3)))
        with pytest.raises(ValueError):
            mesh.set_positions(np.zeros((2, 2), dtype=np.int64), np.zeros((4, 3)))
        with pytest.raises(TypeError):
            mesh.set_positions([0.5], [[0.0, 0.0, 0.0]])
        with pytest.raises(TypeError):
            mesh.positions = [["x", "y", "z"]] * n
        with pytest.raises(ValueError):
            mesh.journal_budget = -1
        # Setting all positions needs all of them.
        with pytest.raises(pamesh.InvalidArgumentError):
            mesh.positions = np.zeros((n - 1, 3))
        assert mesh.journal_info.undo_steps == 0


def test_meshes_cannot_be_constructed_directly_and_close_cleanly():
    with pytest.raises(TypeError):
        pamesh.Mesh()
    mesh = pamesh.capsule()
    assert "34 vertices, 40 faces (16 triangles, 24 quads), 2 poles" in repr(mesh)
    mesh.close()
    mesh.close()  # closing twice is harmless
    assert mesh.closed and "closed" in repr(mesh)
    with pytest.raises(ValueError):
        mesh.positions
    with pytest.raises(ValueError):
        mesh.undo()
    with pytest.raises(ValueError):
        with mesh:
            pass
