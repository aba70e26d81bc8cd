// SPDX-License-Identifier: MIT
// Objects that keep a reference cannot be built from a temporary (include/vac/vac.hpp). Each
// case is compiled twice by tests/compile_fail.cmake: with VAC_CASE_RVALUE it must fail to
// compile with a deleted constructor, without it (the same code on an lvalue) it must compile.
#include <vac/vac.hpp>

vac::Document makeDocument() { return vac::Document{}; }
vac::Layer makeLayer() { return vac::Layer{}; }

int main() {
    vac::Document doc;
    doc.layers.emplace_back();
    vac::Layer& layer = doc.layers[0];
    static_cast<void>(layer);
#ifdef VAC_CASE_RVALUE
#define VAC_ARG(lvalue, temporary) temporary
#else
#define VAC_ARG(lvalue, temporary) lvalue
#endif
#if VAC_CASE == 1
    vac::Evaluator ev(VAC_ARG(layer, makeLayer()));
    return static_cast<int>(ev.keyTimes().size());
#elif VAC_CASE == 2
    vac::DocumentEvaluator ev(VAC_ARG(doc, makeDocument()));
    return static_cast<int>(ev.layerCount());
#elif VAC_CASE == 3
    vac::FrameBuilder frames(VAC_ARG(doc, makeDocument()));
    return static_cast<int>(frames.playbackTimes().size());
#elif VAC_CASE == 4
    vac::LayerBuilder b(VAC_ARG(doc, makeDocument()), 0);
    return static_cast<int>(b.nextId());
#elif VAC_CASE == 5
    vac::LayerBuilder b(VAC_ARG(layer, makeLayer()));
    return static_cast<int>(b.nextId());
#else
#error "VAC_CASE must be 1-5"
#endif
}
