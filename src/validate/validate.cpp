// SPDX-License-Identifier: MIT
// The validator's driver: document-level checks, then each rule family per layer.
#include <cmath>

#include "util/number.hpp"
#include "validate/context.hpp"

namespace vac {

namespace detail {
bool checkDepthOrder(LayerContext& ctx);
}

namespace {

void documentChecks(const Document& doc, Diagnostics& diags) {
    auto bad = [&](const char* what) {
        diags.report(Code::NonFiniteNumber, std::string(what) + " is not a finite number");
    };
    if (doc.playback) {
        if (!std::isfinite(doc.playback->start)) bad("playback start");
        if (!std::isfinite(doc.playback->end)) bad("playback end");
        if (!std::isfinite(doc.playback->fps)) bad("playback fps");
        else if (!(doc.playback->fps > 0)) diags.report(Code::BadValue, "playback fps must be positive");
    }
    if (doc.canvas) {
        const Canvas& c = *doc.canvas;
        if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.width) || !std::isfinite(c.height))
            bad("a canvas coordinate");
        else if (c.width < 0 || c.height < 0)
            diags.report(Code::BadValue, "canvas width and height must not be negative");
    }
    for (const MetaEntry& m : doc.meta)
        if (!detail::isValidXmlString(m.key.data(), m.key.size()) ||
            !detail::isValidXmlString(m.value.data(), m.value.size()))
            diags.report(Code::BadString, "meta entry '" + m.key + "' is not valid UTF-8 XML text");
}

}  // namespace

ValidateSummary validate(const Document& doc, const ValidateOptions& options, Diagnostics& diags,
                         const SourceMap* sourceMap) {
    std::uint64_t errors0 = diags.count(Severity::Error) + diags.count(Severity::Fatal);
    if (!sourceMap) documentChecks(doc, diags);  // else the reader did, with locations
    for (std::size_t i = 0; i < doc.layers.size(); ++i) {
        detail::LayerContext ctx(doc, static_cast<int>(i), options, diags, sourceMap);
        if (!detail::checkDepthOrder(ctx)) continue;
        detail::checkStructure(ctx);
        detail::checkCells(ctx);
        detail::checkAnimatedCycles(ctx);
        ctx.topologyChecked = true;
        if (options.geometry) detail::checkGeometry(ctx);
        detail::checkEvaluatedGeometry(ctx);
    }
    ValidateSummary s;
    s.errors = diags.count(Severity::Error) + diags.count(Severity::Fatal);
    s.warnings = diags.count(Severity::Warning);
    s.readerErrors = errors0;
    return s;
}

}  // namespace vac
