# SPDX-License-Identifier: MIT
# Type stubs of the package vac (tests/test_api.py checks they name what the module has).
import enum
import os
from typing import Iterator, Optional, Sequence, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str
library_version: str
format_version: tuple[int, int]

_Path = Union[str, os.PathLike[str]]
_Bytes = Union[bytes, bytearray, memoryview]
_ColorLike = Union["Color", tuple[float, float, float], tuple[float, float, float, float]]
_Samples = Union[npt.ArrayLike, Sequence[tuple[float, float, float]]]
_Array = npt.NDArray[np.float64]

class Severity(enum.IntEnum):
    FATAL = 0
    ERROR = 1
    WARNING = 2
    INFO = 3

class WindingRule(enum.IntEnum):
    EVEN_ODD = 0
    NON_ZERO = 1
    POSITIVE = 2
    NEGATIVE = 3

class Orientation(enum.IntEnum):
    NONE = 0
    FORWARD = 1
    BACKWARD = 2

class PlayMode(enum.IntEnum):
    NORMAL = 0
    LOOP = 1
    BOUNCE = 2

class Color:
    r: float
    g: float
    b: float
    a: float
    @overload
    def __init__(self, r: float = 0.0, g: float = 0.0, b: float = 0.0, a: float = 1.0) -> None: ...
    @overload
    def __init__(self, rgba: tuple[float, ...]) -> None: ...
    def __iter__(self) -> Iterator[float]: ...

class Halfedge:
    edge: int
    forward: bool
    def __init__(self, edge: int, forward: bool = True) -> None: ...

class Path:
    halfedges: list[Halfedge]
    vertex: int
    is_vertex: bool
    def __init__(self, halfedges: Sequence[Halfedge] = ..., vertex: int = 0) -> None: ...

class Cycle:
    halfedges: list[Halfedge]
    vertex: int
    s0: float
    is_vertex: bool
    def __init__(self, halfedges: Sequence[Halfedge] = ..., vertex: int = 0, s0: float = 0.0) -> None: ...

class AnimatedCycleNode:
    label: int
    cell: int
    orientation: Orientation
    previous: Optional[int]
    next: Optional[int]
    before: Optional[int]
    after: Optional[int]
    def __init__(self, label: int, cell: int, orientation: Orientation = ..., previous: Optional[int] = None,
                 next: Optional[int] = None, before: Optional[int] = None, after: Optional[int] = None) -> None: ...

class AnimatedCycle:
    nodes: list[AnimatedCycleNode]
    def __init__(self, nodes: Sequence[AnimatedCycleNode] = ...) -> None: ...
    def __len__(self) -> int: ...

class Playback:
    start: float
    end: float
    fps: float
    mode: PlayMode
    subframes: bool
    def __init__(self, start: float = 0.0, end: float = 0.0, fps: float = 24.0, mode: PlayMode = ...,
                 subframes: bool = False) -> None: ...

class Canvas:
    x: float
    y: float
    width: float
    height: float
    def __init__(self, x: float = 0.0, y: float = 0.0, width: float = 0.0, height: float = 0.0) -> None: ...

class Diagnostic:
    code: str
    severity: Severity
    clause: str
    message: str
    line: Optional[int]
    column: Optional[int]
    offset: Optional[int]
    path: str
    layer: Optional[int]
    cells: list[int]
    time: Optional[float]
    count: int

class CodeInfo:
    name: str
    severity: Severity
    clause: str
    summary: str

def codes() -> list[CodeInfo]: ...
def detect_format(head: bytes) -> Optional[str]: ...

class Report:
    """A sequence of Diagnostic with the verdict (vac.validate())."""
    valid: bool
    errors: int
    warnings: int
    truncated: bool
    dropped: int
    diagnostics: list[Diagnostic]
    codes: set[str]
    def __len__(self) -> int: ...
    def __getitem__(self, i: int) -> Diagnostic: ...
    def __iter__(self) -> Iterator[Diagnostic]: ...
    def json(self, file: str = "") -> str: ...

