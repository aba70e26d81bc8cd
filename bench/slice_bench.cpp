// SPDX-License-Identifier: MIT
// Slice cost per alive cell, and how it grows with the length of an animation when the number
// of cells alive at once stays the same (spec/evaluation.md 6.18).
//
// The generated layer has `tracks` independent shapes; each is keyed every frame for `keys`
// frames: per key time two key vertices, a key open edge (a 100-unit segment) and a key
// closed edge (a 16-gon of radius 20); between two key times two inbetween vertices, an
// inbetween open edge and an inbetween closed edge. One inbetween face per track lives through
// the whole animation, bounded by an animated cycle of 2 * keys - 1 nodes (the closed edges,
// key and inbetween, linked before/after), with key faces at the first and last key. At a time
// between keys 5 cells per track are alive whatever the length; the face's cycle grows with it.
#include <benchmark/benchmark.h>

#include <cmath>

#include "vac/builder.hpp"
#include "vac/gen.hpp"
#include "vac/render.hpp"
#include "vac/slice.hpp"

namespace {

using namespace vac;

constexpr int kTracks = 20;
constexpr double kPi = 3.14159265358979323846;

std::vector<Sample> segment(double x, double y) {
    std::vector<Sample> c;
    for (int i = 0; i <= 20; ++i) c.push_back(Sample{x + 5.0 * i, y, 2});
    return c;
}

std::vector<Sample> ring(double x, double y) {
    std::vector<Sample> c;
    for (int i = 0; i < 16; ++i) c.push_back(Sample{x + 20 * std::cos(i * kPi / 8), y + 20 * std::sin(i * kPi / 8), 2});
    c.push_back(c.front());
    return c;
}

Document generate(int keys) {
    Document doc;
    doc.layers.emplace_back();
    Layer& l = doc.layers.back();
    LayerBuilder b(l);
    struct Key {
        Id a, c, e, ring;
    };
    std::vector<Key> prev(kTracks);
    std::vector<AnimatedCycle> cycles(kTracks);
    std::vector<Id> firstFace(kTracks);
    for (int k = 0; k < keys; ++k) {
        for (int tr = 0; tr < kTracks; ++tr) {
            double x = 10.0 * (k % 7) + 150.0 * (tr % 5), y = 60.0 * (tr / 5) + 5.0 * (k % 3);
            Key now;
            now.a = b.keyVertex(k, {x, y});
            now.c = b.keyVertex(k, {x + 100, y});
            now.e = b.keyOpenEdge(k, now.a, now.c, segment(x, y));
            now.ring = b.keyClosedEdge(k, ring(x + 50, y + 30));
            if (k == 0) firstFace[tr] = b.keyFace(k, {halfedgeCycle({forward(now.ring)})});
            auto& nodes = cycles[tr].nodes;
            if (k > 0) {
                const Key& p = prev[tr];
                Id va = b.inbetweenVertex(p.a, now.a), vc = b.inbetweenVertex(p.c, now.c);
                b.inbetweenOpenEdge(halfedgePath({forward(p.e)}), halfedgePath({forward(now.e)}), {{va}}, {{vc}});
                Id ce = b.inbetweenClosedEdge(halfedgeCycle({forward(p.ring)}), halfedgeCycle({forward(now.ring)}));
                // Labels: inbetween node of gap k is 2k - 1, key node of key k is 2k.
                NodeLabel me = static_cast<NodeLabel>(2 * k - 1);
                NodeLabel before = k == 1 ? kNullLabel : me - 1, after = k == keys - 1 ? kNullLabel : me + 1;
                nodes.push_back({me, ce, Orientation::Forward, me, me, before, after});
                if (k < keys - 1) nodes.push_back({me + 1, now.ring, Orientation::Forward, me + 1, me + 1, me, me + 2});
            }
            if (k == keys - 1) {
                Id last = b.keyFace(k, {halfedgeCycle({forward(now.ring)})});
                b.inbetweenFace({firstFace[tr]}, {last}, {cycles[tr]});
            }
            prev[tr] = now;
        }
    }
    return doc;
}

// Slices at times between keys, spread over the whole animation.
void BM_Slice(benchmark::State& state) {
    int keys = static_cast<int>(state.range(0));
    Document doc = generate(keys);
    DocumentEvaluator ev(doc);
    std::size_t alive = 0, k = 0;
    for (auto _ : state) {
        double t = static_cast<double>((k++ * 7919) % static_cast<std::size_t>(keys - 1)) + 0.37;
        SliceResult s = ev.slice(t);
        alive = s.document.layers[0].order.size();
        if (!s.ok() || alive != 5 * kTracks) {
            state.SkipWithError("the generated animation does not slice as designed");
            break;
        }
        benchmark::DoNotOptimize(s);
    }
    state.counters["cells"] = static_cast<double>(doc.cellCount());
    state.counters["alive"] = static_cast<double>(alive);
    state.counters["s_per_alive_cell"] = benchmark::Counter(
        static_cast<double>(alive), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Slice)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

// The interval-index query alone, against the O(n) scan of query.hpp.
void BM_CellsAtIndex(benchmark::State& state) {
    int keys = static_cast<int>(state.range(0));
    Document doc = generate(keys);
    Evaluator ev(doc.layers[0]);
    std::size_t k = 0;
    for (auto _ : state) {
        double t = static_cast<double>((k++ * 7919) % static_cast<std::size_t>(keys - 1)) + 0.37;
        benchmark::DoNotOptimize(ev.cellsAt(t));
    }
    state.counters["cells"] = static_cast<double>(doc.cellCount());
}
BENCHMARK(BM_CellsAtIndex)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

void BM_CellsAtScan(benchmark::State& state) {
    int keys = static_cast<int>(state.range(0));
    Document doc = generate(keys);
    IdIndex index(doc.layers[0]);
    std::size_t k = 0;
    for (auto _ : state) {
        double t = static_cast<double>((k++ * 7919) % static_cast<std::size_t>(keys - 1)) + 0.37;
        benchmark::DoNotOptimize(cellsAt(doc.layers[0], index, t));
    }
    state.counters["cells"] = static_cast<double>(doc.cellCount());
}
BENCHMARK(BM_CellsAtScan)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

// Building the evaluator (once per layer).
void BM_EvaluatorBuild(benchmark::State& state) {
    Document doc = generate(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        Evaluator ev(doc.layers[0]);
        benchmark::DoNotOptimize(ev.keyTimes().size());
    }
    state.counters["cells"] = static_cast<double>(doc.cellCount());
    state.counters["s_per_cell"] =
        benchmark::Counter(static_cast<double>(doc.cellCount()),
                           benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_EvaluatorBuild)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

// A player's work: every frame of a 43-frame animation of about 2 000 cells (the size of
// VPaint's hullabaloo example), generated with every unit alive over the whole playback. The
// bare slices and the drawables (slices plus stroke outlines and face rings) in the same run.
Document playbackDocument() {
    GenOptions o;
    o.preset = GenPreset::Huge;
    o.keys = 8;  // key times 0, 6, ..., 42: playback 0..42
    o.strokes = 50;
    o.faces = 12;
    o.events = 12;
    return generateDocument(o).document;
}

void BM_Playback43Slices(benchmark::State& state) {
    Document doc = playbackDocument();
    DocumentEvaluator ev(doc);
    std::size_t frames = 0;
    for (auto _ : state) {
        frames = 0;
        for (double t = doc.playback->start; t <= doc.playback->end; ++t, ++frames) {
            SliceResult s = ev.slice(t);
            benchmark::DoNotOptimize(s);
        }
    }
    state.counters["cells"] = static_cast<double>(doc.cellCount());
    state.counters["frames"] = static_cast<double>(frames);
}
BENCHMARK(BM_Playback43Slices)->Unit(benchmark::kMillisecond);

void BM_Playback43Drawables(benchmark::State& state) {
    Document doc = playbackDocument();
    FrameBuilder builder(doc);
    std::vector<double> times = builder.playbackTimes();
    Frame f;
    std::size_t drawables = 0;
    for (auto _ : state) {
        drawables = 0;
        for (double t : times) {
            builder.frameAt(t, f);
            drawables += f.drawables.size();
        }
        benchmark::DoNotOptimize(f);
    }
    state.counters["cells"] = static_cast<double>(doc.cellCount());
    state.counters["frames"] = static_cast<double>(times.size());
    state.counters["drawables"] = static_cast<double>(drawables);
}
BENCHMARK(BM_Playback43Drawables)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
