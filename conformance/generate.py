#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Writes the generated part of the conformance suite: the larger valid files, one minimal
invalid file per code, and manifest.json. Run from anywhere; paths are relative to this file.
The hand-written valid files (key-cells.vac, inbetween-cells.vac) are listed, not written.

    python3 conformance/generate.py            # then:
    python3 conformance/run_conformance.py --write-golden -- build/tools/vac-validate --format json
"""
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
HEADER = '<?xml version="1.0" encoding="UTF-8"?>\n'


def num(v):
    """Shortest text that reads back as the same double, without a trailing '.0'."""
    if v == int(v) and abs(v) < 1e15:
        return str(int(v))
    return repr(float(v))


def seg(p, q, w=2, bulge=0.0, n=4):
    """Samples from p to q (ends exact), bowed sideways by `bulge` at the middle."""
    (x0, y0), (x1, y1) = p, q
    dx, dy = x1 - x0, y1 - y0
    length = math.hypot(dx, dy) or 1.0
    nx, ny = -dy / length, dx / length
    pts = []
    for i in range(n + 1):
        s = i / n
        b = bulge * math.sin(math.pi * s)
        x, y = x0 + s * dx + b * nx, y0 + s * dy + b * ny
        if i == 0:
            x, y = x0, y0
        if i == n:
            x, y = x1, y1
        pts.append('%s,%s,%s' % (num(round(x, 3)) if 0 < i < n else num(x),
                                 num(round(y, 3)) if 0 < i < n else num(y), num(w)))
    return ' '.join(pts)


def circle(cx, cy, r, w=2, n=8):
    pts = []
    for i in range(n + 1):
        a = 2 * math.pi * (i % n) / n
        pts.append('%s,%s,%s' % (num(round(cx + r * math.cos(a), 3)), num(round(cy + r * math.sin(a), 3)), num(w)))
    return ' '.join(pts)


class Layer:
    def __init__(self, name=None):
        self.name = name
        self.lines = []
        self.pos = {}

    def kv(self, i, t, x, y):
        self.pos[i] = (x, y)
        self.lines.append('<key-vertex id="%d" time="%s" position="%s %s"/>' % (i, num(t), num(x), num(y)))

    def koe(self, i, t, a, b, bulge=0.0, w=2):
        self.lines.append('<key-open-edge id="%d" time="%s" start="%d" end="%d" curve="%s"/>'
                          % (i, num(t), a, b, seg(self.pos[a], self.pos[b], w, bulge)))

    def kce(self, i, t, cx, cy, r):
        self.lines.append('<key-closed-edge id="%d" time="%s" curve="%s"/>' % (i, num(t), circle(cx, cy, r)))

    def kf(self, i, t, cycles, extra=''):
        self.lines.append('<key-face id="%d" time="%s" cycles="%s"%s/>' % (i, num(t), cycles, extra))

    def iv(self, i, b, a):
        self.lines.append('<inbetween-vertex id="%d" before="%d" after="%d"/>' % (i, b, a))

    def ioe(self, i, before, after, start, end):
        self.lines.append('<inbetween-open-edge id="%d" before="%s" after="%s" start="%s" end="%s"/>'
                          % (i, before, after, start, end))

    def ice(self, i, before, after):
        self.lines.append('<inbetween-closed-edge id="%d" before="%s" after="%s"/>' % (i, before, after))

    def iface(self, i, before, after, cycles):
        self.lines.append('<inbetween-face id="%d" before="%s" after="%s" cycles="%s"/>' % (i, before, after, cycles))

    def raw(self, text):
        self.lines.append(text)

    def xml(self):
        head = '  <layer%s>\n' % (' name="%s"' % self.name if self.name else '')
        return head + ''.join('    %s\n' % l for l in self.lines) + '  </layer>\n'


def nodes(spec):
    """spec: list of (label, cell+sign, prev, next, before, after); None = '_'."""
    out = []
    for label, cell, p, n, b, a in spec:
        f = lambda v: '_' if v is None else str(v)
        out.append('%d:(%s,%s,%s,%s,%s)' % (label, cell, f(p), f(n), f(b), f(a)))
    return '[' + ' '.join(out) + ']'


def document(layers, comment, playback=None):
    s = HEADER + '<!-- %s -->\n<vac version="1.0">\n' % comment
    if playback:
        s += '  <playback start="%s" end="%s" fps="24"/>\n' % playback
    return s + ''.join(l.xml() for l in layers) + '</vac>\n'


# --- valid files --------------------------------------------------------------------

def figure6():
    """One animated cycle whose kind changes over time, as in the paper's Figure 6."""
    L = Layer('Figure 6')
    # (0,5) closed edge moving; t=5 keyframed closed edge; (5,10) it contracts to a vertex.
    L.kce(1, 0, 100, 100, 40)
    L.kce(2, 5, 100, 100, 30)
    L.ice(3, '[1+]', '[2+]')
    L.kv(4, 10, 100, 100)
    L.ice(5, '[2+]', '[4]@0')
    # (10,20) a loop of two open edges grows from the vertex; t=20 keyframed.
    L.kv(6, 20, 60, 100)
    L.kv(7, 20, 140, 100)
    L.koe(8, 20, 6, 7, bulge=-30)
    L.koe(9, 20, 7, 6, bulge=-30)
    L.iv(10, 4, 6)
    L.iv(11, 4, 7)
    L.ioe(12, '4', '8+', '10', '11')
    L.ioe(13, '4', '9+', '11', '10')
    # (20,30) edge 8 is cut in two (17, 18) at the new vertex 16.
    L.kv(14, 30, 60, 100)
    L.kv(15, 30, 140, 100)
    L.kv(16, 30, 100, 60)
    L.koe(17, 30, 14, 16)
    L.koe(18, 30, 16, 15)
    L.koe(19, 30, 15, 14, bulge=-30)
    L.iv(20, 6, 14)
    L.iv(21, 7, 15)
    L.ioe(22, '8+', '17+ 18+', '20', '21')
    L.ioe(23, '9+', '19+', '21', '20')
    # (30,40) edge 18 contracts to the vertex 25.
    L.kv(24, 40, 70, 100)
    L.kv(25, 40, 130, 100)
    L.koe(26, 40, 24, 25, bulge=-20)
    L.koe(27, 40, 25, 24, bulge=-20)
    L.iv(28, 14, 24)
    L.iv(29, 16, 25)
    L.iv(30, 15, 25)
    L.ioe(31, '17+', '26+', '28', '29')
    L.ioe(32, '18+', '25', '29', '30')
    L.ioe(33, '19+', '27+', '30', '28')
    # (40,50) local keyframing: vertex 34 keys one corner at t=45 while the edges stay inbetween.
    L.kv(34, 45, 75, 90)
    L.kv(35, 50, 80, 100)
    L.kv(36, 50, 120, 100)
    L.koe(37, 50, 35, 36, bulge=-20)
    L.koe(38, 50, 36, 35, bulge=-20)
    L.iv(39, 24, 34)
    L.iv(40, 34, 35)
    L.iv(41, 25, 36)
    L.ioe(42, '26+', '37+', '39 40', '41')
    L.ioe(43, '27+', '38+', '41', '39 40')
    L.kf(44, 0, '[1+]')
    L.kf(45, 50, '[37+ 38+]')
    cyc = nodes([
        (3, '3+', 3, 3, None, 2), (2, '2+', 2, 2, 3, 5), (5, '5+', 5, 5, 2, 4), (4, '4', 4, 4, 5, 10),
        (10, '10', 13, 12, 4, 6), (12, '12+', 10, 11, 4, 8), (11, '11', 12, 13, 4, 7), (13, '13+', 11, 10, 4, 9),
        (6, '6', 9, 8, 10, 20), (8, '8+', 6, 7, 12, 22), (7, '7', 8, 9, 11, 21), (9, '9+', 7, 6, 13, 23),
        (20, '20', 23, 22, 6, 14), (22, '22+', 20, 21, 8, 17), (21, '21', 22, 23, 7, 15), (23, '23+', 21, 20, 9, 19),
        (14, '14', 19, 17, 20, 28), (17, '17+', 14, 16, 22, 31), (16, '16', 17, 18, 22, 29),
        (18, '18+', 16, 15, 22, 32), (15, '15', 18, 19, 21, 30), (19, '19+', 15, 14, 23, 33),
        (28, '28', 33, 31, 14, 24), (31, '31+', 28, 29, 17, 26), (29, '29', 31, 32, 16, 25),
        (32, '32+', 29, 30, 18, 25), (30, '30', 32, 33, 15, 25), (33, '33+', 30, 28, 19, 27),
        (24, '24', 27, 26, 28, 39), (26, '26+', 24, 25, 31, 42), (25, '25', 26, 27, 30, 41), (27, '27+', 25, 24, 33, 43),
        (39, '39', 43, 42, 24, 34), (34, '34', 43, 42, 39, 40), (40, '40', 43, 42, 34, None),
        (42, '42+', 40, 41, 26, None), (41, '41', 42, 43, 25, None), (43, '43+', 41, 39, 27, None),
    ])
    L.iface(46, '44', '45', cyc)
    return document([L], 'Valid: an animated cycle whose kind changes over time (paper Figure 6): a closed '
                    'edge keyframed (t=5) then contracting to a Steiner vertex (t=10), a loop of open edges '
                    'growing from it, an edge cut in two (20-30), an edge contracting to a vertex (30-40), '
                    'local keyframing with a key vertex (t=45).', ('0', '50'))


