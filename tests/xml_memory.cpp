// SPDX-License-Identifier: MIT
// The XML reader's memory (spec implementation notes: reading large files) and the piecewise
// parse behind it (src/xml/layer_bodies.*). Its own executable: it replaces the global
// allocation functions to count the bytes live at once.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>

#include <pugixml.hpp>

#include "vac/gen.hpp"
#include "vac/xml.hpp"
#include "xml/layer_bodies.hpp"
#include "xml/read_pieces.hpp"

namespace {

std::atomic<bool> counting{false};
std::size_t live = 0, peak = 0;

// Every block carries its size in front, so that a release knows how much it gives back.
constexpr std::size_t kHeader = alignof(std::max_align_t);

void* counted(std::size_t n) {
    char* p = static_cast<char*>(std::malloc(n + kHeader));
    if (!p) return nullptr;
    std::memcpy(p, &n, sizeof n);
    if (counting) {
        live += n;
        if (live > peak) peak = live;
    }
    return p + kHeader;
}

void uncounted(void* q) {
    if (!q) return;
    char* p = static_cast<char*>(q) - kHeader;
    std::size_t n;
    std::memcpy(&n, p, sizeof n);
    if (counting) live = live > n ? live - n : 0;
    std::free(p);
}

}  // namespace

void* operator new(std::size_t n) {
    if (void* p = counted(n)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { uncounted(p); }
void operator delete[](void* p) noexcept { uncounted(p); }
void operator delete(void* p, std::size_t) noexcept { uncounted(p); }
void operator delete[](void* p, std::size_t) noexcept { uncounted(p); }

namespace {

// A generated animation of about `strokes` / 300 MB of XML, one layer.
std::string generatedXml(std::uint32_t strokes) {
    vac::GenOptions o;
    o.preset = vac::GenPreset::Huge;
    o.strokes = strokes;
    o.faces = strokes / 4;
    o.events = strokes / 10;
    vac::GenResult g = vac::generateDocument(o);
    EXPECT_TRUE(g.ok()) << g.error;
    std::string xml;
    EXPECT_TRUE(vac::writeXml(g.document, xml).ok());
    return xml;
}

bool anyName(std::string_view, vac::CellType&) { return false; }

// Where the reader cuts the layer's content into pieces (as src/xml/reader.cpp does).
std::vector<std::size_t> cuts(const std::string& xml) {
    std::vector<vac::xml::LayerBody> bodies;
    EXPECT_TRUE(vac::xml::findLayerBodies(xml.data(), xml.size(), vac::xml::kPieceBytes, 1u << 30, anyName, bodies));
    EXPECT_EQ(bodies.size(), 1u);
    return bodies.empty() ? std::vector<std::size_t>{} : bodies[0].cuts;
}

TEST(XmlMemory, PeakHeapIsTheInputCopyAndTheDocument) {
    const std::string xml = generatedXml(2400);  // about 8 MB
    ASSERT_GT(xml.size(), std::size_t(6) << 20);
    pugi::allocation_function oldAlloc = pugi::get_memory_allocation_function();
    pugi::deallocation_function oldFree = pugi::get_memory_deallocation_function();
    pugi::set_memory_management_functions(counted, uncounted);
    live = peak = 0;
    counting = true;
    std::size_t held = 0;
    {
        vac::Diagnostics diags;
        vac::ReadResult r = vac::readXml(std::string_view(xml), vac::ReadOptions{}, diags);
        held = live;  // the document, its source map and the diagnostics
        ASSERT_TRUE(r.ok());
        EXPECT_GT(r.document.cellCount(), 40000u);
    }
    counting = false;
    pugi::set_memory_management_functions(oldAlloc, oldFree);
    // Reading holds its copy of the input and what it returns, plus one piece's tree (about
    // 1.5 MB for a 1 MiB piece) and the skeleton; the whole document's tree (about 1.5 bytes
    // per XML byte) would exceed the bound by far.
    const double extra = static_cast<double>(peak) - static_cast<double>(held) - static_cast<double>(xml.size());
    std::printf("peak %zu B, held after %zu B, input %zu B\n", peak, held, xml.size());
    EXPECT_LT(extra, 0.4 * static_cast<double>(xml.size()))
        << "peak " << peak << " B, held after " << held << " B, input " << xml.size() << " B";
}

// Content placed exactly where a piece starts reads as it would anywhere else.
struct AtCut : ::testing::Test {
    std::string xml = generatedXml(1000);  // about 3 MB: three pieces
    std::size_t cut = 0;
    void SetUp() override {
        std::vector<std::size_t> c = cuts(xml);
        ASSERT_GE(c.size(), 2u);
        cut = c[0];
        ASSERT_EQ(xml[cut - 1], '>');
    }
    vac::Diagnostics read(const std::string& doc, vac::ReadOptions options = {}) {
        vac::Diagnostics diags;
        vac::ReadResult r = vac::readXml(std::string_view(doc), options, diags);
        // Every cell's source offset is the '<' of its element, whichever piece it was in.
        for (vac::CellKind k : vac::kCellKinds)
            for (std::uint64_t o : r.sourceMap.layers.at(0).cells[k]) {
                EXPECT_EQ(doc.at(o), '<');
                if (doc.at(o) != '<') return diags;
            }
        return diags;
    }
};

TEST_F(AtCut, TextIsReported) {
    for (const char* text : {"x", "\xEF\xBB\xBF"}) {  // U+FEFF is text too, not a byte-order mark
        std::string doc = xml;
        doc.insert(cut, text);
        vac::Diagnostics d = read(doc);
        ASSERT_EQ(d.items().size(), 1u) << text;
        EXPECT_EQ(d.items()[0].code, vac::Code::UnexpectedText);
        EXPECT_EQ(d.items()[0].location.offset, cut - 1);  // as for any text: the byte before it
    }
}

TEST_F(AtCut, UnknownElementsAreFoundAtTheirDepth) {
    std::string doc = xml;
    doc.insert(cut, "<nope><a><b/></a></nope>");
    vac::Diagnostics d = read(doc);
    ASSERT_EQ(d.items().size(), 1u);
    EXPECT_EQ(d.items()[0].code, vac::Code::UnknownElement);
    EXPECT_EQ(d.items()[0].location.offset, cut);
    EXPECT_EQ(d.items()[0].location.path, "/vac/layer[0]/nope");
    vac::ReadOptions limited;
    limited.limits.maxDepth = 4;  // <vac> 1, <layer> 2, <nope> 3, <a> 4, <b> 5
    d = read(doc, limited);
    bool depth = false;
    for (const vac::Diagnostic& x : d.items())
        if (x.code == vac::Code::LimitDepth) depth = x.location.offset == cut + std::strlen("<nope><a>");
    EXPECT_TRUE(depth);
}

TEST_F(AtCut, ElementsAfterTheLayerAndTextAtItsEnd) {
    std::string doc = xml;
    const std::size_t end = doc.rfind("</layer>");
    doc.insert(end + std::strlen("</layer>"), "<meta key=\"k\" value=\"v\"/>");
    vac::Diagnostics d = read(doc);  // the element after the layer is in the skeleton
    ASSERT_EQ(d.items().size(), 1u);
    EXPECT_EQ(d.items()[0].code, vac::Code::ElementOrder);
    EXPECT_EQ(doc.compare(d.items()[0].location.offset, 5, "<meta"), 0);
    doc.insert(end, "x");  // the layer's content is then parsed whole
    d = read(doc);
    ASSERT_EQ(d.items().size(), 2u);
    EXPECT_EQ(d.items()[0].code, vac::Code::UnexpectedText);
    EXPECT_EQ(d.items()[0].location.offset, doc.rfind('>', end));  // the text starts after it
    EXPECT_EQ(d.items()[1].code, vac::Code::ElementOrder);
    EXPECT_EQ(doc.compare(d.items()[1].location.offset, 5, "<meta"), 0);
}

}  // namespace
