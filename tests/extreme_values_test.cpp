// SPDX-License-Identifier: MIT
// Spec 7.11 and 6.12 over documents with extreme numbers, built through the public API: every
// writer refuses (with a code) or is read back bit for bit; every slice holds only finite
// numbers; the slice of a valid document is complete. A fixed seed, many documents
// (fuzz/fuzz_extreme.cpp runs the same check on fuzzer bytes).
#include <random>

#include <gtest/gtest.h>

#include "extreme_model.hpp"

using namespace vac;

TEST(ExtremeValues, WritersRefuseOrReadBackEqualAndSlicesStayFinite) {
    std::mt19937 rng(20261217);
    int refused = 0, written = 0;
    for (int k = 0; k < 1500; ++k) {
        fuzz::ExtremeModel m = fuzz::makeExtremeModel([&] { return static_cast<std::uint32_t>(rng()); });
        std::string broke = fuzz::checkExtremeModel(m);
        ASSERT_EQ(broke, "") << "model " << k;
        (m.unwritable() ? refused : written) += 1;
    }
    // Both outcomes are exercised in quantity.
    EXPECT_GT(refused, 150);
    EXPECT_GT(written, 150);
}

// Finite positions whose tangents overflow (1e308 and -1e308 over one unit of time): the
// evaluated tier reports the inbetween vertex, and the slice leaves it out instead of
// emitting nan.
TEST(ExtremeValues, OverflowingInbetweenVertexIsInvalidAndLeftOutOfTheSlice) {
    Document doc;
    doc.layers.emplace_back();
    LayerBuilder b(doc.layers.back());
    Id a = b.keyVertex(0, Vec2{1e308, 0}), c = b.keyVertex(1, Vec2{-1e308, 0});
    Id iv = b.inbetweenVertex(a, c);
    Diagnostics d;
    EXPECT_FALSE(validate(doc, ValidateOptions{}, d).valid());
    EXPECT_TRUE(d.has(Code::EvaluationOverflow));
    // The evaluation itself gives NaN (what the slice held before 6.14.1 and the check of 6.12).
    Evaluator ev(doc.layers[0]);
    Vec2 p;
    EXPECT_EQ(ev.vertexPosition(CellRef{CellKind::InbetweenVertex, 0}, 0.5, p).error, EvalError::NonFinite);
    EXPECT_FALSE(std::isfinite(p.x));
    SliceResult s = slice(doc, 0.5);
    ASSERT_EQ(s.skipped.size(), 1u);
    EXPECT_EQ(s.skipped[0].cell, iv);
    EXPECT_EQ(s.skipped[0].error, EvalError::NonFinite);
    std::string text;
    EXPECT_TRUE(sliceText(s.document, 0.5, text).ok());
    EXPECT_EQ(text.find("nan"), std::string::npos);
}

// Below the limit of 6.14.1 nothing is reported, whatever the magnitude of the inputs.
TEST(ExtremeValues, LargeButBoundedInbetweenVertexIsValid) {
    Document doc;
    doc.layers.emplace_back();
    LayerBuilder b(doc.layers.back());
    Id a = b.keyVertex(0, Vec2{1e300, 0}), c = b.keyVertex(1, Vec2{-1e300, 0});
    b.inbetweenVertex(a, c);
    Diagnostics d;
    EXPECT_TRUE(validate(doc, ValidateOptions{}, d).valid());
    EXPECT_TRUE(slice(doc, 0.5).ok());
}

TEST(ExtremeValues, WritersNameTheCellAndTheValue) {
    Document doc;
    doc.layers.emplace_back();
    LayerBuilder b(doc.layers.back());
    Id v = b.keyVertex(0, Vec2{NAN, 1});
    for (int format = 0; format < 3; ++format) {
        std::string out = "kept";
        WriteResult w = format == 0   ? writeXml(doc, out)
                        : format == 1 ? sliceText(doc, 0, out)
                                      : renderSvg(doc, SvgOptions{}, out);
        ASSERT_FALSE(w.ok());
        EXPECT_EQ(out, "kept");  // nothing appended
        ASSERT_EQ(w.diagnostics.size(), 1u);
        EXPECT_EQ(w.diagnostics[0].code, Code::UnwritableValue);
        EXPECT_EQ(w.diagnostics[0].cells, std::vector<Id>{v});
        EXPECT_NE(w.message().find("key-vertex"), std::string::npos) << w.message();
        EXPECT_NE(w.message().find("nan"), std::string::npos) << w.message();
    }
    std::string bin;
    WriteResult wb = writeBinary(doc, WriteOptions{}, bin);
    EXPECT_TRUE(wb.has(Code::UnwritableValue));
    EXPECT_TRUE(bin.empty());
}

