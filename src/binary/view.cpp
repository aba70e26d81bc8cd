// SPDX-License-Identifier: MIT
// One walk per message: each known field of the expected wire type is taken, everything
// else is unknown (spec 10.6.1), in wire order.
#include "binary/view.hpp"

namespace vac::binary::view {

Numbers numbers(const Msg& m) {
    Numbers n;
    n.self = m;
    const bool walked = eachField(m, [&](const Field& x) {
        bool ok = false;
        switch (x.number) {
            case 1: ok = u32(x, n.scale); break;
            case 3: ok = n.raw.take(x); break;
            case 4: ok = u32(x, n.order); break;
            case 6: ok = u64(x, n.kept); break;
            case 7: ok = n.exceptionIndex.take(x); break;
            case 8: ok = n.exceptionValue.take(x); break;
        }
        if (!ok) n.unknown.add(x.number);
    });
    n.ok = walked && !n.raw.malformed && !n.exceptionIndex.malformed && !n.exceptionValue.malformed;
    return n;
}

Attribute attribute(Span s, int level) {
    Attribute a;
    const bool walked = eachField(s, level, [&](const Field& x) {
        bool ok = false;
        switch (x.number) {
            case 1: ok = bytes(x, a.name); break;
            case 2: ok = bytes(x, a.value); break;
        }
        if (!ok) a.unknown.add(x.number);
    });
    a.ok = walked;
    return a;
}

Extras extras(const Msg& m) {
    Extras e;
    e.self = m;
    const bool walked = eachField(m, [&](const Field& x) {
        bool ok = false;
        switch (x.number) {
            case 1: ok = count(x, e.attributes); break;
            case 2: ok = count(x, e.elements); break;
        }
        if (!ok) e.unknown.add(x.number);
    });
    e.ok = walked;
    return e;
}

Path path(const Msg& m, bool cycle) {
    Path p;
    p.self = m;
    const bool walked = eachField(m, [&](const Field& x) {
        bool ok = false;
        switch (x.number) {
            case 1: ok = p.halfedges.take(x); break;
            case 2: ok = u32(x, p.vertex); break;
            case 3: ok = cycle && p.s0.take(x, true); break;
            case 4: ok = cycle && p.s0.take(x, false); break;
        }
        if (!ok) p.unknown.add(x.number);
    });
    p.ok = walked && !p.halfedges.malformed;
    return p;
}

AnimatedCycle animatedCycle(Span s) {
    AnimatedCycle c;
    c.self = Msg::of(s, wire::kCellLevel + 1);  // in an InbetweenFace
    const bool walked = eachField(s, c.self.level, [&](const Field& x) {
        if (!(x.number == 2 && c.nodes.take(x))) c.unknown.add(x.number);
    });
    c.ok = walked && !c.nodes.malformed;
    return c;
}

namespace {

// The fields of each kind beyond those of CellCommon; false: unknown.
bool cellField(KeyVertexCell& c, const Field& x) {
    switch (x.number) {
        case 2:
        case 3: return c.time.take(x, x.number == 2);
        case 4:
        case 5: return c.x.take(x, x.number == 4);
        case 6:
        case 7: return c.y.take(x, x.number == 6);
    }
    return false;
}
bool cellField(KeyEdgeCell& c, const Field& x) {
    switch (x.number) {
        case 2:
        case 3: return c.time.take(x, x.number == 2);
        case 4: return flag(x, c.closed);
        case 5: return u32(x, c.start);
        case 6: return u32(x, c.end);
        case 7:
        case 8:
        case 9: return sub(x, c.curve[x.number - 7], c.self);
        case 12: return u64(x, c.samples);
    }
    return false;
}
bool cellField(KeyFaceCell& c, const Field& x) {
    switch (x.number) {
        case 2:
        case 3: return c.time.take(x, x.number == 2);
        case 4: return count(x, c.cycles);
        case 5: return i32(x, c.winding);
    }
    return false;
}
bool cellField(InbetweenVertexCell& c, const Field& x) {
    switch (x.number) {
        case 2: return u32(x, c.before);
        case 3: return u32(x, c.after);
    }
    return false;
}
bool cellField(InbetweenEdgeCell& c, const Field& x) {
    switch (x.number) {
        case 2: return flag(x, c.closed);
        case 3: return sub(x, c.beforePath, c.self);
        case 4: return sub(x, c.afterPath, c.self);
        case 5: return c.startIds.take(x);
        case 6: return c.endIds.take(x);
        case 7: return sub(x, c.beforeCycle, c.self);
        case 8: return sub(x, c.afterCycle, c.self);
    }
    return false;
}
bool cellField(InbetweenFaceCell& c, const Field& x) {
    switch (x.number) {
        case 2: return c.beforeFaces.take(x);
        case 3: return c.afterFaces.take(x);
        case 4: return count(x, c.cycles);
        case 5: return i32(x, c.winding);
    }
    return false;
}

}  // namespace

template <class C>
C cell(Span s) {
    C c;
    c.self = Msg::of(s, wire::kCellLevel);
    c.color.number = C::kColor;
    c.colorRaw.number = C::kColor + 1;
    const bool walked = eachField(s, wire::kCellLevel, [&](const Field& x) {
        bool ok;
        if (x.number == 1) ok = u32(x, c.id);
        else if (x.number == static_cast<std::uint32_t>(C::kColor)) ok = c.color.take(x);
        else if (x.number == static_cast<std::uint32_t>(C::kColor + 1)) ok = c.colorRaw.take(x);
        else if (x.number == 15) ok = sub(x, c.extras, c.self);
        else ok = cellField(c, x);
        if (!ok) c.unknown.add(x.number);
    });
    c.ok = walked && c.arraysWellFormed();
    return c;
}
template KeyVertexCell cell<KeyVertexCell>(Span);
template KeyEdgeCell cell<KeyEdgeCell>(Span);
template KeyFaceCell cell<KeyFaceCell>(Span);
template InbetweenVertexCell cell<InbetweenVertexCell>(Span);
template InbetweenEdgeCell cell<InbetweenEdgeCell>(Span);
template InbetweenFaceCell cell<InbetweenFaceCell>(Span);

Background background(const Msg& m) {
    Background b;
    b.self = m;
    eachField(m, [&](const Field& x) {
        bool ok = false;
        switch (x.number) {
            case 1: ok = b.color.take(x); break;
            case 2: ok = b.colorRaw.take(x); break;
            case 3: ok = bytes(x, b.image); break;
            case 4:
            case 5: ok = b.positionX.take(x, x.number == 4); break;
            case 6:
            case 7: ok = b.positionY.take(x, x.number == 6); break;
            case 8: ok = flag(x, b.fixedSize); break;
            case 9:
            case 10: ok = b.width.take(x, x.number == 9); break;
            case 11:
            case 12: ok = b.height.take(x, x.number == 11); break;
            case 13: ok = i32(x, b.repeat); break;
            case 14:
            case 16: ok = b.opacity.take(x, x.number == 14); break;
            case 17: ok = flag(x, b.noHold); break;
            case 15: ok = sub(x, b.extras, b.self); break;
        }
        if (!ok) b.unknown.add(x.number);
    });
    return b;
}

bool layerField(Layer& l, const Field& x) {
    if (isCellField(x.number)) return count(x, l.cells[kindOfField(x.number)]);
    switch (x.number) {
        case 1: return bytes(x, l.name);
        case 2: return flag(x, l.hidden);
        case 3: return sub(x, l.background, l.self);
        case 10: return l.order.take(x);
        case 11: return l.orderIndex.take(x);
        case 12: return l.curveDeltas.take(x);
        case 15: return sub(x, l.extras, l.self);
    }
    return false;
}

Playback playback(const Msg& m) {
    Playback p;
    p.self = m;
    eachField(m, [&](const Field& x) {
        bool ok = false;
        switch (x.number) {
            case 1:
            case 2: ok = p.start.take(x, x.number == 1); break;
            case 3:
            case 4: ok = p.end.take(x, x.number == 3); break;
            case 5:
            case 6: ok = p.fps.take(x, x.number == 5); break;
            case 7: ok = i32(x, p.mode); break;
            case 8: ok = flag(x, p.subframes); break;
            case 15: ok = sub(x, p.extras, p.self); break;
        }
        if (!ok) p.unknown.add(x.number);
    });
    return p;
}

Canvas canvas(const Msg& m) {
    Canvas c;
    c.self = m;
    eachField(m, [&](const Field& x) {
        bool ok = false;
        switch (x.number) {
            case 1:
            case 2: ok = c.x.take(x, x.number == 1); break;
            case 3:
            case 4: ok = c.y.take(x, x.number == 3); break;
            case 5:
            case 6: ok = c.width.take(x, x.number == 5); break;
            case 7:
            case 8: ok = c.height.take(x, x.number == 7); break;
            case 15: ok = sub(x, c.extras, c.self); break;
        }
        if (!ok) c.unknown.add(x.number);
    });
    return c;
}

MetaEntry metaEntry(Span s) {
    MetaEntry e;
    eachField(s, 1, [&](const Field& x) {  // an entry of the Document (level 0)
        bool ok = false;
        switch (x.number) {
            case 1: ok = bytes(x, e.key); break;
            case 2: ok = bytes(x, e.value); break;
        }
        if (!ok) e.unknown.add(x.number);
    });
    return e;
}

Document document(Span s) {
    Document d;
    d.self = Msg::of(s, 0);
    eachField(s, 0, [&](const Field& x) {
        bool ok = false;
        switch (x.number) {
            case 1: ok = count(x, d.meta); break;
            case 2: ok = sub(x, d.playback, d.self); break;
            case 3: ok = sub(x, d.canvas, d.self); break;
            case 4: ok = count(x, d.layers); break;
            case 5:  // the time index and its entry table (spec 10.9): not part of the model
            case 6: ok = x.type == wire::kLen; break;
            case 15: ok = sub(x, d.extras, d.self); break;
        }
        if (!ok) d.unknown.add(x.number);
    });
    return d;
}

}  // namespace vac::binary::view
