// SPDX-License-Identifier: MIT
// LayerBuilder (include/vac/builder.hpp): ids, depth order, and a builder that stays right
// when the document's layers move.
#include <gtest/gtest.h>

#include "vac/builder.hpp"
#include "vac/validate.hpp"

namespace vac {
namespace {

// Growing doc.layers reallocates it and moves every layer: a builder of a document layer looks
// its layer up on every call, so what it builds after the move still lands in the document.
// (A builder that kept a Layer& to doc.layers[0] would write into freed memory here.)
TEST(LayerBuilder, StaysRightWhenTheDocumentsLayersGrow) {
    Document doc;
    doc.layers.emplace_back();
    LayerBuilder b(doc, 0);
    const Id a = b.keyVertex(0, {0, 0});
    const Layer* before = doc.layers.data();
    for (int i = 0; i < 100; ++i) doc.layers.emplace_back();
    ASSERT_NE(before, doc.layers.data()) << "the layers did not move: the test proves nothing";
    const Id c = b.keyVertex(0, {10, 0});
    b.keyOpenEdge(0, a, c, {{0, 0, 1}, {10, 0, 1}});
    EXPECT_EQ(&b.layer(), &doc.layers[0]);
    ASSERT_EQ(doc.layers[0].keyVertices.size(), 2u);
    EXPECT_EQ(doc.layers[0].keyEdges.size(), 1u);
    EXPECT_EQ(doc.layers[0].order.size(), 3u);
    for (std::size_t i = 1; i < doc.layers.size(); ++i) EXPECT_EQ(doc.layers[i].cellCount(), 0u) << i;
    Diagnostics d;
    EXPECT_TRUE(validate(doc, ValidateOptions{}, d).valid());
}

// Fresh ids continue after the largest id already in the layer, whichever way it was built.
TEST(LayerBuilder, FreshIdsFollowTheLayer) {
    Document doc;
    doc.layers.emplace_back();
    KeyVertex v;
    v.id = 41;
    LayerBuilder(doc, 0).add(v);
    LayerBuilder b(doc, 0);
    EXPECT_EQ(b.nextId(), 42u);
    EXPECT_EQ(b.keyVertex(0, {1, 1}), 42u);
    Layer standalone = doc.layers[0];
    EXPECT_EQ(LayerBuilder(standalone).nextId(), 43u);
}

}  // namespace
}  // namespace vac
