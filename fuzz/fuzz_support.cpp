// SPDX-License-Identifier: MIT
#include "fuzz_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "vac/query.hpp"
#include "vac/validate.hpp"
#include "vac/xml.hpp"

#if __has_include("vac/binary.hpp") && VAC_FUZZ_HAVE_BINARY
#include "vac/binary.hpp"
#define VAC_FUZZ_BINARY 1
#else
#define VAC_FUZZ_BINARY 0
#endif
#if __has_include("vac/slice.hpp")
#include "vac/slice.hpp"
#define VAC_FUZZ_SLICE 1
#else
#define VAC_FUZZ_SLICE 0
#endif

namespace vac::fuzz {

namespace {

std::string dump(const Diagnostics& d) {
    std::string s;
    std::size_t n = 0;
    for (const Diagnostic& x : d.items()) {
        if (++n > 20) {
            s += "  ...\n";
            break;
        }
        s += std::string("  ") + severityName(x.severity) + " " + codeInfo(x.code).name + ": " + x.message;
        if (x.location.line)
            s += " (" + std::to_string(x.location.line) + ":" + std::to_string(x.location.column) + ")";
        s += "\n";
    }
    return s;
}

Diagnostics quietDiagnostics() {
    DiagnosticsOptions o;
    o.maxIssues = 1000;  // bounded memory for the diagnostics we only count
    return Diagnostics(o);
}

ReadResult reread(const std::string& bytes, Diagnostics& d) {
    std::vector<char> buf(bytes.begin(), bytes.end());
    return readDocument(std::move(buf), readOptions(), d);
}

void checkXmlRoundTrip(const Document& doc, bool clean, std::string* xmlOut) {
    std::string xml;
    WriteResult w = writeXml(doc, xml);
    if (!w.ok()) {
        // A refusal (spec 7.11) only for what XML cannot hold: never for a clean document
        // whose order XML lists, and always with nothing written.
        check(!clean, ("writeXml refused a clean document: " + w.message()).c_str());
        check(xml.empty() && !w.diagnostics.empty(), "writeXml refused without a code or wrote bytes");
        return;
    }
    Diagnostics d = quietDiagnostics();
    ReadResult back = reread(xml, d);
    // Whatever the reader accepted (status Ok), the writer must turn into well-formed .vac.
    check(back.ok(), "written XML does not read back (status not Ok)", &d);
    if (clean) {
        check(!d.hasErrors(), "written XML of a clean document reads back with errors", &d);
        check(back.document == doc, "XML round trip changed the document");
        std::string again;
        check(writeXml(back.document, again).ok() && again == xml, "canonical XML writer is not idempotent");
    }
    if (xmlOut) *xmlOut = std::move(xml);
}

#if VAC_FUZZ_BINARY
void checkBinaryRoundTrip(const Document& doc, bool clean, const std::string* xml) {
    for (bool compress : {false, true}) {
        WriteOptions wo;
        wo.compress = compress;
        std::string bin;
        WriteResult wrote = writeBinary(doc, wo, bin);
        if (!wrote) {
            check(!clean, ("writeBinary refused a clean document: " + wrote.message()).c_str());
            continue;
        }
        Diagnostics d = quietDiagnostics();
        ReadResult back = reread(bin, d);
        check(back.ok(), "written binary does not read back (status not Ok)", &d);
        if (clean) {
            check(!d.hasErrors(), "written binary of a clean document reads back with errors", &d);
            check(back.document == doc, compress ? "compressed binary round trip changed the document"
                                                 : "binary round trip changed the document");
            std::string again;
            if (xml)
                check(writeXml(back.document, again).ok() && again == *xml, "XML -> binary -> XML changed the bytes");
        }
    }
}
#endif

#if VAC_FUZZ_SLICE
// The evaluator may only fail on a document the validator accepts once the validator checks
// everything the evaluator relies on (topology, time, animated cycles: issue 3). Before that
// lands, a "valid" document can still be unevaluable, so the check would blame the wrong part.
bool fullValidator() {
    static const bool full = findCode("CYCLE_ORBIT").has_value() && findCode("CYCLE_NOT_CHAINED").has_value();
    return full;
}

// Times to slice at: every key time (up to a budget), just before and after each, the ends
// of the range, and one odd time inside it.
std::vector<double> sliceTimes(const DocumentEvaluator& de) {
    std::vector<double> keys;
    for (std::size_t i = 0; i < de.layerCount(); ++i) {
        const auto& k = de.layer(i).keyTimes();
        keys.insert(keys.end(), k.begin(), k.end());
    }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    constexpr std::size_t kMaxKeys = 4;  // keeps one input's work linear in its size
    if (keys.size() > kMaxKeys) {
        std::vector<double> some;
        for (std::size_t i = 0; i < kMaxKeys; ++i) some.push_back(keys[i * (keys.size() - 1) / (kMaxKeys - 1)]);
        keys = some;
    }
    std::vector<double> times;
    for (double k : keys) {
        times.push_back(k);
        times.push_back(std::nextafter(k, -INFINITY));
        times.push_back(std::nextafter(k, INFINITY));
    }
    if (!keys.empty()) {
        double lo = keys.front(), hi = keys.back();
        times.push_back(lo + 0.1337 * (hi - lo));
        times.push_back(lo + (hi - lo) / 3.0);
    } else {
        times.push_back(0.1337);
    }
    return times;
}

void checkSlices(const Document& doc, bool valid) {
    EvalOptions eo;
    eo.maxSamples = 4096;  // the fuzzer looks for crashes, not for the finest sampling
    DocumentEvaluator de(doc, eo);
    bool strict = valid && fullValidator();
    for (double t : sliceTimes(de)) {
        if (!std::isfinite(t)) continue;
        SliceResult s = de.slice(t);
        check(s.sources.size() == s.document.layers.size(), "slice: sources do not match the layers");
        for (std::size_t l = 0; l < s.document.layers.size(); ++l)
            check(s.sources[l].size() == s.document.layers[l].order.size(), "slice: sources do not match the cells");
        // Valid input or not, a slice holds only finite key cells (spec 6.12): its text is writable.
        std::string text;
        WriteResult wt = sliceText(s.document, t, text);
        check(wt.ok(), ("the slice holds what its text cannot: " + wt.message()).c_str());
        if (!strict) continue;
        if (!s.ok()) {
            const SliceSkip& k = s.skipped.front();
            fail("slice of a valid document left out cell " + std::to_string(k.cell) + " (" + evalErrorName(k.error) +
                 ") at t=" + std::to_string(t));
        }
        // Evaluated geometry may miss the tolerance of 5.4 by rounding: structure, topology
        // and time must hold, so the geometry checks stay off here.
        Diagnostics ds = quietDiagnostics();
        ValidateOptions noGeometry;
        noGeometry.geometry = false;
        check(validate(s.document, noGeometry, ds).valid(), "the slice of a valid document does not validate", &ds);
        checkXmlRoundTrip(s.document, true, nullptr);
    }
}
#endif

}  // namespace

ReadOptions readOptions() {
    ReadOptions o;
    o.limits.maxBytes = 64u << 20;
    return o;
}

void fail(const std::string& what, const Diagnostics* diags) {
    std::fprintf(stderr, "\n*** libvac fuzz invariant broken: %s\n", what.c_str());
    if (diags) std::fprintf(stderr, "%s", dump(*diags).c_str());
    std::fflush(stderr);
    std::abort();
}

bool readClean(const ReadResult& r, const Diagnostics& d) { return r.ok() && !d.hasErrors(); }

// XML lists cells in document order, so it holds only depth orders that name every cell
// once; a binary file (or code) can hold any order, which the validator reports
// (BAD_DEPTH_ORDER) and the XML writer refuses (UNWRITABLE_DEPTH_ORDER, spec 7.11).
bool xmlHoldsOrder(const Document& doc) {
    for (const Layer& l : doc.layers)
        if (depthOrderProblem(l) != DepthOrderProblem::None) return false;
    return true;
}

void checkDocument(const ReadResult& r, bool clean) {
    if (!r.ok()) return;
    const Document& doc = r.document;
    Diagnostics vd = quietDiagnostics();
    ValidateSummary vs = validate(doc, ValidateOptions{}, vd, &r.sourceMap);
    check(vs.errors == 0 || vd.hasErrors(), "validate() counted errors it did not report", &vd);
    bool valid = clean && vs.valid();
#if VAC_FUZZ_SLICE
    checkSlices(doc, valid);
#else
    (void)valid;
#endif
    std::string xml;
    bool xmlHolds = clean && xmlHoldsOrder(doc);
    checkXmlRoundTrip(doc, xmlHolds, &xml);
#if VAC_FUZZ_BINARY
    checkBinaryRoundTrip(doc, clean, xmlHolds ? &xml : nullptr);
#endif
}

void checkRoundTrip(const Document& doc) {
    std::string xml;
    bool xmlHolds = xmlHoldsOrder(doc);
    checkXmlRoundTrip(doc, xmlHolds, &xml);
#if VAC_FUZZ_BINARY
    checkBinaryRoundTrip(doc, true, xmlHolds ? &xml : nullptr);
#endif
}

}  // namespace vac::fuzz
