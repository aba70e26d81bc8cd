// SPDX-License-Identifier: MIT
#include "vac/report.hpp"

#include <algorithm>
#include <cmath>

#include "util/number.hpp"
#include "util/utf8.hpp"
#include "vac/query.hpp"
#include "vac/version.hpp"

namespace vac {

Statistics computeStatistics(const Document& doc) {
    Statistics s;
    s.layers = doc.layers.size();
    for (const Layer& l : doc.layers) {
        for (CellRef r : l.order)
            if (l.contains(r)) ++s.cells[static_cast<std::size_t>(l.typeOf(r))];
        for (const KeyEdge& e : l.keyEdges) s.samples += e.curve.size();
        for (const InbetweenFace& f : l.inbetweenFaces)
            for (const AnimatedCycle& c : f.cycles) s.animatedCycleNodes += c.nodes.size();
        std::vector<double> t = keyTimes(l);
        s.keyTimes.insert(s.keyTimes.end(), t.begin(), t.end());
    }
    std::sort(s.keyTimes.begin(), s.keyTimes.end());
    s.keyTimes.erase(std::unique(s.keyTimes.begin(), s.keyTimes.end()), s.keyTimes.end());
    if (!s.keyTimes.empty()) {
        s.firstTime = s.keyTimes.front();
        s.lastTime = s.keyTimes.back();
    }
    return s;
}

static std::string number(double v) {
    std::string s;
    if (std::isfinite(v)) detail::appendNumber(s, v);
    else s = "null";
    return s;
}

std::string formatDiagnostic(const std::string& file, const Diagnostic& d) {
    std::string s = detail::reportText(file);
    if (d.location.line) {
        s += ':' + std::to_string(d.location.line) + ':' + std::to_string(d.location.column);
    } else if (d.location.offset != kNoOffset) {
        s += ":@" + std::to_string(d.location.offset);  // byte offset (binary input)
    }
    s += ": ";
    s += severityName(d.severity);
    s += ' ';
    s += codeInfo(d.code).name;
    s += ": ";
    s += d.message;
    std::string extra;
    if (d.layer > 0) extra += "layer " + std::to_string(d.layer);
    if (!d.cells.empty()) {
        if (!extra.empty()) extra += ", ";
        extra += "cell " + std::to_string(d.cells.front());
    }
    if (d.time) {
        if (!extra.empty()) extra += ", ";
        extra += "t=" + number(*d.time);
    }
    if (!extra.empty()) s += " (" + extra + ")";
    if (d.count > 1) s += " [x" + std::to_string(d.count) + "]";
    return s;
}

std::string reportText(std::string_view s) { return detail::reportText(s); }

std::string jsonString(const std::string& in) {
    static const char hex[] = "0123456789ABCDEF";
    std::string s = "\"";
    const auto* p = reinterpret_cast<const unsigned char*>(in.data());
    const auto* end = p + in.size();
    for (; p < end; ++p) {
        unsigned char c = *p;
        if (c >= 0x80) {
            // Not UTF-8: the text \xNN (spec 9.6), so that the report is still JSON.
            std::size_t n = detail::utf8SequenceLength(p, end);
            if (n == 0) {
                s += "\\\\x";
                s += hex[c >> 4];
                s += hex[c & 15];
            } else {
                s.append(reinterpret_cast<const char*>(p), n);
                p += n - 1;
            }
            continue;
        }
        switch (c) {
            case '"': s += "\\\""; break;
            case '\\': s += "\\\\"; break;
            case '\n': s += "\\n"; break;
            case '\r': s += "\\r"; break;
            case '\t': s += "\\t"; break;
            default:
                if (c < 0x20) {
                    s += "\\u00";
                    s += hex[c >> 4];
                    s += hex[c & 15];
                } else {
                    s += static_cast<char>(c);
                }
        }
    }
    return s + "\"";
}

std::string reportJson(const std::vector<FileReport>& files) {
    static const char* const typeNames[8] = {
        "key-vertex",       "key-open-edge",       "key-closed-edge",       "key-face",
        "inbetween-vertex", "inbetween-open-edge", "inbetween-closed-edge", "inbetween-face"};
    std::string j =
        "{\n  \"validator\": \"libvac " VAC_VERSION_STRING "\",\n  \"formatVersion\": \"1.0\",\n  \"files\": [";
    for (std::size_t fi = 0; fi < files.size(); ++fi) {
        const FileReport& f = files[fi];
        const Diagnostics& d = *f.diagnostics;
        j += fi ? ",\n    {" : "\n    {";
        j += "\n      \"file\": " + jsonString(f.file);
        j += ",\n      \"format\": " + jsonString(f.format);
        j += ",\n      \"readable\": " + std::string(f.readable ? "true" : "false");
        j += ",\n      \"valid\": " + std::string(f.readable && !d.hasErrors() ? "true" : "false");
        j += ",\n      \"counts\": {\"fatal\": " + std::to_string(d.count(Severity::Fatal)) +
             ", \"error\": " + std::to_string(d.count(Severity::Error)) +
             ", \"warning\": " + std::to_string(d.count(Severity::Warning)) +
             ", \"info\": " + std::to_string(d.count(Severity::Info)) + "}";
        j += ",\n      \"truncated\": " + std::string(d.truncated() ? "true" : "false");
        j += ",\n      \"issues\": [";
        for (std::size_t i = 0; i < d.items().size(); ++i) {
            const Diagnostic& x = d.items()[i];
            j += i ? ",\n        {" : "\n        {";
            j += "\"code\": " + jsonString(codeInfo(x.code).name);
            j += ", \"severity\": " + jsonString(severityName(x.severity));
            j += ", \"message\": " + jsonString(x.message);
            j += ", \"location\": {";
            std::string loc;
            if (x.location.offset != kNoOffset) loc += "\"offset\": " + std::to_string(x.location.offset);
            if (x.location.line) {
                if (!loc.empty()) loc += ", ";
                loc += "\"line\": " + std::to_string(x.location.line) +
                       ", \"column\": " + std::to_string(x.location.column);
            }
            if (!x.location.path.empty()) {
                if (!loc.empty()) loc += ", ";
                loc += "\"path\": " + jsonString(x.location.path);
            }
            j += loc + "}";
            if (x.layer >= 0) j += ", \"layer\": " + std::to_string(x.layer);
            j += ", \"cells\": [";
            for (std::size_t c = 0; c < x.cells.size(); ++c) j += (c ? ", " : "") + std::to_string(x.cells[c]);
            j += "]";
            if (x.time) j += ", \"time\": " + number(*x.time);
            j += ", \"count\": " + std::to_string(x.count) + "}";
        }
        j += d.items().empty() ? "]" : "\n      ]";
        if (f.statistics) {
            const Statistics& s = *f.statistics;
            j += ",\n      \"statistics\": {\"layers\": " + std::to_string(s.layers) + ", \"cells\": {";
            for (int t = 0; t < 8; ++t)
                j += std::string(t ? ", " : "") + "\"" + typeNames[t] + "\": " + std::to_string(s.cells[t]);
            j += "}, \"samples\": " + std::to_string(s.samples);
            j += ", \"animatedCycleNodes\": " + std::to_string(s.animatedCycleNodes);
            j += ", \"timeSpan\": ";
            j += s.firstTime ? "[" + number(*s.firstTime) + ", " + number(*s.lastTime) + "]" : "null";
            j += ", \"keyTimes\": [";
            for (std::size_t k = 0; k < s.keyTimes.size(); ++k) j += (k ? ", " : "") + number(s.keyTimes[k]);
            j += "]}";
        }
        j += "\n    }";
    }
    j += files.empty() ? "]\n}\n" : "\n  ]\n}\n";
    return j;
}

}  // namespace vac