def paths_and_cycles():
    L = Layer('Paths and cycles')
    # A triangle a-b-c with a tail c-d; a closed edge.
    L.kv(1, 0, 0, 0)
    L.kv(2, 0, 100, 0)
    L.kv(3, 0, 50, 80)
    L.kv(4, 0, 50, 150)
    L.koe(5, 0, 1, 2)
    L.koe(6, 0, 2, 3)
    L.koe(7, 0, 3, 1)
    L.koe(8, 0, 3, 4)
    L.kce(9, 0, 200, 50, 30)
    L.kv(10, 0, 300, 50)
    L.koe(11, 0, 10, 10, bulge=0)  # a loop: start vertex = end vertex
    # Non-simple cycles: a triangle with a slit to d (edge 8 both ways); a figure eight
    # twice around the triangle in opposite directions; a closed halfedge repeated three times; a slit alone; a loop edge.
    L.kf(20, 0, '[5+ 6+ 8+ 8- 7+]')
    L.kf(21, 0, '[5+ 6+ 7+ 7- 6- 5-]')
    L.kf(22, 0, '[9- 9- 9-]@0.5', ' winding="nonzero"')
    L.kf(23, 0, '[8+ 8-]')
    L.kf(24, 0, '[11+] [11-]@0.75 [4]', ' winding="positive"')
    L.kf(25, 0, '', ' winding="negative"')  # a face with no cycle is empty
    # Paths at t=10: a multi-halfedge path and a single vertex; inbetween edges between them.
    L.kv(30, 10, 0, 200)
    L.kv(31, 10, 100, 200)
    L.kv(32, 10, 50, 260)
    L.koe(33, 10, 30, 31)
    L.koe(34, 10, 31, 32)
    L.kv(35, 10, 150, 200)
    L.iv(40, 1, 30)
    L.iv(41, 3, 32)
    L.iv(42, 2, 35)
    L.iv(43, 4, 35)
    # [5+ 6+] (a to c) grows into [33+ 34+]; the tail [8+] shrinks to the single vertex 35.
    L.ioe(44, '5+ 6+', '33+ 34+', '40', '41')
    L.iv(51, 2, 31)
    L.ioe(45, '6- 5- 5+', '34- 33- 33+', '41', '51')
    L.ioe(46, '4', '35', '43', '43')
    L.iv(47, 10, 35)
    L.ioe(48, '11-', '35', '47', '47')
    # A closed edge contracting to a Steiner vertex with starting points on both sides.
    L.ice(49, '[9+]@0.25', '[35]')
    L.ice(50, '[5+ 6+ 7+]', '[33+ 34+ 34- 33-]@0.5')
    return document([L], 'Valid: every kind of path and cycle: single vertex, chains of open halfedges, '
                    'a repeated closed halfedge, non-simple cycles (slits, double traversals), loops, starting points.')


def animated_vertices():
    L = Layer('Animated vertices')
    # An edge whose two ends move through intermediate key vertices (chains of 3 and 2).
    L.kv(1, 0, 0, 0)
    L.kv(2, 0, 100, 0)
    L.koe(3, 0, 1, 2)
    L.kv(4, 4, 10, 20)
    L.kv(5, 8, 20, 40)
    L.kv(6, 6, 110, 30)
    L.kv(7, 12, 0, 60)
    L.kv(8, 12, 100, 60)
    L.koe(9, 12, 7, 8, bulge=10)
    L.iv(10, 1, 4)
    L.iv(11, 4, 5)
    L.iv(12, 5, 7)
    L.iv(13, 2, 6)
    L.iv(14, 6, 8)
    L.ioe(15, '3+', '9+', '10 11 12', '13 14')
    # The same edge traversed backward: the animated vertices swap.
    L.ioe(16, '3-', '9-', '13 14', '10 11 12')
    return document([L], 'Valid: animated vertices made of several inbetween vertices.')


def face_merge():
    L = Layer('Several before and after faces')
    # Two discs at t=0 merge into one region described by a moving closed edge; at t=10 the
    # region is split again into two key faces that share the same closed edge.
    L.kce(1, 0, 100, 100, 40)
    L.kce(2, 0, 100, 100, 20)
    L.kce(3, 10, 200, 100, 40)
    L.kf(4, 0, '[1+]')
    L.kf(5, 0, '[2+]')
    L.kf(6, 10, '[3+]')
    L.kf(7, 10, '[3+]')
    L.ice(8, '[1+]', '[3+]')
    L.iface(9, '4 5', '6 7', nodes([(1, '8+', 1, 1, None, None)]))
    # A slit that moves: a non-simple animated cycle of inbetween vertices and open edges.
    L.kv(10, 0, 0, 200)
    L.kv(11, 0, 100, 200)
    L.koe(12, 0, 10, 11)
    L.kv(13, 10, 0, 250)
    L.kv(14, 10, 100, 250)
    L.koe(15, 10, 13, 14)
    L.iv(16, 10, 13)
    L.iv(17, 11, 14)
    L.ioe(18, '12+', '15+', '16', '17')
    L.kf(19, 0, '[12+ 12-]')
    L.kf(20, 10, '[15+ 15-]')
    L.iface(21, '19', '20', nodes([(1, '16', 4, 2, None, None), (2, '18+', 1, 3, None, None),
                                   (3, '17', 2, 4, None, None), (4, '18-', 3, 1, None, None)]))
    # A Steiner inbetween vertex cycle, and a face with no before face (its cycle gives t1).
    L.kv(22, 0, 300, 300)
    L.kv(23, 10, 320, 300)
    L.iv(24, 22, 23)
    L.kf(25, 10, '[23]')
    L.iface(26, '', '25', nodes([(7, '24', 7, 7, None, None)]))
    L.iface(27, '4', '6', '')  # no animated cycle: an empty region between two key faces
    return document([L], 'Valid: inbetween faces with several before and after faces, a moving slit, a '
                    'Steiner animated cycle, a face without before faces, a face without cycles.')


def layers():
    a = Layer('Back')
    a.kv(1, 0, 0, 0)
    a.kv(2, 0, 50, 0)
    a.koe(3, 0, 1, 2)
    b = Layer('Front')  # the same ids again: each layer has its own id space
    b.kv(1, 0, 10, 10)
    b.kce(2, 0, 30, 30, 10)
    b.kf(3, 0, '[2+]')
    c = Layer()
    return document([a, b, c], 'Valid: several layers, each with its own id space, and an empty layer.')


VALID = [
    ('key-cells.vac', None, ['3.1', '3.6'], 'every key cell type; Steiner, repeated closed and open-chain cycles'),
    ('inbetween-cells.vac', None, ['3.1', '3.3', '4.2'], 'every inbetween cell type'),
    ('figure6.vac', figure6, ['3.8', 'AC1-AC19', '11.5'],
     'animated cycle kinds changing over time: keyframed closed edge, closed edge contracting to a vertex, '
     'edge cut in two, edge contracting to a vertex, local keyframing'),
    ('paths-and-cycles.vac', paths_and_cycles, ['3.5', '3.6', '5.3'],
     'single-vertex and multi-halfedge paths, repeated closed halfedges, non-simple cycles, s0'),
    ('animated-vertices.vac', animated_vertices, ['3.7', '3.3'], 'animated vertices of 2 and 3 inbetween vertices'),
    ('faces.vac', face_merge, ['3.3', '3.8', '4.2'],
     'several before and after faces, slit and Steiner animated cycles, faces without cycles or before faces'),
    ('layers.vac', layers, ['2.5', '3.2'], 'several layers with their own id spaces'),
    # Hand-written for spec/evaluation.md (topological events; golden slices in slices/).
    ('event-edge-grow.vac', None, ['6.8', '6.13'], 'an edge growing from a vertex'),
    ('event-edge-shrink.vac', None, ['6.8', '6.13'], 'an edge shrinking to a vertex'),
    ('event-vertex-split.vac', None, ['6.5', '6.13'], 'a vertex splitting into two'),
    ('event-vertex-merge.vac', None, ['6.5', '6.13'], 'two vertices merging'),
    ('event-edge-cut.vac', None, ['6.7', '6.13'], 'an edge cut by an appearing vertex'),
    ('event-hole-appear.vac', None, ['6.9', '6.10', '6.13'], 'a hole appearing in a face'),
    ('event-closed-edge-shrink.vac', None, ['6.9', '6.10', '6.13'], 'a closed edge (and its face) shrinking to a point'),
    ('eval-face-morph.vac', None, ['6.10', '6.11'], 'a face bounded by a non-simple animated cycle of moving open edges'),
    ('kept-content.vac', lambda: kept_content(), ['7.4', '10.4.4', '12.1'],
     'kept content on every element (prefixed attributes, extension elements with text, nested '
     'elements and CDATA), meta entries with escaped characters: XML -> binary -> XML gives the same bytes'),
]


