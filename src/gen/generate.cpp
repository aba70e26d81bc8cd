// SPDX-License-Identifier: MIT
// The generator's driver: hands out events to units, places units in time (the presets),
// and builds one layer of faces (at the back) and strokes (in front).
#include <algorithm>
#include <cmath>
#include <optional>

#include "gen/gen_internal.hpp"

namespace vac {

namespace {

constexpr std::uint64_t kStrokeSalt = 1, kFaceSalt = 2;
constexpr double kAliveUnits = 24.0;  // long preset: about this many units alive at any time
constexpr double kHugeGap = 6.0;      // huge preset: frames between key times

bool isPairEvent(GenEvent e) { return e == GenEvent::Split || e == GenEvent::Merge; }
bool isFaceEvent(GenEvent e) { return e == GenEvent::Hole || e == GenEvent::Shrink; }

/// Events per unit slot (-1 = none). Event e has kind e mod 6; each kind goes to strokes or
/// faces, spread evenly over the slots; a pair event takes two stroke slots.
struct EventPlan {
    std::vector<int> stroke, face;
};

EventPlan planEvents(const GenOptions& o, GenStats& stats) {
    EventPlan plan{std::vector<int>(o.strokes, -1), std::vector<int>(o.faces, -1)};
    if (o.keys < 2) return plan;  // a still image has no events
    std::vector<GenEvent> strokeEvents, faceEvents;
    for (std::uint32_t e = 0; e < o.events; ++e) {
        GenEvent kind = static_cast<GenEvent>(e % kGenEventKinds);
        (isFaceEvent(kind) ? faceEvents : strokeEvents).push_back(kind);
    }
    auto place = [&stats](std::vector<int>& slots, const std::vector<GenEvent>& events) {
        const std::uint64_t n = slots.size();
        std::uint64_t nextFree = 0;
        for (std::size_t j = 0; j < events.size(); ++j) {
            std::uint64_t need = isPairEvent(events[j]) ? 2 : 1;
            std::uint64_t slot = std::max<std::uint64_t>(j * n / events.size(), nextFree);
            if (slot + need > n) continue;  // does not fit: dropped (see GenStats)
            slots[slot] = static_cast<int>(events[j]);
            nextFree = slot + need;
            ++stats.events[static_cast<int>(events[j])];
        }
    };
    place(plan.stroke, strokeEvents);
    place(plan.face, faceEvents);
    return plan;
}

/// Key times of unit `index` of `count`: the huge preset puts every unit on the same times;
/// the long one starts them one after the other over the animation, with uneven gaps.
std::vector<double> unitTimes(const GenOptions& o, gen::Rng& rng, std::uint64_t index, std::uint64_t count) {
    std::vector<double> times(o.keys);
    if (o.preset == GenPreset::Huge) {
        for (std::uint32_t k = 0; k < o.keys; ++k) times[k] = kHugeGap * k;
        return times;
    }
    double meanSpan = std::max(1.0, kHugeGap * (o.keys - 1));
    double duration = std::floor((static_cast<double>(o.strokes) + o.faces) * meanSpan / kAliveUnits);
    double t = std::floor(static_cast<double>(index) * duration / static_cast<double>(count));
    for (std::uint32_t k = 0; k < o.keys; ++k) {
        times[k] = t;
        t += 3.0 + rng.below(7);  // 3 to 9 frames
    }
    return times;
}

std::string describe(const GenOptions& o) {
    return std::string("vac-gen --preset ") + genPresetName(o.preset) + " --strokes " + std::to_string(o.strokes) +
           " --keys " + std::to_string(o.keys) + " --samples " + std::to_string(o.samples) + " --faces " +
           std::to_string(o.faces) + " --events " + std::to_string(o.events) + " --seed " + std::to_string(o.seed);
}

}  // namespace

const char* genPresetName(GenPreset preset) noexcept { return preset == GenPreset::Huge ? "huge" : "long"; }

std::optional<GenPreset> parseGenPreset(std::string_view name) noexcept {
    if (name == "long") return GenPreset::Long;
    if (name == "huge") return GenPreset::Huge;
    return std::nullopt;
}

const char* genEventName(GenEvent event) noexcept {
    switch (event) {
        case GenEvent::Grow: return "grow";
        case GenEvent::Split: return "split";
        case GenEvent::Merge: return "merge";
        case GenEvent::Cut: return "cut";
        case GenEvent::Hole: return "hole";
        case GenEvent::Shrink: return "shrink";
    }
    return "?";
}

std::uint32_t GenStats::placedEvents() const noexcept {
    std::uint32_t n = 0;
    for (std::uint32_t e : events) n += e;
    return n;
}

std::string checkGenOptions(const GenOptions& o) {
    if (o.strokes > GenBounds::maxUnits)
        return "too many strokes (at most " + std::to_string(GenBounds::maxUnits) + ")";
    if (o.faces > GenBounds::maxUnits) return "too many faces (at most " + std::to_string(GenBounds::maxUnits) + ")";
    if (o.keys < 1 || o.keys > GenBounds::maxKeys) return "keys must be 1 to " + std::to_string(GenBounds::maxKeys);
    if (o.samples < 2 || o.samples > GenBounds::maxSamples)
        return "samples must be 2 to " + std::to_string(GenBounds::maxSamples);
    if (o.events > o.strokes + o.faces) return "more events than strokes and faces";
    return {};
}

GenResult generateDocument(const GenOptions& o) {
    GenResult result;
    result.error = checkGenOptions(o);
    if (!result.error.empty()) return result;
    GenStats& stats = result.stats;
    Document& doc = result.document;
    doc.meta.push_back({"generator", describe(o)});
    doc.canvas = Canvas{0.0, 0.0, gen::kCanvasWidth, gen::kCanvasHeight, {}};
    doc.layers.emplace_back();
    Layer& layer = doc.layers.back();
    layer.name = "generated";
    LayerBuilder builder(doc, 0);
    EventPlan events = planEvents(o, stats);
    double end = 0.0;
    auto run = [&](std::uint64_t salt, std::uint64_t index, std::uint64_t count, int event, bool face) {
        gen::Rng rng = gen::unitRng(o.seed, salt, index);
        gen::UnitPlan plan;
        plan.times = unitTimes(o, rng, index, count);
        plan.hasEvent = event >= 0;
        if (plan.hasEvent) plan.event = static_cast<GenEvent>(event);
        end = std::max(end, plan.times.back());
        if (face) gen::addFace(builder, rng, plan, o.samples, stats);
        else gen::addStroke(builder, rng, plan, o.samples, stats);
    };
    for (std::uint32_t i = 0; i < o.faces; ++i) run(kFaceSalt, i, o.faces, events.face[i], true);
    for (std::uint32_t i = 0; i < o.strokes; ++i) {
        int e = events.stroke[i];
        run(kStrokeSalt, i, o.strokes, e, false);
        if (e >= 0 && isPairEvent(static_cast<GenEvent>(e))) ++i;  // the pair is two strokes
    }
    doc.playback = Playback{0.0, end, 24.0, PlayMode::Normal, false, {}};
    stats.cells = doc.cellCount();
    return result;
}

GenOptions scaleGenOptions(const GenOptions& base, std::uint64_t targetBytes,
                           const std::function<std::uint64_t(const Document&)>& measure) {
    const std::uint64_t units = std::uint64_t(base.strokes) + base.faces;
    if (units == 0 || targetBytes == 0) return base;
    // Measure a probe of at most 2000 units with the same proportions, then scale linearly:
    // the size per unit does not depend on the number of units.
    const double probeScale = std::min(1.0, 2000.0 / static_cast<double>(units));
    auto scaled = [](std::uint32_t v, double f) {
        double x = std::floor(static_cast<double>(v) * f + 0.5);
        return static_cast<std::uint32_t>(std::min<double>(x, GenBounds::maxUnits));
    };
    GenOptions probe = base;
    probe.strokes = scaled(base.strokes, probeScale);
    probe.faces = scaled(base.faces, probeScale);
    probe.events = std::min(scaled(base.events, probeScale), probe.strokes + probe.faces);
    if (probe.strokes + probe.faces == 0) probe.strokes = base.strokes ? 1 : 0, probe.faces = base.faces ? 1 : 0;
    GenResult probed = generateDocument(probe);
    if (!probed.ok()) return base;
    const std::uint64_t probeBytes = measure(probed.document);
    if (probeBytes == 0) return base;
    const double f = static_cast<double>(targetBytes) / static_cast<double>(probeBytes);
    GenOptions out = probe;
    out.strokes = scaled(probe.strokes, f);
    out.faces = scaled(probe.faces, f);
    out.events = std::min(scaled(probe.events, f), out.strokes + out.faces);
    return out;
}

}  // namespace vac
