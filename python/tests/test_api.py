# SPDX-License-Identifier: MIT
"""The Python API: walking a document, NumPy views and their lifetime, errors, bad input,
threads, building documents, drawables."""
import gc
import os
import random
import threading

import numpy as np
import pytest

import vac

HERE = os.path.dirname(os.path.abspath(__file__))
CONFORMANCE = os.path.join(HERE, "..", "..", "conformance")


def conf(name):
    return os.path.join(CONFORMANCE, name)


def test_walk_layers_cells_ids_times_references():
    doc = vac.read(conf("valid/inbetween-cells.vac"))
    assert doc.format == "xml" and doc.version == (1, 0)
    assert len(doc) == len(doc.layers) == 1 and list(doc)[0] == doc.layers[0]
    layer = doc.layers[0]
    assert len(layer) == doc.cell_count == 15
    ids = [c.id for c in layer]  # depth order
    assert sorted(ids) == list(range(1, 16))
    by_kind = {"key_vertices": vac.KeyVertex, "key_edges": vac.KeyEdge, "key_faces": vac.KeyFace,
               "inbetween_vertices": vac.InbetweenVertex, "inbetween_edges": vac.InbetweenEdge,
               "inbetween_faces": vac.InbetweenFace}
    total = 0
    for attr, cls in by_kind.items():
        cells = getattr(layer, attr)
        total += len(cells)
        assert all(type(c) is cls and isinstance(c, vac.Cell) for c in cells)
        if len(cells):
            assert cells[-1] == cells[len(cells) - 1]
    assert total == 15
    for c in layer:
        assert layer[c.id] == c and c.id in layer and layer.get(c.id) == c
        assert c.layer == layer
        first, last = c.time_span
        assert first <= last
        for b in c.boundary:
            assert c in b.star
    assert 999 not in layer and layer.get(999) is None
    with pytest.raises(KeyError):
        layer[999]
    edge = next(e for e in layer.key_edges if not e.closed)
    assert layer[edge.start].type == "key-vertex" and edge.type == "key-open-edge"
    assert {layer[edge.start], layer[edge.end]} <= set(edge.boundary)
    iv = layer.inbetween_vertices[0]
    assert layer[iv.before].time < layer[iv.after].time
    assert iv.alive_at(5.0) and not iv.alive_at(iv.time_span[1])
    assert len(layer.cells_at(5.0)) > 0 and all(c.alive_at(5.0) for c in layer.cells_at(5.0))
    assert doc.key_times == layer.key_times == [0.0, 10.0]
    x, y = iv.position_at(5.0)
    assert np.isfinite([x, y]).all()
    ie = layer.inbetween_edges[0]
    assert ie.curve_at(5.0).shape[1] == 3
    face = layer.inbetween_faces[0]
    assert all(r.shape[1] == 2 for r in face.cycles_at(5.0))
    assert isinstance(face.cycles[0], vac.AnimatedCycle) and len(face.cycles[0]) > 0


def test_reprs_name_what_they_show():
    doc = vac.read(conf("valid/key-cells.vac"))
    assert repr(doc).startswith("<vac.Document xml 1 layers")
    assert "key-vertex id=" in repr(doc.layers[0].key_vertices[0])
    d = vac.validate(vac.read(conf("invalid/DUPLICATE_ID/twice.vac")))[0]
    assert repr(d) == "<Diagnostic error DUPLICATE_ID at 5:5 cells=[1]>"
    assert str(d).startswith("5:5: error DUPLICATE_ID: ")
    assert (d.code, d.severity, d.clause, d.line, d.column, d.cells, d.time) == \
        ("DUPLICATE_ID", vac.Severity.ERROR, vac.codes()[0].clause if vac.codes()[0].name == "DUPLICATE_ID"
         else next(c.clause for c in vac.codes() if c.name == "DUPLICATE_ID"), 5, 5, [1], None)


