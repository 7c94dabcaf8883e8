"""Exceptions: one class per pam_status error code, all derived from Error.

Where a built-in exception means the same thing the class derives from it
too, so generic handlers work: PamIOError is an OSError, OutOfRangeError an
IndexError, OutOfMemoryError a MemoryError.
"""

from __future__ import annotations

import re
from typing import Dict, Optional, Type

from . import capi as _c
from ._types import Violation


class Error(Exception):
    """A failed pamesh call.

    Attributes:
        status: the pam_status code (a negative int).
        status_name: its C name, e.g. ``"PAM_ERR_OUT_OF_RANGE"``.
        message: the library's reason (pam_last_error_message), or the
            Python layer's when the input was rejected before reaching C.
        violation: the broken rule (a Violation) for InvalidMeshError and
            NotPamError when the library reported one, otherwise None.
    """

    status: int = _c.PAM_ERR_INTERNAL

    def __init__(self, message: str = "", violation: Optional[Violation] = None):
        super().__init__(message)
        self.message = message
        self.violation = violation

    @property
    def status_name(self) -> str:
        return _c.pam_status_name(self.status)

    def __str__(self) -> str:
        return self.message or self.status_name


class InvalidArgumentError(Error, ValueError):
    """A NULL handle or pointer, a bad enum value or a bad option."""

    status = _c.PAM_ERR_INVALID_ARGUMENT


class OutOfRangeError(Error, IndexError):
    """An element id or index that does not exist."""

    status = _c.PAM_ERR_OUT_OF_RANGE


class BufferTooSmallError(Error):
    """A buffer below the required count (the Python layer sizes its own)."""

    status = _c.PAM_ERR_BUFFER_TOO_SMALL


class InvalidMeshError(Error):
    """Not a closed manifold triangle/quad mesh; see ``violation``."""

    status = _c.PAM_ERR_INVALID_MESH


class NotPamError(Error):
    """A mesh that violates Definition 1; see ``violation``."""

    status = _c.PAM_ERR_NOT_PAM


class AmbiguousLabellingError(Error):
    """More than one rib/spine labelling exists: pass a seed edge."""

    status = _c.PAM_ERR_AMBIGUOUS_LABELLING


class NonFiniteError(Error, ValueError):
    """A NaN or infinite coordinate."""

    status = _c.PAM_ERR_NON_FINITE


class PamIOError(Error, OSError):
    """A missing, unreadable or unwritable file, or a bad file format."""

    status = _c.PAM_ERR_IO


class NothingToUndoError(Error):
    status = _c.PAM_ERR_NOTHING_TO_UNDO


class NothingToRedoError(Error):
    status = _c.PAM_ERR_NOTHING_TO_REDO


class GroupStateError(Error):
    """end_group without begin_group, or undo/redo/clear inside a group."""

    status = _c.PAM_ERR_GROUP_STATE


class CancelledError(Error):
    """A progress callback asked to stop; nothing changed."""

    status = _c.PAM_ERR_CANCELLED


class OutOfMemoryError(Error, MemoryError):
    status = _c.PAM_ERR_OUT_OF_MEMORY


class ConversionFailedError(Error):
    """The scalar field cannot be sliced into a PAM (a degenerate critical
    point no level separates); the message says where. Perturb the field or
    choose other constraints."""

    status = _c.PAM_ERR_CONVERSION_FAILED


class InternalError(Error):
    """A bug in pamesh: please report it."""

    status = _c.PAM_ERR_INTERNAL


_BY_STATUS: Dict[int, Type[Error]] = {
    cls.status: cls
    for cls in (
        InvalidArgumentError,
        OutOfRangeError,
        BufferTooSmallError,
        InvalidMeshError,
        NotPamError,
        AmbiguousLabellingError,
        NonFiniteError,
        PamIOError,
        NothingToUndoError,
        NothingToRedoError,
        GroupStateError,
        CancelledError,
        OutOfMemoryError,
        ConversionFailedError,
        InternalError,
    )
}


def error_class(status: int) -> Type[Error]:
    """The exception class for a pam_status error code (Error if unknown)."""
    return _BY_STATUS.get(int(status), Error)


# The library's messages start with the C entry point ("pam_mesh_refine_region:
# face 9 out of range"); a Python user called a method, which the traceback
# names, so the prefix is dropped.
_C_PREFIX = re.compile(r"^pam_[a-z0-9_]+: ")


def _python_message(message: str) -> str:
    """A library message without its leading C function name."""
    return _C_PREFIX.sub("", message, count=1)


def _from_status(status: int, violation: Optional[Violation] = None) -> Error:
    """The exception for a failed call, with the library's message (without
    the C function name it starts with)."""
    cls = error_class(status)
    error = cls(_python_message(_c.pam_last_error_message()), violation)
    if cls is Error:
        # A code newer than this module: keep the number.
        error.status = int(status)
    return error


def _check(status: int, violation: Optional[Violation] = None) -> None:
    """Raise the exception matching a failed status (nothing for PAM_OK)."""
    if status != _c.PAM_OK:
        raise _from_status(status, violation)
