# SPDX-License-Identifier: MIT
"""Read, validate, write, slice, draw and build Vector Animation Complexes (.vac).

    import vac
    doc = vac.read("anim.vac")            # XML, binary or VPaint .vec, detected from the content
    report = vac.validate(doc)            # a Report: report.valid, iterate its Diagnostics
    vac.write(doc, "anim.vacb")           # encoding from the suffix, or encoding="binary"
    frame = doc.frame(12.5)               # drawables at t; doc.slice(12.5) is the time slice

Failures to read or write raise ReadError / WriteError (OSError subclasses for file errors)
with the diagnostics attached; validation never raises for an invalid document.
"""
import os as _os

from . import _vac
from ._vac import (  # noqa: F401  (re-exported)
    AnimatedCycle,
    AnimatedCycleNode,
    AnimationProblem,
    Canvas,
    Cell,
    CellList,
    CellRef,
    CodeInfo,
    Color,
    Cycle,
    Diagnostic,
    Document,
    Drawable,
    Frame,
    Halfedge,
    InbetweenEdge,
    InbetweenFace,
    InbetweenVertex,
    KeyDrawing,
    KeyEdge,
    KeyFace,
    KeyRegion,
    KeyStroke,
    KeyVertex,
    Layer,
    LayerBuilder,
    LayerList,
    Orientation,
    Path,
    Playback,
    PlayMode,
    Report,
    Severity,
    Slice,
    SliceSkip,
    WindingRule,
    codes,
    detect_format,
    format_version,
    library_version,
    ring_cycle,
    time_chain_cycle,
    validate,
)

__version__ = library_version

__all__ = [
    "AnimatedCycle", "AnimatedCycleNode", "Animation", "AnimationError", "AnimationProblem", "Canvas",
    "Cell", "CellList", "CellRef", "CodeInfo", "Color", "Cycle", "Diagnostic", "Document", "Drawable",
    "Frame", "Halfedge", "InbetweenEdge", "InbetweenFace", "InbetweenVertex", "KeyDrawing", "KeyEdge",
    "KeyFace", "KeyRegion", "KeyStroke", "KeyVertex", "Layer", "LayerBuilder", "LayerList",
    "Orientation", "Path", "Playback", "PlayMode", "ReadError", "Report", "Severity", "Slice",
    "SliceSkip", "VacError", "WindingRule", "WriteError", "build_animation", "codes", "convert",
    "detect_format", "encoding_for", "format_version", "library_version", "read", "ring_cycle",
    "time_chain_cycle", "to_bytes", "validate", "write",
]


class VacError(Exception):
    """Base class of the errors of this package; `diagnostics` says what went wrong."""

    def __init__(self, message, diagnostics=()):
        super().__init__(message)
        self.diagnostics = list(diagnostics)


class ReadError(VacError):
    """The input could not be read into a document. `status` is 'io-error', 'syntax-error',
    'not-vac', 'unsupported-version' or 'limit-exceeded'; `diagnostics` holds the fatal one."""

    def __init__(self, message, status, diagnostics=(), filename=None):
        super().__init__(message, diagnostics)
        self.status = status
        self.filename = filename


class WriteError(VacError):
    """A document could not be written: `status` is 'unwritable', 'unsupported' or 'io-error';
    `diagnostics` name each cell and value (spec 7.11). Nothing was written."""

    def __init__(self, message, status, diagnostics=(), filename=None):
        super().__init__(message, diagnostics)
        self.status = status
        self.filename = filename


class _ReadOSError(ReadError, OSError):
    """A file that could not be opened or read (an OSError and a ReadError)."""


class _WriteOSError(WriteError, OSError):
    """A file that could not be written (an OSError and a WriteError)."""


class AnimationError(VacError, ValueError):
    """build_animation() input that cannot become a valid VAC; `errors` lists AnimationProblem."""

    def __init__(self, errors):
        super().__init__("\n".join(str(e) for e in errors) or "the animation could not be built")
        self.errors = list(errors)


def _message(diagnostics, fallback):
    return "; ".join(f"{d.code}: {d.message}" for d in diagnostics) or fallback