def test_samples_are_views_that_outlive_the_document():
    data = open(conf("valid/key-cells.vac"), "rb").read()
    doc = vac.read(data)
    edge = doc.layers[0].key_edges[0]
    view = edge.samples
    assert view.dtype == np.float64 and view.ndim == 2 and view.shape[1] == 3
    assert not view.flags.writeable and not view.flags.owndata  # a view, no copy
    assert np.shares_memory(view, doc.layers[0].key_edges[0].samples)
    with pytest.raises(ValueError):
        view[0, 0] = 1.0
    expected = view.copy()
    del doc, edge
    gc.collect()
    vac.read(data)  # reuse freed memory, if it were freed
    assert np.array_equal(view, expected)
    # Appending cells and layers moves cells, never their samples: old views stay valid.
    doc = vac.read(data)
    view = doc.layers[0].key_edges[0].samples
    b = vac.LayerBuilder(doc.layers[0])
    for _ in range(200):
        b.key_vertex(0.0, (1.0, 2.0))
        doc.add_layer("more")
    assert np.array_equal(view, expected)


def test_frame_arrays_outlive_the_frame():
    doc = vac.read(conf("valid/inbetween-cells.vac"))
    frame = doc.frame(5.0)
    strokes = [d for d in frame if d.kind == "stroke"]
    faces = [d for d in frame if d.kind == "face"]
    assert strokes and faces and len(frame) == len(strokes) + len(faces)
    line = strokes[0].centre_line
    ring = faces[0].rings[0]
    assert line.shape[1] == 3 and ring.shape[1] == 2 and strokes[0].outline[0].shape[1] == 2
    keep = (line.copy(), ring.copy())
    del frame, strokes, faces, doc
    gc.collect()
    assert np.array_equal(line, keep[0]) and np.array_equal(ring, keep[1])


def test_read_errors_raise_with_diagnostics(tmp_path):
    with pytest.raises(vac.ReadError) as e:
        vac.read(tmp_path / "missing.vac")
    assert isinstance(e.value, OSError) and e.value.status == "io-error"
    assert [d.code for d in e.value.diagnostics] == ["IO_ERROR"]
    with pytest.raises(vac.ReadError) as e:
        vac.read(b"\x89PNG\r\n\x1a\n")
    assert not isinstance(e.value, OSError) and e.value.status == "not-vac"
    assert e.value.diagnostics[0].code == "NOT_VAC" and e.value.diagnostics[0].severity == vac.Severity.FATAL
    with pytest.raises(vac.ReadError) as e:
        vac.read(b"<vac version='1.0'><layer>", limits={"bytes": 5})
    assert e.value.status == "limit-exceeded"
    with pytest.raises(ValueError):
        vac.read(b"<vac/>", limits={"no-such-limit": 1})
    with pytest.raises(TypeError):
        vac.read(42)


def test_validation_returns_plain_results():
    doc = vac.read(conf("invalid/DUPLICATE_ID/twice.vac"))
    r = vac.validate(doc)
    assert not r.valid and r.errors == 1 and r.codes == {"DUPLICATE_ID"}
    assert vac.validate(doc, ignore=["DUPLICATE_ID"]).valid
    w = vac.validate(doc, severity={"DUPLICATE_ID": vac.Severity.WARNING})
    assert w.valid and w.warnings == 1 and w[0].severity == vac.Severity.WARNING
    with pytest.raises(ValueError):
        vac.validate(doc, ignore=["NO_SUCH_CODE"])
    assert vac.validate(vac.read(conf("valid/figure6.vac")), geometry=False).valid