class Cell:
    id: int
    type: str
    is_key: bool
    layer: Layer
    color: Color
    extras: dict[str, list]
    time_span: Optional[tuple[float, float]]
    boundary: list[Cell]
    star: list[Cell]
    def alive_at(self, t: float) -> bool: ...

class KeyVertex(Cell):
    time: float
    position: tuple[float, float]

class KeyEdge(Cell):
    time: float
    closed: bool
    start: Optional[int]
    end: Optional[int]
    samples: _Array
    def curve_at(self, t: float) -> Optional[_Array]: ...

class KeyFace(Cell):
    time: float
    cycles: list[Cycle]
    winding: WindingRule
    def cycles_at(self, t: float) -> Optional[list[_Array]]: ...

class InbetweenVertex(Cell):
    before: int
    after: int
    def position_at(self, t: float) -> Optional[tuple[float, float]]: ...

class InbetweenEdge(Cell):
    closed: bool
    before_path: Path
    after_path: Path
    start: list[int]
    end: list[int]
    before_cycle: Cycle
    after_cycle: Cycle
    def curve_at(self, t: float) -> Optional[_Array]: ...

class InbetweenFace(Cell):
    before_faces: list[int]
    after_faces: list[int]
    cycles: list[AnimatedCycle]
    winding: WindingRule
    def cycles_at(self, t: float) -> Optional[list[_Array]]: ...

class CellList(Sequence[Cell]):
    def __len__(self) -> int: ...
    def __getitem__(self, i: int) -> Cell: ...  # type: ignore[override]
    def __iter__(self) -> Iterator[Cell]: ...

class Layer:
    index: int
    document: Document
    name: str
    visible: bool
    cells: CellList
    key_vertices: CellList
    key_edges: CellList
    key_faces: CellList
    inbetween_vertices: CellList
    inbetween_edges: CellList
    inbetween_faces: CellList
    key_times: list[float]
    extras: dict[str, list]
    def __len__(self) -> int: ...
    def __iter__(self) -> Iterator[Cell]: ...
    def __getitem__(self, id: int) -> Cell: ...
    def __contains__(self, id: int) -> bool: ...
    def get(self, id: int) -> Optional[Cell]: ...
    def cells_at(self, t: float) -> list[Cell]: ...
    def move_to_front(self, id: int) -> None: ...
    def move_to_back(self, id: int) -> None: ...
    def move_above(self, id: int, below: int) -> None: ...

class LayerList(Sequence[Layer]):
    def __len__(self) -> int: ...
    def __getitem__(self, i: int) -> Layer: ...  # type: ignore[override]

class CellRef:
    kind: str
    index: int

class SliceSkip:
    layer: int
    cell: int
    error: str

class Drawable:
    kind: str
    layer: int
    cell: int
    type: str
    color: Color
    closed: bool
    centre_line: _Array
    outline: list[_Array]
    caps: list[tuple[float, float, float]]
    rings: list[_Array]
    winding: WindingRule

class Frame:
    time: float
    skipped: list[SliceSkip]
    complete: bool
    def __len__(self) -> int: ...
    def __getitem__(self, i: int) -> Drawable: ...
    def __iter__(self) -> Iterator[Drawable]: ...

class Document:
    layers: LayerList
    cell_count: int
    version: tuple[int, int]
    format: Optional[str]
    read_diagnostics: list[Diagnostic]
    playback: Optional[Playback]
    canvas: Optional[Canvas]
    meta: dict[str, str]
    key_times: list[float]
    def __init__(self) -> None: ...
    def __len__(self) -> int: ...
    def __iter__(self) -> Iterator[Layer]: ...
    def add_layer(self, name: str = "", visible: bool = True) -> Layer: ...
    def slice(self, t: float) -> Slice: ...
    def frame(self, t: float, *, ds: float = 2.0, cap_segments: int = 8,
              visible_layers_only: bool = True) -> Frame: ...
    def playback_times(self) -> list[float]: ...
    def svg(self, t: float) -> str: ...

class Slice(Document):
    time: float
    skipped: list[SliceSkip]
    complete: bool
    def source(self, layer: int, position: int) -> CellRef: ...
    def text(self) -> str: ...
    def json(self) -> str: ...
    def svg(self, background: bool = True, decimals: int = 3) -> str: ...  # type: ignore[override]

