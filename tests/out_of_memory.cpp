// SPDX-License-Identifier: MIT
// The out-of-memory contract of vac/vac.hpp (spec 12.6), proved with a failing allocator:
// every call below is run again and again, the Nth allocation failing on run N (N = 1, 2, ...), until a
// run needs fewer than N allocations. Each run must end in one of two ways: std::bad_alloc
// out of the call, or the result of a run without failures. In both cases nothing leaks
// (every allocation made during the run is freed once its objects are gone), the inputs are
// unchanged, the outputs are destructible and reusable, and the next call gives the normal
// result again. Its own executable, since it replaces the global operator new and delete.
//
// Usage: vac_out_of_memory FILE.vac (a small valid document with inbetween cells).
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iterator>
#include <new>
#include <sstream>
#include <string>

#include "vac/vac.hpp"

namespace {

// Allocations left before the one that fails; negative: none fails.
std::atomic<long> gCountdown{-1};
std::atomic<bool> gFailed{false};  // an allocation failed during this run
std::atomic<long> gLive{0};        // allocations not yet freed

void* allocate(std::size_t n, bool nothrow) {
    if (gCountdown.load(std::memory_order_relaxed) >= 0 && gCountdown.fetch_sub(1) == 0) {
        gFailed = true;
        if (nothrow) return nullptr;
        throw std::bad_alloc();
    }
    void* p = std::malloc(n ? n : 1);
    if (!p) {
        if (nothrow) return nullptr;
        throw std::bad_alloc();
    }
    gLive.fetch_add(1, std::memory_order_relaxed);
    return p;
}

void release(void* p) noexcept {
    if (!p) return;
    gLive.fetch_sub(1, std::memory_order_relaxed);
    std::free(p);
}

}  // namespace