def test_write_errors_and_encodings(tmp_path):
    doc = vac.read(conf("valid/inbetween-cells.vac"))
    with pytest.raises(vac.WriteError) as e:
        vac.write(doc, tmp_path / "no-such-folder" / "a.vac")
    assert isinstance(e.value, OSError) and e.value.status == "io-error"
    assert e.value.diagnostics[0].code == "IO_ERROR"
    with pytest.raises(ValueError):
        vac.to_bytes(doc, "png")
    with pytest.raises(ValueError):
        vac.to_bytes(doc, "xml", compress=True)
    assert vac.detect_format(vac.to_bytes(doc, "binary")[:8]) == "binary"
    assert vac.encoding_for("x.VACB") == "binary" and vac.encoding_for("x.vec") == "vec"
    bad = vac.Document()
    b = vac.LayerBuilder(bad.add_layer())
    b.key_vertex(float("nan"), (0, 0))
    with pytest.raises(vac.WriteError) as e:
        vac.to_bytes(bad)
    assert e.value.status == "unwritable" and e.value.diagnostics[0].code == "UNWRITABLE_VALUE"


def test_convert(tmp_path):
    out = tmp_path / "b.vacb"
    assert vac.convert(conf("valid/figure6.vac"), out) == []
    assert vac.read(out) == vac.read(conf("valid/figure6.vac"))
    with pytest.raises(vac.WriteError) as e:
        vac.convert(conf("invalid/DUPLICATE_ID/twice.vac"), tmp_path / "c.vac")
    assert e.value.status == "invalid" and not (tmp_path / "c.vac").exists()
    vac.convert(conf("invalid/DUPLICATE_ID/twice.vac"), tmp_path / "c.vac", force=True)
    assert (tmp_path / "c.vac").exists()


def _inputs():
    names = []
    for root, _, files in os.walk(CONFORMANCE):
        names += [os.path.join(root, f) for f in files if f.endswith((".vac", ".vacb", ".vec"))]
    return sorted(names)


def test_bad_input_never_crashes():
    """Truncated, bit-flipped and spliced copies of every conformance file: reading either
    raises ReadError or gives a document that validates, slices, draws and writes."""
    rng = random.Random(20)
    files = [open(p, "rb").read() for p in _inputs()]
    for k in range(600):
        data = bytearray(rng.choice(files))
        how = k % 3
        if how == 0 and data:
            del data[rng.randrange(len(data)):]
        elif how == 1 and data:
            for _ in range(rng.randint(1, 8)):
                data[rng.randrange(len(data))] = rng.randrange(256)
        else:
            other = rng.choice(files)
            data[rng.randrange(len(data) + 1):] = other[rng.randrange(len(other) + 1):]
        try:
            doc = vac.read(bytes(data), limits={"cells": 10000, "samples": 10000})
        except vac.ReadError as e:
            assert e.diagnostics and e.diagnostics[0].severity == vac.Severity.FATAL
            continue
        vac.validate(doc)
        for t in [*doc.key_times[:2], 0.5]:
            doc.slice(t)
            doc.frame(t)
        for c in (c for layer in doc for c in layer):
            c.boundary, c.time_span, c.color  # noqa: B018
        try:
            vac.to_bytes(doc, "binary")
        except vac.WriteError:
            pass


def test_threads_share_a_document():
    doc = vac.read(conf("valid/figure6.vac"))
    want = vac.validate(doc).valid, doc.slice(3.0).text()
    results, errors = [], []

    def work():
        try:
            for _ in range(20):
                results.append((vac.validate(doc).valid, doc.slice(3.0).text()))
        except Exception as e:  # pragma: no cover - reported below
            errors.append(e)

    threads = [threading.Thread(target=work) for _ in range(4)]
    for t in threads:
        t.start()
    b = vac.LayerBuilder(doc.add_layer("writer"))
    for i in range(50):
        b.key_vertex(float(i), (i, i))
    for t in threads:
        t.join()
    assert not errors and len(results) == 80
    assert all(r[0] for r in results)