def kept_content():
    x = 'xmlns:x="urn:example:x"'
    return (HEADER + '<!-- Valid: every kind of content a 1.0 reader keeps (7.4, 12.1). -->\n'
            '<vac version="1.0" %s x:root="r&amp;1">\n' % x +
            '  <meta key="title &amp; more" value="tab&#9;lf&#10;cr&#13; &lt;&gt;&quot; \u00e9 \U0001f642"/>\n'
            '  <meta key="title &amp; more" value=""/>\n'
            '  <playback start="0" end="1" fps="24" x:pb="2"/>\n'
            '  <canvas x="0" y="0" width="200" height="100" x:cv="3"/>\n'
            '  <layer name="L" x:layer="4">\n'
            '    <background color="rgba(1,2,3,1)" x:bg="5"/>\n'
            '    <key-vertex id="1" time="0" position="0 0" x:weight="6"><x:note lang="en">vertex note</x:note></key-vertex>\n'
            '    <key-vertex id="2" time="0" position="10 0"/>\n'
            '    <key-open-edge id="3" time="0" start="1" end="2" curve="0,0,1 10,0,1" x:e="7">'
            '<x:deep><x:deeper a="1">  spaced  </x:deeper></x:deep></key-open-edge>\n'
            '    <x:layer-ext>layer text</x:layer-ext>\n'
            '  </layer>\n'
            '  <x:after>after the layers</x:after>\n'
            '  <x:tool name="t">text inside <x:b>bold</x:b> &amp; a tail<![CDATA[<raw>]]></x:tool>\n'
            '</vac>\n')


# --- invalid files: one per code ----------------------------------------------------

def wrap(cells, version='1.0', comment=''):
    return HEADER + ('<!-- %s -->\n' % comment if comment else '') + \
        '<vac version="%s">\n  <layer>\n' % version + ''.join('    %s\n' % c for c in cells) + '  </layer>\n</vac>\n'


KV = lambda i, t=0, x=0, y=0: '<key-vertex id="%d" time="%s" position="%s %s"/>' % (i, t, x, y)
CE = lambda i, t=0, r=10: '<key-closed-edge id="%d" time="%s" curve="%s"/>' % (i, t, circle(0, 0, r))


def OE(i, a, b, t=0, pa=(0, 0), pb=(10, 0)):
    return '<key-open-edge id="%d" time="%s" start="%d" end="%d" curve="%s"/>' % (i, t, a, b, seg(pa, pb))


def moving_disc(extra_nodes_cells, cycles, before='10', after='11'):
    """Key faces 10 (t0) and 11 (t10) around closed edges 1 (t0) and 3 (t10), closed edge 2 at t5,
    inbetween closed edges 4 (1 -> 2) and 5 (2 -> 3), and 6 (1 -> 3), with an inbetween face 20."""
    return [CE(1, 0), CE(2, 5), CE(3, 10), '<key-face id="10" time="0" cycles="[1+]"/>',
            '<key-face id="11" time="10" cycles="[3+]"/>',
            '<inbetween-closed-edge id="4" before="[1+]" after="[2+]"/>',
            '<inbetween-closed-edge id="5" before="[2+]" after="[3+]"/>',
            '<inbetween-closed-edge id="6" before="[1+]" after="[3+]"/>'] + extra_nodes_cells + \
        ['<inbetween-face id="20" before="%s" after="%s" cycles="%s"/>' % (before, after, cycles)]


def slit(cycle):
    """An edge 3 (t0) moving to edge 6 (t10) through inbetween vertices 7, 8 and edge 9; faces 10, 11."""
    return [KV(1), KV(2, 0, 10, 0), OE(3, 1, 2), KV(4, 10, 0, 10), KV(5, 10, 10, 10),
            OE(6, 4, 5, 10, (0, 10), (10, 10)),
            '<inbetween-vertex id="7" before="1" after="4"/>', '<inbetween-vertex id="8" before="2" after="5"/>',
            '<inbetween-open-edge id="9" before="3+" after="6+" start="7" end="8"/>',
            '<key-face id="10" time="0" cycles="[3+ 3-]"/>', '<key-face id="11" time="10" cycles="[6+ 6-]"/>',
            '<inbetween-face id="20" before="10" after="11" cycles="%s"/>' % cycle]


def two_times():
    return [KV(1, 0), KV(2, 10, 0, 10), '<inbetween-vertex id="3" before="1" after="2"/>']


# Node 1 (on (0,5)) has next = node 2 at t=5, whose after chain never comes back to (0,5).
NEXT_IS_LATER = '[1:(4+,1,2,_,2) 2:(2+,2,2,1,3) 3:(5+,3,3,2,_)]'

