// SPDX-License-Identifier: MIT
// Whether two reads of the same bytes gave the same result: status, document, source map and
// every field of every diagnostic (fuzz_xml and tests/xml_reader_test.cpp compare the reader's
// piece sizes with it).
#pragma once

#include "vac/diagnostics.hpp"
#include "vac/read.hpp"

namespace vac::fuzz {

inline bool sameLocation(const Location& a, const Location& b) {
    return a.offset == b.offset && a.line == b.line && a.column == b.column && a.path == b.path;
}

inline bool sameDiagnostics(const Diagnostics& a, const Diagnostics& b) {
    if (a.items().size() != b.items().size()) return false;
    for (std::size_t i = 0; i < a.items().size(); ++i) {
        const Diagnostic& x = a.items()[i];
        const Diagnostic& y = b.items()[i];
        if (x.code != y.code || x.severity != y.severity || x.message != y.message ||
            !sameLocation(x.location, y.location) || x.layer != y.layer || x.cells != y.cells || x.time != y.time ||
            x.count != y.count)
            return false;
    }
    return true;
}

inline bool sameSourceMap(const SourceMap& a, const SourceMap& b) {
    if (a.layers.size() != b.layers.size() || a.binary != b.binary) return false;
    for (std::size_t i = 0; i < a.layers.size(); ++i) {
        if (a.layers[i].offset != b.layers[i].offset) return false;
        for (CellKind k : kCellKinds)
            if (a.layers[i].cells[k] != b.layers[i].cells[k]) return false;
    }
    return true;
}

/// The reads agree (both diagnostics sinks given in the order of the reads).
inline bool sameRead(const ReadResult& a, const Diagnostics& da, const ReadResult& b, const Diagnostics& db) {
    return a.status == b.status && a.document == b.document && sameSourceMap(a.sourceMap, b.sourceMap) &&
           sameDiagnostics(da, db);
}

}  // namespace vac::fuzz