def test_layer_builder_makes_a_valid_document():
    doc = vac.Document()
    doc.playback = vac.Playback(start=0, end=10, fps=12)
    doc.canvas = vac.Canvas(0, 0, 100, 100)
    doc.meta = {"title": "square"}
    layer = doc.add_layer("ink")
    b = vac.LayerBuilder(layer)
    a0, b0 = b.key_vertex(0, (0, 0)), b.key_vertex(0, (10, 0))
    e0 = b.key_open_edge(0, a0, b0, [(0, 0, 1), (5, 0, 1), (10, 0, 1)], color=(255, 0, 0))
    a1, b1 = b.key_vertex(10, (0, 10)), b.key_vertex(10, (10, 10))
    e1 = b.key_open_edge(10, a1, b1, np.array([[0, 10, 2], [10, 10, 2]]))
    va, vb = b.inbetween_vertex(a0, a1), b.inbetween_vertex(b0, b1)
    ie = b.inbetween_open_edge(vac.Path([vac.Halfedge(e0)]), vac.Path([vac.Halfedge(e1)]), [va], [vb])
    c = b.key_closed_edge(0, [(0, 0, 1), (4, 0, 1), (4, 4, 1), (0, 0, 1)])
    f = b.key_face(0, [vac.Cycle([vac.Halfedge(c)])], color=vac.Color(0, 0, 255, 0.5),
                   winding=vac.WindingRule.NON_ZERO)
    assert b.next_id == f + 1 and len(layer) == 11
    layer.move_to_back(f)
    assert layer.cells[0].id == f
    with pytest.raises(KeyError, match="UNRESOLVED_REFERENCE: no cell with id 12345"):
        layer.move_to_front(12345)
    with pytest.raises(KeyError, match="id 54321"):
        layer.move_above(f, 54321)
    assert layer.cells[0].id == f
    report = vac.validate(doc)
    assert report.valid, list(report)
    back = vac.read(vac.to_bytes(doc))
    assert back == doc and back.meta == {"title": "square"} and back.playback.fps == 12
    assert back.layers[0][e0].color == vac.Color(255, 0, 0, 1)
    assert tuple(back.layers[0][f].color) == (0, 0, 255, 0.5)
    assert back.layers[0][ie].start == [va]
    assert doc.slice(5.0).layers[0][ie].type == "key-open-edge"
    with pytest.raises(ValueError):
        b.key_closed_edge(0, [(0, 0)])


def test_build_animation():
    def square(t, size):
        pts = [(0, 0, 2), (size, 0, 2), (size, size, 2), (0, size, 2)]
        return vac.KeyDrawing(t, strokes=[vac.KeyStroke("outline", pts, closed=True),
                                          vac.KeyStroke("tail", [(0, 0, 1), (-size, -size, 1)])],
                              regions=[vac.KeyRegion("inside", ["outline"], color=(0, 128, 0))])

    anim = vac.build_animation([square(0, 10), square(12, 20), square(24, 10)], name="squares")
    doc = anim.document
    assert anim.layer.name == "squares" and vac.validate(doc).valid
    assert len(anim.key_cells) == 3 and set(anim.key_cells[1]) == {"outline", "tail", "inside"}
    face = anim.layer[anim.key_cells[1]["inside"]]
    assert face.type == "key-face" and face.time == 12
    assert len(doc.frame(6.0)) == 3
    with pytest.raises(vac.AnimationError) as e:
        vac.build_animation([square(0, 10), square(0, 20)])
    assert isinstance(e.value, ValueError) and e.value.errors and e.value.errors[0].key == 1