INVALID = {
    # reader
    'XML_SYNTAX': ('truncated', HEADER + '<vac version="1.0">\n  <layer>\n    <key-vertex id="1" time="0"', [], []),
    'NOT_VAC': ('svg-root', HEADER + '<svg version="1.1"/>\n', [], []),
    'BAD_VERSION': ('not-major-minor', HEADER + '<vac version="one"/>\n', [], []),
    'UNSUPPORTED_VERSION': ('major-2', HEADER + '<vac version="2.0"/>\n', [], []),
    'NEWER_MINOR_VERSION': ('minor-9', HEADER + '<vac version="1.9"/>\n', [], []),
    'UNKNOWN_ELEMENT': ('sparkle', wrap(['<sparkle/>']), [], []),
    'UNKNOWN_ATTRIBUTE': ('glow', wrap(['<key-vertex id="1" time="0" position="0 0" glow="1"/>']), [], [1]),
    'MISSING_ATTRIBUTE': ('no-position', wrap(['<key-vertex id="1" time="0"/>']), [], [1]),
    'BAD_NUMBER': ('leading-dot', wrap(['<key-vertex id="1" time=".5" position="0 0"/>']), [], [1]),
    'NON_FINITE_NUMBER': ('overflow', wrap(['<key-vertex id="1" time="1e999" position="0 0"/>']), [], [1]),
    'BAD_ID': ('negative-id', wrap(['<key-vertex id="1" time="0" position="0 0"/>',
                                    '<key-vertex id="-3" time="0" position="0 0"/>']), [], []),
    'BAD_VALUE': ('winding', wrap([KV(1), '<key-face id="2" time="0" cycles="[1]" winding="sideways"/>']), [], [2]),
    'ELEMENT_ORDER': ('canvas-in-layer', wrap([KV(1), '<canvas x="0" y="0" width="1" height="1"/>']), [], []),
    'UNEXPECTED_TEXT': ('text-in-layer', wrap(['hello']), [], []),
    'XML_DTD': ('internal-subset', HEADER + '<!DOCTYPE vac [<!ENTITY e "expanded">]>\n<vac version="1.0">\n'
                '  <layer name="&e;"/>\n</vac>\n', [], []),
    'XML_ENCODING': ('latin-1', '<?xml version="1.0" encoding="ISO-8859-1"?>\n<vac version="1.0"/>\n', [], []),
    'COLOR_OUT_OF_RANGE': ('red-300', wrap(['<key-vertex id="1" time="0" position="0 0" color="rgba(300,0,0,1)"/>']),
                           [], [1]),
    # references
    'DUPLICATE_ID': ('twice', wrap([KV(1), KV(1, 0, 5, 5)]), [], [1]),
    'UNRESOLVED_REFERENCE': ('missing-end', wrap([KV(1), OE(2, 1, 9)]), [], [2]),
    'WRONG_CELL_TYPE': ('edge-as-vertex', wrap([KV(1), CE(2), '<inbetween-vertex id="3" before="1" after="2"/>']),
                       [], [3]),
    'DUPLICATE_NODE_LABEL': ('label-twice', wrap(moving_disc([], '[1:(6+,1,1,_,_) 1:(6+,1,1,_,_)]')), [], [20]),
    'UNRESOLVED_NODE_LABEL': ('next-9', wrap(moving_disc([], '[1:(6+,1,9,_,_)]')), [], [20]),
    # topology
    'PATH_CLOSED_EDGE': ('closed-in-path', wrap([KV(1), CE(2), KV(3, 10), '<inbetween-vertex id="4" before="1" after="3"/>',
                                                  '<inbetween-open-edge id="5" before="2+" after="3" start="4" end="4"/>']),
                         [], [5]),
    'PATH_NOT_CHAINED': ('gap', wrap([KV(1), KV(2, 0, 10, 0), KV(3, 0, 20, 0), KV(4, 0, 30, 0),
                                      OE(5, 1, 2), OE(6, 3, 4, 0, (20, 0), (30, 0)), KV(7, 10),
                                      '<inbetween-vertex id="8" before="1" after="7"/>',
                                      '<inbetween-vertex id="9" before="4" after="7"/>',
                                      '<inbetween-open-edge id="10" before="5+ 6+" after="7" start="8" end="9"/>']),
                         [], [10]),
    'CYCLE_MIXED_HALFEDGES': ('closed-and-open', wrap([KV(1), OE(2, 1, 1, 0, (0, 0), (0, 0)), CE(3),
                                                       '<key-face id="4" time="0" cycles="[3+ 2+]"/>']), [], [4]),
    'CYCLE_NOT_CHAINED': ('open-ends', wrap([KV(1), KV(2, 0, 10, 0), OE(3, 1, 2),
                                              '<key-face id="4" time="0" cycles="[3+]"/>']), [], [4]),
    'EMPTY_ANIMATED_VERTEX': ('empty-start', wrap(two_times() + [
        '<inbetween-open-edge id="4" before="1" after="2" start="" end="3"/>']), [], [4]),
    'ANIMATED_VERTEX_NOT_CHAINED': ('broken-chain', wrap([KV(1), KV(2, 5), KV(3, 5, 5, 5), KV(4, 10),
                                                          '<inbetween-vertex id="5" before="1" after="2"/>',
                                                          '<inbetween-vertex id="6" before="3" after="4"/>',
                                                          '<inbetween-vertex id="7" before="1" after="4"/>',
                                                          '<inbetween-open-edge id="8" before="1" after="4" start="5 6" end="7"/>']),
                                    [], [8]),
    'ANIMATED_VERTEX_MISMATCH': ('wrong-start', wrap([KV(1), KV(2, 0, 5, 0), KV(3, 10),
                                                      '<inbetween-vertex id="4" before="2" after="3"/>',
                                                      '<inbetween-vertex id="5" before="1" after="3"/>',
                                                      '<inbetween-open-edge id="6" before="1" after="3" start="4" end="5"/>']),
                                 [], [6]),
    # time
    'EDGE_VERTEX_TIME': ('end-later', wrap([KV(1), KV(2, 1, 10, 0), OE(3, 1, 2)]), [], [3]),
    'FACE_CYCLE_TIME': ('face-later', wrap([CE(1), '<key-face id="2" time="1" cycles="[1+]"/>']), [], [2]),
    'TIME_ORDER': ('backward', wrap([KV(1, 10), KV(2, 0), '<inbetween-vertex id="3" before="1" after="2"/>']), [], [3]),
    'FACE_TIME_MISMATCH': ('before-faces-differ', wrap([CE(1, 0), CE(2, 1), CE(3, 10),
                                                        '<key-face id="4" time="0" cycles="[1+]"/>',
                                                        '<key-face id="5" time="1" cycles="[2+]"/>',
                                                        '<key-face id="6" time="10" cycles="[3+]"/>',
                                                        '<inbetween-face id="7" before="4 5" after="6"/>']), [], [7]),
    'FACE_NO_TIME': ('no-before', wrap([CE(1, 10), '<key-face id="2" time="10" cycles="[1+]"/>',
                                        '<inbetween-face id="3" after="2"/>']), [], [3]),
    # animated cycles
    'EMPTY_ANIMATED_CYCLE': ('no-node', wrap(moving_disc([], '[]')), [], [20]),
    'NULL_SPATIAL_LINK': ('next-null', wrap(moving_disc([], '[1:(6+,1,_,_,_)]')), [], [20]),
    'NODE_ORIENTATION': ('edge-without-sign', wrap(moving_disc([], '[1:(6,1,1,_,_)]')), [], [20]),
    'NODE_OUTSIDE_FACE': ('key-node-at-end', wrap(moving_disc([], '[1:(6+,1,1,_,2) 2:(3+,2,2,1,_)]')), [], [20]),
    'BAD_TEMPORAL_LINK': ('inbetween-to-inbetween', wrap(moving_disc([], '[1:(4+,1,1,_,2) 2:(5+,2,2,1,_)]')), [], [20]),
    'MISSING_TEMPORAL_LINK': ('after-null-too-early',
                              wrap(moving_disc([], '[3:(5+,3,3,2,_) 2:(2+,2,2,1,3) 1:(4+,1,1,_,_)]')), [], [20]),
    'TEMPORAL_LINK_BOUNDARY': ('other-closed-edge', wrap(moving_disc([CE(7, 5, 20)],
                                                                     '[1:(4+,1,1,_,2) 2:(7+,2,2,1,3) 3:(5+,3,3,2,_)]')),
                               [], [20]),
    'SPATIAL_LINK_AT_TIME': ('next-is-later', wrap(moving_disc([], NEXT_IS_LATER)), [], [20]),
    'CYCLE_ORBIT': ('two-orbits', wrap(moving_disc([], '[1:(6+,1,1,_,_) 2:(6+,2,2,_,_)]')), [], [20]),
    'PREVIOUS_NOT_INVERSE': ('previous-self', wrap(moving_disc([], '[1:(6+,1,2,_,_) 2:(6+,2,1,_,_)]')), [], [20]),
    'BAD_CYCLE_KIND': ('closed-edge-and-vertex', wrap(moving_disc(
        [KV(30, 0), KV(31, 10), '<inbetween-vertex id="32" before="30" after="31"/>'],
        '[1:(6+,2,2,_,_) 2:(32,1,1,_,_)]')), [], [20]),
    'SPATIAL_DISCONTINUITY': ('vertices-swapped', wrap(slit('[1:(8,4,2,_,_) 2:(9+,1,3,_,_) 3:(7,2,4,_,_) '
                                                            '4:(9-,3,1,_,_)]')), [], [20]),
    # geometry
    'NEGATIVE_WIDTH': ('width-minus-one', wrap([KV(1), KV(2, 0, 10, 0),
                                                '<key-open-edge id="3" time="0" start="1" end="2" curve="0,0,1 5,0,-1 10,0,1"/>']),
                       [], [3]),
    'EDGE_END_OFF_VERTEX': ('first-sample-off', wrap([KV(1), KV(2, 0, 10, 0),
                                                      '<key-open-edge id="3" time="0" start="1" end="2" curve="0,5,1 10,0,1"/>']),
                            [], [3]),
    'EMPTY_CURVE': ('no-sample', wrap(['<key-closed-edge id="1" time="0" curve=""/>']), [], [1]),
    'CURVE_NOT_CLOSED': ('open-circle', wrap(['<key-closed-edge id="1" time="0" curve="0,0,1 10,0,1 10,10,1"/>']), [], [1]),
    'S0_OUT_OF_RANGE': ('s0-one', wrap([CE(1), '<key-face id="2" time="0" cycles="[1+]@1"/>']), [], [2]),
    # limits (cheap with the default limits)
    'LIMIT_DEPTH': ('deep', HEADER + '<vac version="1.0">\n  <layer>' + '<x>' * 70 + '</x>' * 70 + '</layer>\n</vac>\n',
                    ['UNKNOWN_ELEMENT'], []),
    'LIMIT_LAYERS': ('10001-layers', HEADER + '<vac version="1.0">\n' + '<layer/>\n' * 10001 + '</vac>\n', [], []),
}

