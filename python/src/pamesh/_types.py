"""Enumerations and plain records mirroring the enums and structs of pam.h.

The enum values are read from the compiled module, so they always match
the header the extension was built against.
"""

from __future__ import annotations

import dataclasses
import enum
from typing import NamedTuple, Tuple, Union

import numpy as np

from . import capi as _c


class Status(enum.IntEnum):
    """pam_status: 0 for success, stable negative codes for errors."""

    OK = _c.PAM_OK
    INVALID_ARGUMENT = _c.PAM_ERR_INVALID_ARGUMENT
    OUT_OF_RANGE = _c.PAM_ERR_OUT_OF_RANGE
    BUFFER_TOO_SMALL = _c.PAM_ERR_BUFFER_TOO_SMALL
    INVALID_MESH = _c.PAM_ERR_INVALID_MESH
    NOT_PAM = _c.PAM_ERR_NOT_PAM
    AMBIGUOUS_LABELLING = _c.PAM_ERR_AMBIGUOUS_LABELLING
    NON_FINITE = _c.PAM_ERR_NON_FINITE
    IO = _c.PAM_ERR_IO
    NOTHING_TO_UNDO = _c.PAM_ERR_NOTHING_TO_UNDO
    NOTHING_TO_REDO = _c.PAM_ERR_NOTHING_TO_REDO
    GROUP_STATE = _c.PAM_ERR_GROUP_STATE
    CANCELLED = _c.PAM_ERR_CANCELLED
    OUT_OF_MEMORY = _c.PAM_ERR_OUT_OF_MEMORY
    CONVERSION_FAILED = _c.PAM_ERR_CONVERSION_FAILED
    INTERNAL = _c.PAM_ERR_INTERNAL


class EdgeKind(enum.IntEnum):
    """Rib edges bound regions; spine edges run in the generator direction."""

    RIB = _c.PAM_EDGE_RIB
    SPINE = _c.PAM_EDGE_SPINE


class RegionKind(enum.IntEnum):
    """A polar region is a triangle fan, an annular region a ring of quads."""

    POLAR = _c.PAM_REGION_POLAR
    ANNULAR = _c.PAM_REGION_ANNULAR


class NodeKind(enum.IntEnum):
    """Skeleton nodes: poles, simple rib loops, junctions (complex loops)."""

    POLE = _c.PAM_NODE_POLE
    LOOP = _c.PAM_NODE_LOOP
    JUNCTION = _c.PAM_NODE_JUNCTION


class Rule(enum.IntEnum):
    """The rules of Definition 1 and their consequences, as validate names them."""

    NONE = _c.PAM_RULE_NONE
    FACE_DEGREE = _c.PAM_RULE_FACE_DEGREE
    DEGENERATE_FACE = _c.PAM_RULE_DEGENERATE_FACE
    OPEN_BOUNDARY = _c.PAM_RULE_OPEN_BOUNDARY
    NON_MANIFOLD_EDGE = _c.PAM_RULE_NON_MANIFOLD_EDGE
    NON_MANIFOLD_VERTEX = _c.PAM_RULE_NON_MANIFOLD_VERTEX
    QUAD_NOT_IN_RING = _c.PAM_RULE_QUAD_NOT_IN_RING
    TRIANGLE_NOT_IN_FAN = _c.PAM_RULE_TRIANGLE_NOT_IN_FAN
    QUAD_TRIANGLE_SPINE = _c.PAM_RULE_QUAD_TRIANGLE_SPINE
    RIB_AT_POLE = _c.PAM_RULE_RIB_AT_POLE
    NOT_ALTERNATING = _c.PAM_RULE_NOT_ALTERNATING
    NON_FINITE_POSITION = _c.PAM_RULE_NON_FINITE_POSITION
    ISOLATED_VERTEX = _c.PAM_RULE_ISOLATED_VERTEX
    EMPTY = _c.PAM_RULE_EMPTY