def test_stubs_list_every_public_name():
    """The type stubs (vac/__init__.pyi) and the module name the same things."""
    import ast
    stub = os.path.join(os.path.dirname(vac.__file__), "__init__.pyi")
    tree = ast.parse(open(stub, encoding="utf-8").read())
    stubbed = {}
    def names(body):
        out = set()
        for n in body:
            if isinstance(n, ast.FunctionDef):
                out.add(n.name)
            elif isinstance(n, ast.AnnAssign):
                out.add(n.target.id)
            elif isinstance(n, ast.Assign):
                out |= {t.id for t in n.targets}
        return out

    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            inherited = set().union(*[stubbed.get(b.id) or set() for b in node.bases if isinstance(b, ast.Name)])
            stubbed[node.name] = names(node.body) | inherited
        elif isinstance(node, (ast.FunctionDef, ast.AnnAssign)):
            stubbed[node.name if isinstance(node, ast.FunctionDef) else node.target.id] = None
    assert set(stubbed) == set(vac.__all__) | {"__version__"}
    for name, members in stubbed.items():
        obj = getattr(vac, name)
        if members is None or not isinstance(obj, type):
            continue
        public = {m for m in dir(obj) if not m.startswith("_")} | \
            ({m for m in ("__len__", "__iter__", "__getitem__") if hasattr(obj, m)})
        if issubclass(obj, BaseException):  # attributes set by __init__
            continue
        missing = {m for m in public - members if m not in ("name", "value") or not hasattr(obj, "__members__")}
        assert not missing, f"{name}: not in the stubs: {sorted(missing)}"
        assert not members - set(dir(obj)) - {"__init__"}, f"{name}: stubbed but absent: {sorted(members - set(dir(obj)))}"


def ran_during(call, rounds=20):
    """Whether another thread ran Python code while `call` was still running, in one of up
    to `rounds` calls. The main thread reads the clock in a loop; a reading later than the
    call's start by less than 0.9 of its shortest run time falls inside the call, which is
    possible only if the call released the GIL (a thread holding the GIL in C++ is never
    interrupted, and the others run only once it returns)."""
    import bisect
    import sys
    import time
    durations = []
    for _ in range(3):
        start = time.perf_counter()
        call()
        durations.append(time.perf_counter() - start)
    window = 0.9 * min(durations)
    ticks, found, done = [], [], threading.Event()

    def work():
        for _ in range(rounds):
            start = time.perf_counter()
            call()
            i = bisect.bisect_right(ticks, start)  # the GIL is held: ticks does not change
            if i < len(ticks) and ticks[i] < start + window:
                found.append(ticks[i] - start)
                break
        done.set()

    interval = sys.getswitchinterval()
    sys.setswitchinterval(0.1)  # fewer forced switches in the worker's own Python code
    try:
        t = threading.Thread(target=work)
        t.start()
        while not done.is_set():
            ticks.append(time.perf_counter())
        t.join()
    finally:
        sys.setswitchinterval(interval)
    return bool(found)


def test_the_gil_is_released(tools, tmp_path):
    """While one thread reads, validates, slices and writes, another runs Python code."""
    import subprocess
    path = tmp_path / "big.vacb"
    # Every stroke alive at once, so that each call takes milliseconds, not microseconds.
    subprocess.run([os.path.join(tools, "vac-gen"), "--preset", "huge", "--strokes", "4000", "--samples", "64",
                    "-o", str(path)], check=True)
    doc = vac.read(path)
    calls = {"read": lambda: vac.read(path), "validate": lambda: vac.validate(doc),
             "slice": lambda: doc.slice(1.5), "write": lambda: vac.write(doc, tmp_path / "out.vac")}
    for name, call in calls.items():
        assert ran_during(call), f"{name}: no Python code ran during the call"


def test_the_gil_check_fails_on_a_call_that_holds_it():
    """The check of the test above is not always true: sum() over a range holds the GIL."""
    assert not ran_during(lambda: sum(range(2_000_000)), rounds=3)


def test_equality_with_other_types_is_false():
    doc = vac.read(conf("valid/key-cells.vac"))
    for value in (doc, doc.layers[0], doc.layers[0].cells[0], vac.Color(1, 2, 3), vac.Halfedge(1), vac.Cycle()):
        assert value != 5 and not (value == "x")
    assert vac.Color(1, 2, 3) == vac.Color(1, 2, 3, 1.0) and vac.Cycle(vertex=2) != vac.Cycle(vertex=3)
