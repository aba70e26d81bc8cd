// SPDX-License-Identifier: MIT
// Uses one component of the installed package (VAC_CONSUMER_<COMPONENT>): a document built
// in code goes through that component's encoding and back. Prints "<component>: ok".
#include <cstdio>
#include <string>
#include <string_view>

#include <vac/builder.hpp>
#include <vac/number.hpp>
#include <vac/validate.hpp>
#if VAC_CONSUMER_XML
#include <vac/xml.hpp>
#elif VAC_CONSUMER_BINARY
#include <vac/binary.hpp>
#elif VAC_CONSUMER_VPAINT
#include <vac/vpaint.hpp>
#elif VAC_CONSUMER_SVGIN
#include <vac/animation.hpp>
#include <vac/svg_import.hpp>
#elif VAC_CONSUMER_IO
#include <vac/io.hpp>
#endif

int main() {
    // The number functions are part of the core component.
    double parsed = 0;
    std::string formatted;
    vac::formatNumber(0.1, formatted);
    if (!vac::parseNumber(formatted, parsed) || parsed != 0.1) return 1;
    vac::Document doc;
    doc.layers.emplace_back();
    vac::LayerBuilder b(doc, 0);
    vac::Id a = b.keyVertex(0, {0, 0});
    vac::Id c = b.keyVertex(0, {10, 5});
    b.keyOpenEdge(0, a, c, {{0, 0, 1}, {10, 5, 1}});
    vac::Diagnostics diags;
    if (!vac::validate(doc, {}, diags).valid()) return 1;

    vac::ReadResult back;
    vac::Diagnostics readDiags;
#if VAC_CONSUMER_CORE
    const char* name = "core";
    back.document = doc;
#elif VAC_CONSUMER_XML
    const char* name = "xml";
    std::string xml;
    if (!vac::writeXml(doc, xml)) return 1;
    back = vac::readXml(xml, {}, readDiags);
#elif VAC_CONSUMER_BINARY
    const char* name = "binary";
    std::string bytes;
    if (!vac::writeBinary(doc, {}, bytes)) return 1;
    back = vac::readBinary(bytes, {}, readDiags);
#elif VAC_CONSUMER_VPAINT
    const char* name = "vpaint";
    std::string bytes;
    if (!vac::writeVec(doc, {}, bytes)) return 1;
    back = vac::readVec(std::string_view(bytes), {}, readDiags);  // bytes the caller keeps
#elif VAC_CONSUMER_SVGIN
    // An SVG picture becomes a key drawing, and the animation builder makes a VAC of it.
    const char* name = "svgin";
    vac::SvgImport in = vac::readSvgDrawing(
        "<svg xmlns='http://www.w3.org/2000/svg'><line x1='0' y1='0' x2='10' y2='5' stroke='black'/></svg>");
    if (!in.ok() || in.drawing.strokes.size() != 1) return 1;
    vac::AnimationResult anim = vac::buildAnimation({in.drawing});
    if (!anim.ok() || anim.layer.keyEdges.size() != 1) return 1;
    back.document.layers.push_back(anim.layer);
    doc = back.document;
#elif VAC_CONSUMER_IO
    const char* name = "io";
    std::string bytes;
    vac::WriteOptions options;
    options.format = vac::Format::Binary;
    if (!vac::encodeDocument(doc, options, bytes)) return 1;
    back = vac::readDocument(std::string_view(bytes), {}, readDiags);  // read where the bytes lie
#endif
    if (!back.ok() || readDiags.hasErrors() || back.document.cellCount() != doc.cellCount() ||
        !vac::validate(back.document, {}, readDiags).valid()) {
        std::printf("%s: FAILED\n", name);
        return 1;
    }
    std::printf("%s: ok\n", name);
    return 0;
}
