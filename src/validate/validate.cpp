// SPDX-License-Identifier: MIT
// The validator's driver: document-level checks, then each rule family per layer, on the
// threads ValidateOptions::threads asks for.
#include <cmath>
#include <memory>
#include <optional>
#include <thread>

#include "eval/engine.hpp"
#include "util/number.hpp"
#include "vac/eval.hpp"
#include "validate/context.hpp"
#include "validate/workers.hpp"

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

// With the automatic thread count, layers smaller than this are checked in the calling
// thread: below it, waking the threads for each step costs about as much as they save.
constexpr std::size_t kAutomaticMinCells = 16384;

unsigned threadCount(const ValidateOptions& options) {
    if (options.threads != 0) return options.threads;
    unsigned cores = std::thread::hardware_concurrency();
    return cores ? cores : 1;
}

}  // namespace

ValidateSummary validate(const Document& doc, const ValidateOptions& options, Diagnostics& diags,
                         const SourceMap* sourceMap) {
    std::uint64_t errors0 = diags.count(Severity::Error) + diags.count(Severity::Fatal);
    if (!sourceMap) documentChecks(doc, diags);  // else the reader did, with locations
    const unsigned threads = threadCount(options);
    std::optional<detail::Workers> workers;  // started for the first layer that uses them
    for (std::size_t i = 0; i < doc.layers.size(); ++i) {
        detail::Workers* w = nullptr;
        if (threads > 1 && (options.threads != 0 || doc.layers[i].cellCount() >= kAutomaticMinCells)) {
            if (!workers) workers.emplace(threads);
            w = &*workers;
        }
        detail::LayerContext ctx(doc, static_cast<int>(i), options, diags, sourceMap, w);
        if (!detail::checkDepthOrder(ctx)) continue;
        detail::checkStructure(ctx);
        detail::checkCells(ctx);
        detail::checkAnimatedCycles(ctx);
        ctx.topologyChecked = true;
        if (!options.geometry) continue;
        // The evaluated tier's evaluator is built on one thread while the others check the
        // static geometry.
        std::unique_ptr<EvalEngine> evaluator;
        detail::checkGeometry(ctx, [&] { evaluator = detail::evaluatedTierEvaluator(ctx); });
        if (evaluator) detail::checkEvaluatedGeometry(ctx, evaluator.get());
    }
    ValidateSummary s;
    s.errors = diags.count(Severity::Error) + diags.count(Severity::Fatal);
    s.warnings = diags.count(Severity::Warning);
    s.readerErrors = errors0;
    return s;
}

}  // namespace vac