def read(source, *, keep_extras=True, limits=None):
    """Reads a document from a path (str or os.PathLike) or from bytes (bytes, bytearray,
    memoryview), in any encoding: XML, binary or VPaint .vec, detected from the content.

    Raises ReadError (an OSError too when the file cannot be opened) with the diagnostics
    when nothing could be read. A document that was read may still have errors: they are in
    doc.read_diagnostics and in vac.validate(doc). `limits` lowers or raises reader limits
    by their names (spec 8.1): {"cells": 1000, "bytes": 10**6, ...}. Releases the GIL.
    """
    limits = dict(limits or {})
    if isinstance(source, (bytes, bytearray, memoryview)):
        doc, status, diags = _vac._read_bytes(source, keep_extras, limits)
        filename = None
    elif isinstance(source, (str, _os.PathLike)):
        filename = _os.fspath(source)
        if isinstance(filename, bytes):
            filename = _os.fsdecode(filename)
        doc, status, diags = _vac._read_file(filename, keep_extras, limits)
    else:
        raise TypeError(f"read() needs a path or bytes, not {type(source).__name__}")
    if doc is None:
        what = filename if filename is not None else "the bytes"
        cls = _ReadOSError if status == "io-error" else ReadError
        raise cls(f"cannot read {what}: {_message(diags, status)}", status, diags, filename)
    return doc


_SUFFIXES = {".vac": "xml", ".vacb": "binary", ".vec": "vec"}


def encoding_for(path):
    """The encoding a file name asks for: .vacb binary, .vec VPaint, anything else XML."""
    return _SUFFIXES.get(_os.path.splitext(_os.fspath(path))[1].lower(), "xml")


def _check_written(result, filename):
    ok, status, diags, lost = result
    if not ok:
        what = filename if filename is not None else "the document"
        cls = _WriteOSError if status == "io-error" else WriteError
        raise cls(f"cannot write {what}: {_message(diags, status)}", status, diags, filename)
    return lost


def write(doc, path, encoding=None, *, compress=False, level=-1, lossy=False):
    """Writes `doc` to `path` atomically (a failure leaves `path` untouched).

    encoding: 'xml', 'binary' or 'vec'; None picks it from the suffix (encoding_for()).
    compress/level: zlib for binary; lossy: for .vec, approximate what it cannot hold instead of
    refusing. Returns the list of what a lossy .vec export lost (empty otherwise). Raises
    WriteError (an OSError too when the file cannot be written). Releases the GIL.
    """
    filename = _os.fspath(path)
    if encoding is None:
        encoding = encoding_for(filename)
    return _check_written(_vac._write(doc, filename, encoding, compress, level, lossy), filename)


def to_bytes(doc, encoding="xml", *, compress=False, level=-1, lossy=False):
    """The bytes of `doc` in an encoding (as write(), without a file). Raises WriteError."""
    result, data = _vac._encode(doc, encoding, compress, level, lossy)
    _check_written(result, None)
    return data


def convert(source, destination, encoding=None, *, check=True, force=False, compress=False, level=-1,
            lossy=False):
    """Reads `source` and writes it to `destination`, as vac-convert does.

    With check (default) the document is validated first and, unless force, a document with
    errors is refused: WriteError with status 'invalid' and the report's diagnostics. Returns
    what a lossy .vec export lost.
    """
    doc = read(source)
    if check:
        report = validate(doc)
        if not report.valid and not force:
            errors = [d for d in report if d.severity in (Severity.FATAL, Severity.ERROR)]
            raise WriteError(f"{_os.fspath(source)} has errors; nothing written: {_message(errors, '')}",
                             "invalid", errors, _os.fspath(destination))
    return write(doc, destination, encoding, compress=compress, level=level, lossy=lossy)


class Animation:
    """What build_animation() made: `document` (one layer) and `key_cells`, where
    key_cells[k][id] is the id of the key edge or key face that item `id` of key drawing k became."""

    __slots__ = ("document", "key_cells")

    def __init__(self, document, key_cells):
        self.document = document
        self.key_cells = key_cells

    @property
    def layer(self):
        return self.document.layers[0]

    def __repr__(self):
        return f"<vac.Animation {self.document!r}>"


def build_animation(keys, *, validate=True, name=""):
    """Builds a VAC from keyframed drawings (spec chapter 13): a list of KeyDrawing in strictly
    increasing time. Raises AnimationError listing every problem of the input. The result
    validates with zero errors (checked unless validate=False). Releases the GIL.
    """
    doc, key_cells, errors = _vac._build_animation(list(keys), validate, name)
    if doc is None:
        raise AnimationError(errors)
    return Animation(doc, key_cells)