class Element(enum.IntEnum):
    """Which kind of element a violation's ids name."""

    NONE = _c.PAM_ELEMENT_NONE
    VERTEX = _c.PAM_ELEMENT_VERTEX
    EDGE = _c.PAM_ELEMENT_EDGE
    FACE = _c.PAM_ELEMENT_FACE


class FieldKind(enum.IntEnum):
    """pam_field_kind: the scalar field that drives a conversion (§4). The
    Python functions also take the strings "auto", "harmonic", "axis" and
    "given" for these."""

    AUTOMATIC = _c.PAM_FIELD_AUTOMATIC
    HARMONIC = _c.PAM_FIELD_HARMONIC
    COORDINATE = _c.PAM_FIELD_COORDINATE
    GIVEN = _c.PAM_FIELD_GIVEN


class ConvertStage(enum.IntEnum):
    """pam_convert_stage: the stages a conversion reports progress for, in
    order. A progress callback receives the lower-case name ("field",
    "embed", "front", "dual", "validate", "report"); embed, front and dual
    repeat for each part and each refit round."""

    FIELD = _c.PAM_CONVERT_FIELD
    EMBED = _c.PAM_CONVERT_EMBED
    FRONT = _c.PAM_CONVERT_FRONT
    DUAL = _c.PAM_CONVERT_DUAL
    VALIDATE = _c.PAM_CONVERT_VALIDATE
    REPORT = _c.PAM_CONVERT_REPORT


def _enum_or_int(enum_type, value: int):
    """A known value as its enum member; a value from a newer library as int."""
    try:
        return enum_type(value)
    except ValueError:
        return int(value)


@dataclasses.dataclass(frozen=True)
class Violation:
    """The first rule a mesh breaks (pam_violation).

    ``ids`` holds one or two element ids of kind ``element`` (the second is
    -1 when one suffices); for meshes built from arrays they are input
    vertex/face indices.
    """

    rule: Union[Rule, int]
    element: Union[Element, int]
    ids: Tuple[int, int]
    message: str

    @property
    def rule_name(self) -> str:
        """The C constant name of the rule, e.g. ``"PAM_RULE_QUAD_NOT_IN_RING"``."""
        return _c.pam_rule_name(int(self.rule))

    def __str__(self) -> str:
        return f"{self.rule_name}: {self.message}"

    @classmethod
    def _from_c(cls, record) -> "Violation":
        return cls(
            rule=_enum_or_int(Rule, record.rule),
            element=_enum_or_int(Element, record.element),
            ids=tuple(int(i) for i in record.ids),
            message=record.message,
        )


@dataclasses.dataclass(frozen=True)
class Counts:
    """Element counts of a mesh and its derived structure (pam_counts)."""

    vertices: int
    edges: int
    faces: int
    triangles: int
    quads: int
    rib_edges: int
    spine_edges: int
    poles: int
    regions: int
    polar_regions: int
    annular_regions: int
    coregions: int
    rib_loops: int
    skeleton_nodes: int
    skeleton_arcs: int

    @classmethod
    def _from_c(cls, record) -> "Counts":
        return cls(**{f.name: int(getattr(record, f.name)) for f in dataclasses.fields(cls)})


@dataclasses.dataclass(frozen=True)
class JournalInfo:
    """The state of a mesh's undo journal (pam_journal_info)."""

    undo_steps: int
    redo_steps: int
    bytes: int
    budget_bytes: int
    group_depth: int

    @classmethod
    def _from_c(cls, record) -> "JournalInfo":
        return cls(**{f.name: int(getattr(record, f.name)) for f in dataclasses.fields(cls)})


class Branch(NamedTuple):
    """The branch on one side of a rib loop (Mesh.branch_on_side): the
    skeleton nodes, faces and vertices reached from one side without
    crossing the loop, each an ascending uint32 array; the loop itself is
    in none of them."""

    nodes: np.ndarray
    faces: np.ndarray
    vertices: np.ndarray