# Further files for a code (code, stem, text, also, cells, clauses): regressions beside the
# minimal file of INVALID.
INVALID_MORE = [
    # 11.6: the rules hold for every animated cycle of a face, not only the first (reduced from
    # fuzz/regressions/vec/face-orbit-open-between-key-times.vec, whose last cycle went unchecked).
    ('SPATIAL_LINK_AT_TIME', 'second-cycle', wrap(moving_disc([], '[1:(6+,1,1,_,_)] ' + NEXT_IS_LATER)), [], [20],
     ['11.6.2']),
    # 7.1: not well-formed XML is never read with another meaning (a character reference to a
    # character XML forbids, an entity no DTD declares, a second XML declaration).
    ('XML_SYNTAX', 'control-character', HEADER + '<vac version="1.0">\n  <layer name="a&#1;b"/>\n</vac>\n', [], [],
     ['7.1']),
    ('XML_SYNTAX', 'undeclared-entity', HEADER + '<vac version="1.0">\n  <layer name="a&nbsp;b"/>\n</vac>\n', [], [],
     ['7.1']),
    ('XML_SYNTAX', 'misplaced-declaration', HEADER + HEADER + '<vac version="1.0"/>\n', [], [], ['7.1']),
    # Lexical forms the schema (spec/vac.xsd) and the reader must both refuse: the version,
    # booleans and keywords are exact (no surrounding whitespace), each version part <= 65535 (the
    # binary header's 16 bits).
    ('BAD_VERSION', 'padded', HEADER + '<vac version=" 1.0"/>\n', [], [], ['7.3']),
    ('BAD_VERSION', 'minor-beyond-range', HEADER + '<vac version="1.65536"/>\n', [], [], ['7.3']),
    ('NEWER_MINOR_VERSION', 'largest-minor', HEADER + '<vac version="01.065535"/>\n', [], [], ['7.3']),
    ('BAD_VALUE', 'padded-keyword', wrap([KV(1), '<key-face id="2" time="0" cycles="[1]" winding=" evenodd"/>']), [],
     [2], ['7.7']),
    ('BAD_VALUE', 'padded-boolean', HEADER + '<vac version="1.0">\n  <layer visible="true "/>\n</vac>\n', [], [],
     ['7.7']),
    # 6.14.1: finite positions whose tangent (6.5) overflows: (1e308 - (-1e308)) / 1 is not finite.
    ('EVALUATION_OVERFLOW', 'tangent', wrap([KV(1, 0, '1e308', 0), KV(2, 1, '-1e308', 0),
                                             '<inbetween-vertex id="3" before="1" after="2"/>']), [], [3], ['6.14.1']),
    # 6.14.1: the same motion of huge but not overflowing positions over a tiny span.
    ('EVALUATION_OVERFLOW', 'tiny-span', wrap([KV(1, 0, '1e300', 0), KV(2, '1e-300', '-1e300', 0),
                                               '<inbetween-vertex id="3" before="1" after="2"/>']), [], [3], ['6.14.1']),
    # 9.7 precedence: a value is checked against the number grammar first (7.6): a hexadecimal,
    # signed or bare-fraction form is BAD_NUMBER and nothing else.
    ('BAD_NUMBER', 'precedence-hex-colour', wrap(['<key-vertex id="1" time="0" position="0 0" color="rgba(0x10,0,0,1)"/>']),
     [], [1], ['7.6', '9.7']),
    ('BAD_NUMBER', 'precedence-plus-sign', wrap(['<key-vertex id="1" time="+1" position="0 0"/>']), [], [1], ['7.6', '9.7']),
    # 9.7 precedence: a number of the grammar that overflows is NON_FINITE_NUMBER, and its range
    # rules (here COLOR_OUT_OF_RANGE) are not applied to it.
    ('NON_FINITE_NUMBER', 'precedence-colour', wrap(['<key-vertex id="1" time="0" position="0 0" color="rgba(1e999,0,0,1)"/>']),
     [], [1], ['7.6', '9.7']),
    # 11.6.4 stage 4: two orbits (each node its own next) of a closed edge and a vertex: the
    # orbit rule is reported, not the kind of cycle that it also is not.
    ('CYCLE_ORBIT', 'precedence-orbit-before-kind', wrap(moving_disc(
        [KV(30, 0), KV(31, 10), '<inbetween-vertex id="32" before="30" after="31"/>'],
        '[1:(6+,1,1,_,_) 2:(32,2,2,_,_)]')), [], [20], ['11.6.4', '9.7']),
    # 11.6.4 stage 4: one orbit 1 -> 2 -> 1 whose previous_t of node 1 is itself, of a mixed kind.
    ('PREVIOUS_NOT_INVERSE', 'precedence-inverse-before-kind', wrap(moving_disc(
        [KV(30, 0), KV(31, 10), '<inbetween-vertex id="32" before="30" after="31"/>'],
        '[1:(6+,1,2,_,_) 2:(32,1,1,_,_)]')), [], [20], ['11.6.4', '9.7']),
    # 11.6.4 stage 1: every node's link errors are reported (an edge node without orientation, a
    # null next), and the two orbits of stage 4 are not.
    ('NULL_SPATIAL_LINK', 'precedence-links-all-reported', wrap(moving_disc([], '[1:(6,1,1,_,_) 2:(6+,2,_,_,_)]')),
     ['NODE_ORIENTATION'], [20], ['11.6.4', '9.7']),
]

# Files that reach a limit of chapter 8 at a small limit the manifest declares (entry
# "limits"; conformance/README.md says how a runner passes them): (code, stem, limits, text).
def triangle_face():
    return [KV(1), KV(2, 0, 10, 0), KV(3, 0, 5, 8), OE(4, 1, 2, 0, (0, 0), (10, 0)),
            OE(5, 2, 3, 0, (10, 0), (5, 8)), OE(6, 3, 1, 0, (5, 8), (0, 0)),
            '<key-face id="7" time="0" cycles="[4+ 5+ 6+]"/>']


LIMIT_FILES = [
    ('LIMIT_BYTES', 'over-100-bytes', {'bytes': 100}, wrap([KV(1), KV(2, 0, 10, 0)])),
    ('LIMIT_LAYERS', '3-layers', {'layers': 2},
     HEADER + '<vac version="1.0">\n  <layer/>\n  <layer/>\n  <layer/>\n</vac>\n'),
    ('LIMIT_CELLS', '4-cells', {'cells': 3}, wrap([KV(1), KV(2, 0, 1, 0), KV(3, 0, 2, 0), KV(4, 0, 3, 0)])),
    ('LIMIT_SAMPLES', '5-samples', {'samples': 4}, wrap([KV(1), KV(2, 0, 10, 0), OE(3, 1, 2)])),
    ('LIMIT_CYCLE_LENGTH', '3-halfedges', {'cycle-length': 2}, wrap(triangle_face())),
    ('LIMIT_NODES', '3-nodes', {'nodes': 2}, wrap(moving_disc([], '[1:(4+,1,1,_,2) 2:(2+,2,2,1,3) 3:(5+,3,3,2,_)]'))),
    ('LIMIT_DEPTH', 'depth-12', {'depth': 8},
     HEADER + '<vac version="1.0">\n  <layer>' + '<x>' * 12 + '</x>' * 12 + '</layer>\n</vac>\n'),
    ('LIMIT_STRING', 'name-9-bytes', {'string': 8}, HEADER + '<vac version="1.0">\n  <layer name="abcdefghi"/>\n</vac>\n'),
]

# Codes still without a file, and why: the check is only reached in code (tests/ says where).
NO_FILE = {
    'INBETWEEN_BOUNDARY_DEVIATION': 'evaluated geometry (6.14): every cause found so far is caught first by a '
                                    'static code (ANIMATED_VERTEX_MISMATCH, EDGE_END_OFF_VERTEX), which suppresses it '
                                    '(cascade, 11.1); tests/eval_test.cpp runs the check alone',
    'FACE_CYCLE_GAP': 'evaluated geometry (6.14): caught first by SPATIAL_DISCONTINUITY or the 6xx end rules; '
                      'tests/eval_test.cpp runs the check alone',
    'FACE_CYCLE_UNDEFINED': 'evaluated geometry (6.10): the static and per-time rules of 11.6 catch every cause '
                            'first (FACE_TIME_MISMATCH, CYCLE_ORBIT); tests/eval_test.cpp runs the check alone',
    'UNWRITABLE_VALUE': 'a writer code (7.11), not a reader one; tests/extreme_values_test.cpp',
    'UNWRITABLE_DEPTH_ORDER': 'a writer code (7.11); tests/extreme_values_test.cpp',
    'UNWRITABLE_CELL': 'a writer code (7.11); tests/extreme_values_test.cpp',
    'UNSUPPORTED_FORMAT': 'a writer code (7.11); tests/extreme_values_test.cpp',
}

# A file named in the manifest that does not exist: reading it is IO_ERROR (7.1).
ABSENT = [('IO_ERROR', 'no-such-file.vac')]

# Where XML 1.0 itself decides, another code than the folder's is right too: (code, stem) ->
# the codes a conforming validator may report instead (spec 7.1: a character reference to a
# character that is not an XML Char is not well-formed).
ACCEPTED_INSTEAD = {}  # the file it named is now invalid/XML_SYNTAX/control-character.vac


# --- VPaint .vec files for the 8xx codes (appendix A) and a binary file for UNKNOWN_FIELD ---

def vec(cells, v='1.7', playback=True, layers=1, objects=1):
    s=HEADER+'<vec version="%s">\n'%v
    if playback: s+='  <playback framerange="0 10" fps="24" subframeinbetweening="off" playmode="normal"/>\n'
    s+='  <canvas position="0 0" size="100 100"/>\n'
    for _ in range(layers):
        s+='  <layer>\n    <background color="rgba(255,255,255,1)"/>\n'
        for _ in range(objects):
            s+='    <objects>\n'+''.join('      %s\n'%c for c in cells)+'    </objects>\n'
        s+='  </layer>\n'
    return s+'</vec>\n'