class LayerBuilder:
    layer: Layer
    next_id: int
    def __init__(self, layer: Layer) -> None: ...
    def key_vertex(self, time: float, position: tuple[float, float], color: _ColorLike = ...) -> int: ...
    def key_open_edge(self, time: float, start: int, end: int, samples: _Samples, color: _ColorLike = ...) -> int: ...
    def key_closed_edge(self, time: float, samples: _Samples, color: _ColorLike = ...) -> int: ...
    def key_face(self, time: float, cycles: Sequence[Cycle], color: _ColorLike = ...,
                 winding: WindingRule = ...) -> int: ...
    def inbetween_vertex(self, before: int, after: int, color: _ColorLike = ...) -> int: ...
    def inbetween_open_edge(self, before: Path, after: Path, start: Sequence[int], end: Sequence[int],
                            color: _ColorLike = ...) -> int: ...
    def inbetween_closed_edge(self, before: Cycle, after: Cycle, color: _ColorLike = ...) -> int: ...
    def inbetween_face(self, before_faces: Sequence[int], after_faces: Sequence[int],
                       cycles: Sequence[AnimatedCycle], color: _ColorLike = ..., winding: WindingRule = ...) -> int: ...

def time_chain_cycle(cells: Sequence[tuple[int, Orientation]]) -> AnimatedCycle: ...
def ring_cycle(cells: Sequence[tuple[int, Orientation]]) -> AnimatedCycle: ...

class KeyStroke:
    id: str
    points: _Array
    closed: bool
    color: Color
    from_: list[str]
    def __init__(self, id: str, points: _Samples, closed: bool = False, color: _ColorLike = ...,
                 from_: Sequence[str] = ...) -> None: ...

class KeyRegion:
    id: str
    boundary: list[str]
    color: Color
    winding: WindingRule
    from_: list[str]
    def __init__(self, id: str, boundary: Sequence[str], color: _ColorLike = ..., winding: WindingRule = ...,
                 from_: Sequence[str] = ...) -> None: ...

class KeyDrawing:
    time: float
    strokes: list[KeyStroke]
    regions: list[KeyRegion]
    order: list[str]
    def __init__(self, time: float, strokes: Sequence[KeyStroke] = ..., regions: Sequence[KeyRegion] = ...,
                 order: Sequence[str] = ...) -> None: ...

class AnimationProblem:
    key: int
    time: float
    id: str
    message: str

class Animation:
    document: Document
    key_cells: list[dict[str, int]]
    layer: Layer
    def __init__(self, document: Document, key_cells: list[dict[str, int]]) -> None: ...

class VacError(Exception):
    diagnostics: list[Diagnostic]

class ReadError(VacError):
    status: str
    filename: Optional[str]

class WriteError(VacError):
    status: str
    filename: Optional[str]

class AnimationError(VacError, ValueError):
    errors: list[AnimationProblem]

def read(source: Union[_Path, _Bytes], *, keep_extras: bool = True,
         limits: Optional[dict[str, int]] = None) -> Document: ...
def validate(doc: Document, *, geometry: bool = True, evaluated: bool = True, tolerance: float = 1e-3,
             ignore: Sequence[str] = ..., severity: dict[str, Severity] = ..., max_issues: int = 0) -> Report: ...
def write(doc: Document, path: _Path, encoding: Optional[str] = None, *, compress: bool = False, level: int = -1,
          lossy: bool = False) -> list[str]: ...
def to_bytes(doc: Document, encoding: str = "xml", *, compress: bool = False, level: int = -1,
             lossy: bool = False) -> bytes: ...
def convert(source: _Path, destination: _Path, encoding: Optional[str] = None, *, check: bool = True,
            force: bool = False, compress: bool = False, level: int = -1, lossy: bool = False) -> list[str]: ...
def encoding_for(path: _Path) -> str: ...
def build_animation(keys: Sequence[KeyDrawing], *, validate: bool = True, name: str = "") -> Animation: ...