// Spec 7.3: each version part is 0..kMaxVersionPart in every encoding, so a document whose
// version the binary header cannot hold is refused by both writers, and the largest one is
// written by both and read back.
TEST(ExtremeValues, VersionPartsBeyondTheBinaryHeaderAreRefusedByEveryWriter) {
    Document doc;
    doc.versionMinor = kMaxVersionPart + 1;
    std::string xml, bin;
    WriteResult wx = writeXml(doc, xml);
    WriteResult wb = writeBinary(doc, WriteOptions{}, bin);
    EXPECT_TRUE(wx.has(Code::UnwritableValue));
    EXPECT_TRUE(wb.has(Code::UnwritableValue));
    EXPECT_NE(wx.message().find("1.65536"), std::string::npos) << wx.message();
    EXPECT_TRUE(xml.empty());
    EXPECT_TRUE(bin.empty());

    doc.versionMinor = kMaxVersionPart;
    ASSERT_TRUE(writeXml(doc, xml).ok());
    ASSERT_TRUE(writeBinary(doc, WriteOptions{}, bin).ok());
    Diagnostics dx, db;
    ReadResult rx = readXml(xml, ReadOptions{}, dx);
    ReadResult rb = readBinary(bin, ReadOptions{}, db);
    ASSERT_TRUE(rx.ok());
    ASSERT_TRUE(rb.ok());
    EXPECT_EQ(rx.document.versionMinor, kMaxVersionPart);
    EXPECT_EQ(rb.document.versionMinor, kMaxVersionPart);
    EXPECT_TRUE(dx.has(Code::NewerMinorVersion));
    EXPECT_TRUE(db.has(Code::NewerMinorVersion));
}

// XML and the slice formats list cells in depth order; the binary payload holds any order, as
// its reader does (10.4.3), and is read back equal.
TEST(ExtremeValues, DepthOrderNamingNoCellIsRefusedWhereCellsAreListed) {
    Document doc;
    doc.layers.emplace_back();
    LayerBuilder b(doc.layers.back());
    b.keyVertex(0, Vec2{0, 0});
    doc.layers[0].order.push_back(CellRef{CellKind::KeyEdge, 7});
    std::string out, bin;
    EXPECT_TRUE(writeXml(doc, out).has(Code::UnwritableDepthOrder));
    EXPECT_TRUE(sliceText(doc, 0, out).has(Code::UnwritableDepthOrder));
    EXPECT_TRUE(sliceJson(doc, 0, out).has(Code::UnwritableDepthOrder));
    ASSERT_TRUE(writeBinary(doc, WriteOptions{}, bin).ok());
    Diagnostics d;
    EXPECT_TRUE(readBinary(bin, ReadOptions{}, d).document == doc);
    // A repeated entry, the same.
    doc.layers[0].order.back() = doc.layers[0].order.front();
    EXPECT_TRUE(writeXml(doc, out).has(Code::UnwritableDepthOrder));
    EXPECT_TRUE(writeBinary(doc, WriteOptions{}, bin).ok());
}

TEST(ExtremeValues, SliceFormatsRefuseInbetweenCells) {
    Document doc;
    doc.layers.emplace_back();
    LayerBuilder b(doc.layers.back());
    Id a = b.keyVertex(0, Vec2{0, 0}), c = b.keyVertex(1, Vec2{1, 0});
    b.inbetweenVertex(a, c);
    std::string out;
    EXPECT_TRUE(sliceText(doc, 0, out).has(Code::UnwritableCell));
    EXPECT_TRUE(sliceJson(doc, 0, out).has(Code::UnwritableCell));
}