V1='<vertex id="1" position="0 0"/>'
V2='<vertex id="2" position="10 0"/>'
E=lambda curve: '<edge id="3" startvertex="1" endvertex="2" curve="%s"/>'%curve
GOOD='xywdense(5 0,0,1 5,0,1 10,0,1)'
MOVE=['<vertex id="1" position="0 0"/>','<vertex id="2" frame="10" position="10 0"/>',
      '<face id="10" cycles="[1]"/>','<face id="11" frame="10" cycles="[2]"/>','<inbetweenvertex id="3" beforevertex="1" aftervertex="2"/>']
VEC_INVALID = {
'VEC_NEWER_VERSION':('version-1.9',vec([V1],'1.9')),
'VEC_BAD_VERSION':('version-word',vec([V1],'abc')),
'VEC_NOT_INTEGER':('frame-1.5',vec(['<vertex id="1" frame="1.5" position="0 0"/>'])),
'VEC_FRAGILE_SYNTAX':('two-spaces',vec(['<vertex id="1" position="0  0"/>'])),
'VEC_IGNORED_TEXT':('left-over-number',vec([V1,V2,E('xywdense(5 0,0,1 5,0,1 10,0,1 7)')])),
'VEC_EMPTY_LIST':('empty-cycle',vec([V1,'<face id="2" cycles="[]"/>'])),
'VEC_EMPTY_ANIMATED_CYCLE':('no-node',vec(MOVE+['<inbetweenface id="4" cycles="[]" beforefaces="10" afterfaces="11"/>'])),
'VEC_NODE_SIGN':('signed-vertex',vec(MOVE+['<inbetweenface id="4" cycles="[1:(3+,1,1,_,_)]" beforefaces="10" afterfaces="11"/>'])),
'VEC_CURVE_WARPED':('off-vertex',vec([V1,V2,E('xywdense(5 1,1,1 5,0,1 10,0,1)')])),
'VEC_CURVE_NOT_CLOSED':('no-repeat',vec(['<edge id="1" curve="xywdense(5 0,0,1 4,0,1 4,4,1 0,4,1)"/>'])),
'VEC_SAMPLING_STEP':('step-7',vec([V1,V2,E('xywdense(7 0,0,1 5,0,1 10,0,1)')])),
'VEC_EMPTY_CURVE':('no-sample',vec([V1,V2,E('xywdense(5)')])),
'VEC_VERSION_LIMIT':('two-layers-in-1.6',vec([V1],'1.6',layers=2)),
'VEC_REPEATED_ELEMENT':('two-objects',vec([V1],objects=2)),
'VEC_MISSING_ELEMENT':('no-playback',vec([V1],playback=False)),
}


def varint(n):
    out = bytearray()
    while True:
        b, n = n & 0x7F, n >> 7
        out.append(b | 0x80 if n else b)
        if not n:
            return bytes(out)


def vacb(payload):
    """A binary container (spec 10.2) around an uncompressed payload."""
    import struct
    import zlib
    return b"\x89VAC\r\n\x1a\n" + struct.pack("<HHIIIQQ", 1, 0, 0, 0, zlib.crc32(payload) & 0xFFFFFFFF,
                                                 len(payload), len(payload)) + payload


def pb_len(field, data):
    return varint(field << 3 | 2) + varint(len(data)) + data


def bad_depth_order_vacb():
    """Key vertices 1 and 2 whose depth order (10.4.3: order 10, order_index 11) names the
    first one twice and the second one never: BAD_DEPTH_ORDER (3.10), which XML cannot express."""
    vertex = lambda i: pb_len(4, varint(1 << 3) + varint(i))    # Layer.key_vertices { id }
    layer = vertex(1) + vertex(2) + pb_len(10, b'\x00\x00') + pb_len(11, b'\x00\x00')
    return vacb(pb_len(4, layer))                                # Document.layers


def unknown_field_vacb():
    """A binary container (spec 10.2) whose payload is one field number 999 unknown to 1.0."""
    import struct
    import zlib
    payload = varint(999 << 3) + varint(1)
    return b"\x89VAC\r\n\x1a\n" + struct.pack("<HHIIIQQ", 1, 0, 0, 0, zlib.crc32(payload) & 0xFFFFFFFF,
                                                 len(payload), len(payload)) + payload


def samples_beyond_limit_vacb():
    """A binary container (spec 10.2) whose one key edge declares 10 000 001 samples and holds no
    value: LIMIT_SAMPLES, not the BAD_FIELD of the bounds after it (10.4.2 precedence)."""
    import struct
    import zlib
    edge = varint(12 << 3) + varint(10000001)                # KeyEdge.samples
    layer = varint(5 << 3 | 2) + varint(len(edge)) + edge    # Layer.key_edges
    payload = varint(4 << 3 | 2) + varint(len(layer)) + layer  # Document.layers
    return b"\x89VAC\r\n\x1a\n" + struct.pack("<HHIIIQQ", 1, 0, 0, 0, zlib.crc32(payload) & 0xFFFFFFFF,
                                                 len(payload), len(payload)) + payload
def time_index_vacb(lie=None, form='chunks'):
    """Two key vertices (ids 1 and 2, at times 0 and 5) in two chunks with a time index
    (spec 10.9): `lie` names the entry field to falsify (None: an honest index), or 'count'
    (an entry table one record short of its count) or 'both' (both forms of the index);
    `form` is 'chunks' (TimeChunk messages, field 5) or 'table' (the entry table, field 6)."""
    import struct
    kv1 = pb_len(4, varint(1 << 3) + varint(1))                            # Layer.key_vertices { id 1 }
    kv2 = pb_len(4, varint(1 << 3) + varint(2) + varint(2 << 3) + varint(320))  # { id 2, time_dec 5 }
    layer = kv1 + kv2 + pb_len(10, b'\x00\x00')                            # order: both key vertices
    head = pb_len(4, layer)                                                 # Document.layers
    at = len(head) - len(layer)                                             # where the layer's content starts

    def chunk(offset, length, start, end, lo, hi):
        return pb_len(1, varint(1 << 3 | 0) + varint(0) + varint(2 << 3) + varint(offset) + varint(3 << 3) +
                      varint(length) + varint(4 << 3 | 1) + struct.pack('<d', start) + varint(5 << 3 | 1) +
                      struct.pack('<d', end) + pb_len(6, b'\x01\x00\x00\x00\x00\x00') + varint(7 << 3) +
                      varint(lo) + varint(8 << 3) + varint(hi))
    def record(offset, length, start, end, lo, hi):                       # table 10.5
        return struct.pack('<QIIddII6I', offset, length, 0, start, end, lo, hi, 1, 0, 0, 0, 0, 0)
    first = (at, len(kv1), 0.0, 0.0, 1, 1)
    second = (at + len(kv1), len(kv2), 5.0, 5.0, 2, 2)
    if lie == 'beyond':
        second = (at + len(kv1) + 1000, len(kv2), 5.0, 5.0, 2, 2)
    elif lie == 'span':
        second = (at + len(kv1), len(kv2), 0.0, 0.0, 2, 2)
    chunks = pb_len(5, chunk(*first) + chunk(*second))
    table = pb_len(6, struct.pack('<II', 64, 3 if lie == 'count' else 2) + record(*first) + record(*second))
    if lie == 'both':
        return vacb(head + chunks + table)
    return vacb(head + (table if form == 'table' else chunks))


def nested_groups_vacb(depth):
    """A key vertex (id 1) holding `depth` nested groups of the unknown field 100 (10.4.5 rule
    6: the cell is 2 levels below the document, so its groups may nest 98 deep)."""
    groups = b''
    for _ in range(depth):
        groups = varint(100 << 3 | 3) + groups + varint(100 << 3 | 4)
    vertex = varint(1 << 3) + varint(1) + groups                 # KeyVertex { id 1, groups }
    return vacb(pb_len(4, pb_len(4, vertex)))                    # Document.layers { key_vertices }