void* operator new(std::size_t n) { return allocate(n, false); }
void* operator new[](std::size_t n) { return allocate(n, false); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return allocate(n, true); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return allocate(n, true); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { release(p); }

namespace {

int gFailures = 0;

void check(bool ok, const std::string& what) {
    if (ok) return;
    ++gFailures;
    if (gFailures <= 400) std::fprintf(stderr, "FAIL: %s\n", what.c_str());
}

// One call under test: runs it, and returns "" when its outcome is the normal one (the
// result of a run without failures), else what differs. Throwing std::bad_alloc is left to
// the caller. Every object the call writes to lives inside the function, so that the leak
// count is taken after they are gone; `inputsUnchanged` then checks what it only read.
struct Case {
    const char* name;
    std::function<std::string()> run;
};

// Runs one case with allocation N failing for N = 1, 2, ... Returns the runs made.
long exercise(const Case& c) {
    const std::string normal = c.run();  // also builds what libvac keeps once for all
    check(normal.empty(), std::string(c.name) + ": the run without failures: " + normal);
    for (long n = 0;; ++n) {
        const long live = gLive.load();
        gFailed = false;
        gCountdown = n;
        bool threw = false;
        std::string outcome;
        try {
            outcome = c.run();
        } catch (const std::bad_alloc&) {
            threw = true;
        } catch (const std::exception& e) {
            outcome = std::string("threw ") + e.what();
        }
        gCountdown = -1;
        const long leaked = gLive.load() - live - (outcome.capacity() > std::string().capacity() ? 1 : 0);
        const std::string at = std::string(c.name) + " failing allocation " + std::to_string(n + 1);
        if (!gFailed) {
            check(!threw && outcome.empty(), at + ": a run without failures differs: " + outcome);
            return n + 1;
        }
        check(threw || outcome.empty(), at + ": neither std::bad_alloc nor the normal result: " + outcome);
        check(leaked == 0, at + ": " + std::to_string(leaked) + " allocations leaked");
        const std::string again = c.run();
        check(again.empty(), at + ": the next call differs: " + again);
        if (n > 1000000) {
            check(false, at + ": no end");
            return n;
        }
    }
}

std::string readAll(const char* path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// After a failure the sink must still take and keep diagnostics.
std::string sinkUsable(vac::Diagnostics& diags) {
    diags.clear();
    diags.report(vac::Code::IoError, "still usable");
    return diags.items().size() == 1 ? "" : "the sink no longer works";
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s FILE.vac\n", argv[0]);
        return 2;
    }
    const std::string xml = readAll(argv[1]);
    vac::Diagnostics readDiags;
    vac::ReadResult read = vac::readXml(xml, {}, readDiags);
    if (!read.ok() || readDiags.hasErrors() || read.document.layers.empty()) {
        std::fprintf(stderr, "%s: not a valid document\n", argv[1]);
        return 2;
    }
    const vac::Document doc = read.document;
    const vac::Document docCopy = doc;
    std::string binary;
    if (!vac::writeBinary(doc, {}, binary).ok()) return 2;
    const std::string xmlCopy = xml, binaryCopy = binary;
    const double t = doc.playback ? 0.5 * (doc.playback->start + doc.playback->end) : 0.0;
    const vac::SliceResult reference = vac::slice(doc, t);
    vac::WriteOptions vecOptions;
    vecOptions.lossy = true;
    std::string referenceXml, referenceSvg, referenceText, referenceJson, referenceVec;
    if (!reference.ok() || !vac::writeXml(doc, referenceXml).ok() ||
        !vac::renderSvg(reference.document, {}, referenceSvg).ok() ||
        !vac::sliceText(reference.document, t, referenceText).ok() ||
        !vac::sliceJson(reference.document, t, referenceJson).ok() ||
        !vac::writeVec(doc, vecOptions, referenceVec).ok())
        return 2;
    const std::size_t readCount = readDiags.items().size();
    if (!sinkUsable(readDiags).empty()) return 2;  // also builds the code table libvac keeps for good

    // What a reader must give: the reference document and diagnostics, or bad_alloc with a
    // sink that stays usable.
    auto readCase = [&](auto reader) {
        return [&, reader]() -> std::string {
            vac::Diagnostics diags;
            std::string why;
            try {
                vac::ReadResult r = reader(diags);
                if (!r.ok()) why = std::string("status ") + vac::readStatusName(r.status);
                else if (r.document != doc) why = "another document";
                else if (diags.items().size() != readCount) why = "other diagnostics";
            } catch (const std::bad_alloc&) {
                std::string usable = sinkUsable(diags);
                if (!usable.empty()) return usable;
                throw;
            }
            return why;
        };
    };
    // What a writer must give: the reference bytes (after what the output held, for the
    // writers that append), or bad_alloc with the output as `onThrow` says: what it held
    // before for the writers that append, empty for those that replace it (writeBinary,
    // writeVec); never
    // part of a document.
    auto writeCase = [&](std::string expected, std::string onThrow, auto writer) {
        return [&, expected, onThrow, writer]() -> std::string {
            std::string out = "prefix";
            try {
                vac::WriteResult w = writer(out);
                if (!w.ok()) return "refused: " + w.message();
                return out == expected ? "" : "other bytes";
            } catch (const std::bad_alloc&) {
                if (out != onThrow)
                    return "bad_alloc left the output changed: " + std::to_string(out.size()) + " bytes";
                throw;
            }
        };
    };
    auto validateCase = [&](unsigned threads) {
        return [&, threads]() -> std::string {
            vac::Diagnostics diags;
            vac::ValidateOptions options;
            options.threads = threads;
            try {
                vac::ValidateSummary s = vac::validate(doc, options, diags, &read.sourceMap);
                return s.valid() && s.warnings == 0 ? "" : "another verdict";
            } catch (const std::bad_alloc&) {
                std::string usable = sinkUsable(diags);
                if (!usable.empty()) return usable;
                throw;
            }
        };
    };

    const Case cases[] = {
        {"readXml", readCase([&](vac::Diagnostics& d) { return vac::readXml(xml, {}, d); })},
        {"readXml(buffer)",
         readCase([&](vac::Diagnostics& d) { return vac::readXml(std::vector<char>(xml.begin(), xml.end()), {}, d); })},
        {"readBinary", readCase([&](vac::Diagnostics& d) { return vac::readBinary(binary, {}, d); })},
        {"writeXml",
         writeCase("prefix" + referenceXml, "prefix", [&](std::string& out) { return vac::writeXml(doc, out); })},
        {"writeBinary", writeCase(binary, "", [&](std::string& out) { return vac::writeBinary(doc, {}, out); })},
        {"writeBinary(compressed)",
         writeCase("", "",
                   [&](std::string& out) {
                       vac::WriteOptions o;
                       o.compress = true;
                       vac::WriteResult w = vac::writeBinary(doc, o, out);
                       if (w.ok()) out.clear();  // the bytes are checked by readBinary; here only the outcome
                       return w;
                   })},
        {"writeVec(lossy)",
         writeCase(referenceVec, "", [&](std::string& out) { return vac::writeVec(doc, vecOptions, out); })},
        {"validate", validateCase(1)},
        {"validate(threads=2)", validateCase(2)},
        {"validate(threads=3)", validateCase(3)},
        {"slice",
         [&]() -> std::string {
             vac::SliceResult s = vac::slice(doc, t);
             if (!s.ok()) return "cells left out";
             return s.document == reference.document && s.sources == reference.sources ? "" : "another slice";
         }},
        {"sliceText", writeCase("prefix" + referenceText, "prefix",
                                [&](std::string& out) { return vac::sliceText(reference.document, t, out); })},
        {"sliceJson", writeCase("prefix" + referenceJson, "prefix",
                                [&](std::string& out) { return vac::sliceJson(reference.document, t, out); })},
        {"renderSvg", writeCase("prefix" + referenceSvg, "prefix",
                                [&](std::string& out) { return vac::renderSvg(reference.document, {}, out); })},
    };
    long runs = 0;
    for (const Case& c : cases) {
        long n = exercise(c);
        runs += n;
        std::printf("%-24s %6ld allocations\n", c.name, n - 1);
        check(n > 1, std::string(c.name) + ": allocates nothing (the test would prove nothing)");
    }
    check(doc == docCopy, "the document was changed");
    check(xml == xmlCopy && binary == binaryCopy, "the input bytes were changed");
    std::printf("%ld runs, %d failures\n", runs, gFailures);
    return gFailures == 0 ? 0 : 1;
}
