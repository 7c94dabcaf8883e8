"""Ownership of library handles (pam_mesh*, pam_rig*) by Python objects.

This module imports nothing of pamesh but the C mirror, so every class
that owns a handle (_mesh.Mesh, _rig.Rig) derives from it without the
modules importing each other in a circle.
"""

from __future__ import annotations

from . import capi as _c


class _OwnedHandle:
    """Ownership of one library handle: `close()` (or leaving a `with` block,
    or garbage collection) frees it with the class's `_destroy` function;
    later use raises ValueError naming the class.

    A subclass declares `_handle` in its __slots__, sets it in its
    constructor (None until the library has returned a handle) and names its
    capi destroy function in `_destroy`."""

    __slots__ = ()
    _destroy = ""  # name of the capi function that frees the handle

    @property
    def _h(self):
        handle = self._handle
        if handle is None:
            raise ValueError(f"operation on a closed pamesh.{type(self).__name__}")
        return handle

    @property
    def closed(self) -> bool:
        return self._handle is None

    def close(self) -> None:
        """Free the handle now. Further use raises ValueError; closing twice is harmless."""
        handle, self._handle = self._handle, None
        if handle is not None:
            getattr(_c, self._destroy)(handle)

    def __enter__(self):
        self._h
        return self

    def __exit__(self, *exc_info) -> None:
        self.close()

    def __del__(self) -> None:
        handle = getattr(self, "_handle", None)
        if handle is not None:
            self._handle = None
            destroy = getattr(_c, self._destroy, None)
            if destroy is not None:  # None during interpreter shutdown
                destroy(handle)


class _RigHandle(_OwnedHandle):
    """The base of pamesh.Rig. It lives here so that Mesh.export_gltf can
    recognise a rig without importing _rig, which imports _mesh."""

    __slots__ = ()
    _destroy = "pam_rig_destroy"