# Files that are bytes rather than text (code, name, bytes, also, cells, clauses, what): input
# that is not a .vac at all (7.1.1), and bytes that are not UTF-8 where reports quote the input
# (9.6: the report must still be UTF-8 and JSON).
def _bytes_invalid():
    png = b'\x89PNG\r\n\x1a\n\x00\x00\x00\x0dIHDR\x00\x00\x00\x01\x00\x00\x00\x01\x08\x06\x00\x00\x00'
    vac = lambda cells: (HEADER + '<vac version="1.0">\n  <layer>\n').encode() + cells + b'\n  </layer>\n</vac>\n'
    return [
        ('NOT_VAC', 'empty.vac', b'', [], [], ['7.1.1'], 'an empty file'),
        ('NOT_VAC', 'whitespace.vac', b' \n\t\n', [], [], ['7.1.1'], 'a file of whitespace only'),
        ('NOT_VAC', 'png.vac', png, [], [], ['7.1.1'], 'a PNG image named .vac'),
        ('NOT_VAC', 'plain-text.vac', b'key-vertex 1 at 0 0\n', [], [], ['7.1.1'], 'plain text'),
        ('NOT_VAC', 'svg-not-well-formed.vac', (HEADER + '<svg xmlns="http://www.w3.org/2000/svg"><g></svg>\n').encode(),
         [], [], ['7.1.1'], 'another XML vocabulary, even when it is not well-formed'),
        ('NOT_VAC', 'root-not-utf8.vac', HEADER.encode() + b'<r\xffoot/>\n', [], [], ['7.1.1', '9.6'],
         'a root element whose name is not UTF-8'),
        ('TRUNCATED', 'signature-3-bytes.vacb', b'\x89VA', [], [], ['7.1.1', '10.1.1'], 'a binary file cut inside its signature'),
        # Bytes that are not UTF-8 make the XML not well-formed (7.1): XML_SYNTAX, whose message
        # quotes them as report text (9.6).
        ('XML_SYNTAX', 'id-not-utf8.vac', vac(b'    <key-vertex id="1\xff\xfe" time="0" position="0 0"/>'), [], [],
         ['7.1', '9.6'], 'an id holding bytes that are not UTF-8 (quoted in the message)'),
        ('XML_SYNTAX', 'number-not-utf8.vac', vac(b'    <key-vertex id="1" time="0\xc3" position="0 0"/>'), [], [],
         ['7.1', '9.6'], 'a number followed by a cut UTF-8 sequence'),
        ('XML_SYNTAX', 'name-not-utf8.vac', vac(b'    <key-vertex id="1" time="0" position="0 0"/>\n    <z\xed\xa0\x80/>'),
         [], [], ['7.1', '9.6'], 'an element name that encodes a surrogate (not UTF-8)'),
        ('BAD_STRING', 'layer-name-not-utf8.vacb', vacb(pb_len(4, pb_len(1, b'n\xc0\xaf'))), [], [], ['10.5.2', '9.6'],
         'a binary layer name that is an overlong form (not UTF-8)'),
        ('INDEX_RANGE', 'entry-beyond-layer.vacb', time_index_vacb('beyond'), [], [], ['10.9.3', '10.9.6'],
         'a time-index entry whose bytes lie past the end of its layer (the document still reads)'),
        ('INDEX_SPAN', 'span-misses-key-time.vacb', time_index_vacb('span'), [], [], ['10.9.4', '10.9.6'],
         'a time-index entry spanning [0, 0] for a chunk whose key vertex is at time 5'),
        ('INDEX_RANGE', 'table-entry-beyond-layer.vacb', time_index_vacb('beyond', 'table'), [], [],
         ['10.9.3', '10.9.6'], 'an entry-table record whose bytes lie past the end of its layer'),
        ('INDEX_SPAN', 'table-span-misses-key-time.vacb', time_index_vacb('span', 'table'), [], [],
         ['10.9.4', '10.9.6'], 'an entry-table record spanning [0, 0] for a chunk whose key vertex is at time 5'),
        ('INDEX_RANGE', 'table-count-beyond-records.vacb', time_index_vacb('count', 'table'), [], [],
         ['10.9.3', '10.9.6'], 'an entry table whose header counts 3 records where it holds 2'),
        ('INDEX_RANGE', 'index-in-both-forms.vacb', time_index_vacb('both'), [], [], ['10.9.1', '10.9.6'],
         'a payload with both a time_index (field 5) and a time_table (field 6)'),
        ('BAD_PAYLOAD', 'groups-too-deep-in-cell.vacb', nested_groups_vacb(99), [], [], ['10.4.5', '10.5.4'],
         'a key vertex holding 99 nested groups: 2 levels below the document, they nest 101 deep (100 at most)'),
    ]


BYTES_INVALID = _bytes_invalid()


# --- the manifest (conformance/README.md describes every field) ---------------------

SUITE_VERSION = '1.0.0'      # conformance/README.md, "Versions and releases"
FORMAT_VERSION = '1.0'       # of this manifest's layout
VAC_VERSION = '1.0'          # of the .vac format the files are written in


def catalogue():
    """code -> {severity, clause, summary}, from include/vac/codes.def (what spec/codes.json holds)."""
    import sys
    sys.path.insert(0, os.path.join(HERE, 'tools'))
    import codes_json
    return {c['code']: c for c in codes_json.from_codes_def()}


CODES = catalogue()
BAD = ('error', 'fatal')


def content_features(path, data):
    """The features (README: "Features") a file needs beyond its encoding."""
    feats = set()
    if data is None:
        return feats
    if path.endswith('.vac'):
        if b'<inbetween-' in data:
            feats.add('inbetween')
        if b'<inbetween-face' in data and b':(' in data:
            feats.add('animated-cycles')
    elif path.endswith('.vec'):
        if b'<inbetween' in data:
            feats.add('inbetween')
        if b'<inbetweenface' in data and b':(' in data:
            feats.add('animated-cycles')
    return feats


def code_features(codes):
    feats = set()
    for c in codes:
        clause = CODES[c]['clause']
        if clause.startswith('5.'):
            feats.add('geometry')
        elif clause.startswith('6.'):
            feats.add('evaluation')
    return feats


def blamed_line(data, cell):
    """The line of the element of `cell` (9.2: validator diagnostics point at it), in a file
    written one element per line; None when the id is not found once."""
    if data is None or cell is None or not data.startswith(b'<?xml'):
        return None
    import re
    lines = [i + 1 for i, l in enumerate(data.split(b'\n')) if re.search(rb'<[a-z-]+ id="%d"' % cell, l)]
    return lines[0] if len(lines) == 1 else None


def entry(path, covers, clauses, codes, cells, data, optional=(), instead=(), limits=None, exit_codes=None,
          golden=True, line=None, absent=False):
    """One manifest entry. `codes` is the exact set a validator that follows every SHOULD
    reports; `optional` codes may be reported beside them (order-dependent extras next to a
    fatal one); `instead` codes may replace the covered code (both are accepted)."""
    codes = sorted(set(codes))
    bad = [c for c in codes if CODES[c]['severity'] in BAD]
    valid = not bad
    encoding = 'binary' if path.endswith('.vacb') else 'vec' if path.endswith('.vec') else 'xml'
    feats = {encoding} | content_features(path, data) | code_features(codes)
    if limits:
        feats.add('limits')
    if not clauses:
        clauses = sorted({CODES[c]['clause'] for c in codes}) or ['1']
    if exit_codes is None:
        exit_codes = [2 if any(CODES[c]['severity'] == 'fatal' for c in codes) else 1 if bad else 0]
        for c in instead:
            exit_codes.append(2 if CODES[c]['severity'] == 'fatal' else 1)
    main = [covers] if covers in CODES and covers in bad else bad[:1]
    cell = cells[0] if cells and len(cells) == 1 and main else None
    if line is None and cell is not None:
        line = blamed_line(data, cell)
    sets = [codes] + [sorted(set(codes) - set(main) | {c}) for c in instead]
    e = {'file': path, 'encoding': encoding, 'features': sorted(feats), 'covers': covers, 'clauses': clauses}
    if limits:
        e['limits'] = limits
    if absent:
        e['absent'] = True
    e['expect'] = {
        'must': {'valid': valid, 'codes': sorted(main + list(instead)) if not valid else [], 'cell': cell,
                 'exit': sorted(set(exit_codes))},
        'should': {'codeSets': sets, 'optional': sorted(optional), 'cells': cells, 'line': line},
        'reference': {'golden': path + '.report.json'} if golden else None,
    }
    return e


def read_bytes(rel):
    p = os.path.join(HERE, rel)
    if not os.path.exists(p):
        return None
    with open(p, 'rb') as f:
        return f.read()


# What the importer reports besides the code a vpaint/invalid file states (its own follow-on).
IMPORTER_ALSO = {'curve-type.vec': ['VEC_EMPTY_CURVE'], 'missing-curve.vec': ['VEC_EMPTY_CURVE']}


def foreign_entries():
    """Files other parts of the suite keep in their own folders (binary/, vpaint/, and the
    evaluation files in valid/), with the code each one is for. Blamed cells are not checked
    for them ("cells": null) and they have no golden report."""
    import re
    entries = []
    bman = os.path.join(HERE, 'binary', 'manifest.json')
    if os.path.exists(bman):
        with open(bman) as f:
            for e in json.load(f)['files']:
                rel = 'binary/' + e['file']
                entries.append(entry(rel, e['code'], [], [e['code']], None, read_bytes(rel),
                                     exit_codes=[e['exit']], golden=False))
    d = os.path.join(HERE, 'binary', 'valid')
    if os.path.isdir(d):
        for name in sorted(os.listdir(d)):
            if name.endswith('.vacb'):
                rel = 'binary/valid/' + name
                entries.append(entry(rel, 'binary encoding of valid/%s' % name[:-1], ['10.2', '10.4', '10.5'],
                                     [], [], read_bytes(rel), golden=False))
    for kind in ('valid', 'invalid'):
        d = os.path.join(HERE, 'vpaint', kind)
        if not os.path.isdir(d):
            continue
        for name in sorted(os.listdir(d)):
            if not name.endswith('.vec'):
                continue
            rel = 'vpaint/%s/%s' % (kind, name)
            data = read_bytes(rel)
            expect = re.findall(rb'<!-- expect ([A-Z_0-9]+)(?: (\d+))?', data)
            codes = [c.decode() for c, _ in expect]
            line = int(expect[0][1]) if expect and expect[0][1] else None
            # VEC_IMPORTED is reported once the file is read, i.e. unless reading stops (fatal).
            read = not any(CODES[c]['severity'] == 'fatal' for c in codes)
            all_codes = set(codes + (['VEC_IMPORTED'] if read else []) + IMPORTER_ALSO.get(name, []))
            entries.append(entry(rel, codes[0] if codes else 'A.2', ['A.2'], all_codes, None, data,
                                 golden=False, line=line))
    mine = {name for name, _, _, _ in VALID}
    for name in sorted(os.listdir(os.path.join(HERE, 'valid'))):
        if name.endswith('.vac') and name not in mine:
            rel = 'valid/' + name
            entries.append(entry(rel, 'evaluation', ['6'], [], None, read_bytes(rel), golden=False))
    return entries


def write(rel, text):
    d = os.path.dirname(os.path.join(HERE, rel))
    os.makedirs(d, exist_ok=True)
    data = text.encode('utf-8') if isinstance(text, str) else text
    with open(os.path.join(HERE, rel), 'wb') as f:
        f.write(data)
    return data


def roundtrips(files):
    """XML -> binary -> XML (README: "Round trips"): every valid XML file, and its binary copy
    in binary/valid/ where there is one."""
    out = []
    for e in files:
        if e['file'].startswith('valid/') and e['encoding'] == 'xml':
            binary = 'binary/valid/' + os.path.basename(e['file']) + 'b'
            rt = {'file': e['file'], 'features': sorted(set(e['features']) | {'binary', 'roundtrip'}),
                  'clauses': ['7.10', '10.5', '12.1']}
            if os.path.exists(os.path.join(HERE, binary)):
                rt['binary'] = binary
            canonical = 'canonical/' + os.path.basename(e['file'])
            if os.path.exists(os.path.join(HERE, canonical)):
                rt['canonical'] = canonical
            out.append(rt)
    return out


def slice_manifest(files):
    """slices/manifest.json: every golden slice (spec 6.16) with the file, the time (as the
    golden's name writes it) and the binary copy where there is one."""
    feats = {e['file']: e['features'] for e in files}
    out = []
    d = os.path.join(HERE, 'slices')
    for name in sorted(os.listdir(d)):
        if not os.path.isdir(os.path.join(d, name)):
            continue
        src = 'valid/%s.vac' % name
        assert src in feats, 'slices/%s has no valid/%s.vac' % (name, name)
        times = [t[1:-4] for t in os.listdir(os.path.join(d, name)) if t.startswith('t') and t.endswith('.txt')]
        for t in sorted(times, key=float):
            e = {'file': src, 'time': t, 'golden': 'slices/%s/t%s.txt' % (name, t),
                 'features': sorted(set(feats[src]) - {'xml'}), 'clauses': ['6.12', '6.16']}
            binary = 'binary/valid/%s.vacb' % name
            if os.path.exists(os.path.join(HERE, binary)):
                e['binary'] = binary
            out.append(e)
    return {'suiteVersion': SUITE_VERSION, 'formatVersion': FORMAT_VERSION, 'vacVersion': VAC_VERSION,
            'description': 'Golden slices (spec 6.16): the canonical slice text of each file at each time; '
                           'conformance/README.md describes the fields and the tolerance.',
            'tolerance': {'absolute': 1e-6, 'relative': 1e-9}, 'slices': out}


def main():
    manifest = {'suiteVersion': SUITE_VERSION, 'formatVersion': FORMAT_VERSION, 'vacVersion': VAC_VERSION,
                'description': 'The VAC conformance suite: each file, the clauses it covers and the expected '
                               'result at each conformance level (must, should, reference). '
                               'conformance/README.md describes every field.',
                'codes': '../spec/codes.json', 'files': [], 'noFile': NO_FILE}
    for name, make, clauses, covers in VALID:
        rel = 'valid/' + name
        data = write(rel, make()) if make else read_bytes(rel)
        manifest['files'].append(entry(rel, covers, clauses, [], [], data))
    instead_used = set()
    invalid = [(code, stem, text, also, cells, []) for code, (stem, text, also, cells) in sorted(INVALID.items())]
    for code, stem, text, also, cells, clauses in sorted(invalid + INVALID_MORE, key=lambda e: e[0]):
        rel = 'invalid/%s/%s.vac' % (code, stem)
        data = write(rel, text)
        # Warnings beside a fatal code depend on how far the reader got: optional.
        fatal = CODES[code]['severity'] == 'fatal'
        optional = [c for c in also if fatal and CODES[c]['severity'] not in BAD]
        instead = ACCEPTED_INSTEAD.get((code, stem), [])
        if instead:
            instead_used.add((code, stem))
        manifest['files'].append(entry(rel, code, clauses, [code] + [c for c in also if c not in optional],
                                       sorted(cells), data, optional=optional, instead=instead))
    for code, stem, limits, text in LIMIT_FILES:
        rel = 'invalid/%s/%s.vac' % (code, stem)
        data = write(rel, text)
        optional = ['UNKNOWN_ELEMENT'] if code == 'LIMIT_DEPTH' else []
        manifest['files'].append(entry(rel, code, ['8.1'], [code], None, data, optional=optional, limits=limits))
    for code, name in ABSENT:
        rel = 'invalid/%s/%s' % (code, name)
        assert not os.path.exists(os.path.join(HERE, rel)), rel
        write('invalid/%s/README.md' % code, '# %s\n\n`%s` is named in the manifest and does not exist: '
              'reading it is `%s` (spec %s). Do not create it.\n' % (code, name, code, CODES[code]['clause']))
        manifest['files'].append(entry(rel, code, [], [code], [], None, absent=True))
    for code, (stem, text) in sorted(VEC_INVALID.items()):
        rel = 'invalid/%s/%s.vec' % (code, stem)
        data = write(rel, text)
        manifest['files'].append(entry(rel, code, ['A.2'], {code, 'VEC_IMPORTED'}, None, data))
    rel = 'invalid/BAD_DEPTH_ORDER/first-twice.vacb'
    data = write(rel, bad_depth_order_vacb())
    manifest['files'].append(entry(rel, 'BAD_DEPTH_ORDER', [], ['BAD_DEPTH_ORDER'], None, data))
    rel = 'invalid/UNKNOWN_FIELD/field-999.vacb'
    data = write(rel, unknown_field_vacb())
    manifest['files'].append(entry(rel, 'UNKNOWN_FIELD', ['10.6'], ['UNKNOWN_FIELD'], [], data))
    rel = 'invalid/LIMIT_SAMPLES/declared-beyond-limit.vacb'
    data = write(rel, samples_beyond_limit_vacb())
    manifest['files'].append(entry(rel, 'LIMIT_SAMPLES', ['8.1', '10.4.2'], ['LIMIT_SAMPLES'], None, data))
    for code, name, data, also, cells, clauses, _what in BYTES_INVALID:
        rel = 'invalid/%s/%s' % (code, name)
        write(rel, data)
        manifest['files'].append(entry(rel, code, clauses, [code] + also, sorted(cells), data))
    manifest['files'] += foreign_entries()
    manifest['roundtrip'] = roundtrips(manifest['files'])
    stale = set(ACCEPTED_INSTEAD) - instead_used
    assert not stale, 'ACCEPTED_INSTEAD names files that are no longer generated: %s' % sorted(stale)
    for rel, data in (('manifest.json', manifest), ('slices/manifest.json', slice_manifest(manifest['files']))):
        with open(os.path.join(HERE, rel), 'w') as f:
            json.dump(data, f, indent=1)
            f.write('\n')


if __name__ == '__main__':
    main()
