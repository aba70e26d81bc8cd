// SPDX-License-Identifier: MIT
// Reading, validating and writing. The Python package (vac/__init__.py) turns failures into
// exceptions; these functions return plain results.
#include <pybind11/stl.h>

#include "state.hpp"
#include "vac/report.hpp"
#include "vac/validate.hpp"

namespace vacpy {

namespace {

// Reader limits by their conformance names (spec 8.1); unknown names are a ValueError.
vac::Limits toLimits(const py::dict& d) {
    vac::Limits l;
    for (auto item : d) {
        std::string name = item.first.cast<std::string>();
        std::uint64_t n = item.second.cast<std::uint64_t>();
        auto narrow = [&](std::uint32_t& field) {
            if (n > UINT32_MAX) throw py::value_error("limit '" + name + "' is too large");
            field = static_cast<std::uint32_t>(n);
        };
        if (name == "bytes") l.maxBytes = n;
        else if (name == "layers") narrow(l.maxLayers);
        else if (name == "cells") l.maxCells = n;
        else if (name == "samples") l.maxSamplesPerCurve = n;
        else if (name == "cycle-length") l.maxListLength = n;
        else if (name == "nodes") l.maxNodesPerCycle = n;
        else if (name == "depth") narrow(l.maxDepth);
        else if (name == "string") l.maxStringBytes = n;
        else if (name == "compression-ratio") l.maxCompressionRatio = n;
        else throw py::value_error("unknown limit '" + name + "'");
    }
    return l;
}

vac::ReadOptions readOptions(bool keepExtras, const py::dict& limits) {
    vac::ReadOptions o;
    o.keepExtras = keepExtras;
    o.limits = toLimits(limits);
    return o;
}

// (document or None, status name, diagnostics)
py::tuple readResult(vac::ReadResult&& r, vac::Format format, vac::Diagnostics& diags) {
    py::list items = diagnosticList(diags.items());
    if (!r.ok()) return py::make_tuple(py::none(), vac::readStatusName(r.status), items);
    auto s = std::make_shared<DocState>();
    s->doc = std::move(r.document);
    s->sourceMap = std::move(r.sourceMap);
    s->fromReader = true;
    s->format = format;
    s->readDiagnostics = diags.items();
    return py::make_tuple(py::cast(StatePtr(std::move(s))), "ok", items);
}

vac::Code toCode(const std::string& name) {
    auto c = vac::findCode(name);
    if (!c) throw py::value_error("unknown diagnostic code '" + name + "'");
    return *c;
}

vac::Format toFormat(const std::string& name) {
    if (name == "xml") return vac::Format::Xml;
    if (name == "binary") return vac::Format::Binary;
    if (name == "vec") return vac::Format::Vec;
    throw py::value_error("unknown encoding '" + name + "' (xml, binary or vec)");
}

vac::WriteOptions writeOptions(const std::string& encoding, bool compress, int level, bool lossy) {
    vac::WriteOptions o;
    o.format = toFormat(encoding);
    o.compress = compress;
    o.level = level;
    o.lossy = lossy;
    if (compress && o.format != vac::Format::Binary) throw py::value_error("compress applies to the binary encoding");
    if (lossy && o.format != vac::Format::Vec) throw py::value_error("lossy applies to the vec encoding");
    if (level < -1 || level > 9) throw py::value_error("level must be -1 (default) or 0..9");
    return o;
}

// (ok, status name, diagnostics, lost)
py::tuple writeResult(const vac::WriteResult& w, std::vector<std::string>& lost) {
    return py::make_tuple(w.ok(), vac::writeStatusName(w.status), diagnosticList(w.diagnostics), lost);
}

}  // namespace

/// The result of vac.validate(): the diagnostics of the reader and the validator.
struct Report {
    vac::Diagnostics diagnostics;
    vac::ValidateSummary summary;
    StatePtr state;
};

void bindIo(py::module_& m) {
    m.def("_read_file", [](const std::string& path, bool keepExtras, const py::dict& limits) {
        vac::ReadOptions o = readOptions(keepExtras, limits);
        vac::Diagnostics diags;
        vac::Format f = vac::Format::Unknown;
        vac::ReadResult r;
        {
            py::gil_scoped_release release;
            r = vac::readDocumentFile(path, o, diags, &f);
        }
        return readResult(std::move(r), f, diags);
    });
    m.def("_read_bytes", [](const py::buffer& data, bool keepExtras, const py::dict& limits) {
        vac::ReadOptions o = readOptions(keepExtras, limits);
        py::buffer_info info = data.request();
        if (info.ndim > 1 && !(info.strides.empty() || info.strides.back() == info.itemsize))
            throw py::type_error("the bytes must be contiguous");
        std::size_t n = static_cast<std::size_t>(info.size * info.itemsize);
        std::vector<char> bytes(static_cast<const char*>(info.ptr), static_cast<const char*>(info.ptr) + n);
        vac::Diagnostics diags;
        vac::Format f = vac::Format::Unknown;
        vac::ReadResult r;
        {
            py::gil_scoped_release release;
            r = vac::readDocument(std::move(bytes), o, diags, &f);
        }
        return readResult(std::move(r), f, diags);
    });

    py::class_<Report>(m, "Report",
                       "What vac.validate() found: a sequence of Diagnostic (the reader's first), with the "
                       "verdict. A plain result: invalid documents give a Report, not an exception.")
        .def_property_readonly(
            "valid", [](const Report& r) { return r.summary.valid(); },
            "No fatal and no error diagnostic (spec 9.5.1).")
        .def_property_readonly(
            "errors", [](const Report& r) { return r.summary.errors; },
            "Fatal and error occurrences, folded and dropped ones included.")
        .def_property_readonly("warnings", [](const Report& r) { return r.summary.warnings; })
        .def_property_readonly(
            "truncated", [](const Report& r) { return r.diagnostics.truncated(); }, "max_issues cut the list short.")
        .def_property_readonly("dropped", [](const Report& r) { return r.diagnostics.dropped(); })
        .def_property_readonly("diagnostics", [](const Report& r) { return diagnosticList(r.diagnostics.items()); })
        .def_property_readonly(
            "codes",
            [](const Report& r) {
                py::set s;
                for (const vac::Diagnostic& d : r.diagnostics.items()) s.add(py::str(vac::codeInfo(d.code).name));
                return s;
            },
            "The set of code names reported.")
        .def("__len__", [](const Report& r) { return r.diagnostics.items().size(); })
        .def("__getitem__",
             [](const Report& r, py::ssize_t i) {
                 py::ssize_t n = static_cast<py::ssize_t>(r.diagnostics.items().size());
                 if (i < 0) i += n;
                 if (i < 0 || i >= n) throw py::index_error("diagnostic index out of range");
                 return r.diagnostics.items()[static_cast<std::size_t>(i)];
             })
        .def("__iter__", [](const Report& r) { return py::iter(diagnosticList(r.diagnostics.items())); })
        .def(
            "json",
            [](const Report& r, const std::string& file) {
                vac::FileReport fr;
                fr.file = file;
                fr.format = vac::formatName(r.state->format);
                fr.readable = true;
                fr.diagnostics = &r.diagnostics;
                {
                    ReadAccess ra(*r.state);
                    fr.statistics = vac::computeStatistics(r.state->doc);
                }
                return vac::reportJson({fr});
            },
            py::arg("file") = "", "The JSON report of vac-validate --format json (spec/report.schema.json).")
        .def("__repr__", [](const Report& r) {
            return std::string("<vac.Report ") + (r.summary.valid() ? "valid" : "invalid") + ", " +
                   std::to_string(r.summary.errors) + " errors, " + std::to_string(r.summary.warnings) + " warnings>";
        });

    m.def(
        "validate",
        [](const StatePtr& s, bool geometry, bool evaluated, double tolerance, const std::vector<std::string>& ignore,
           const std::map<std::string, vac::Severity>& severity, std::size_t maxIssues) {
            vac::DiagnosticsOptions dopt;
            dopt.maxIssues = maxIssues;
            for (const std::string& c : ignore) dopt.ignore.push_back(toCode(c));
            for (const auto& [c, sev] : severity) {
                if (sev == vac::Severity::Fatal) throw py::value_error("severity overrides cannot be FATAL");
                dopt.overrides.emplace_back(toCode(c), sev);
            }
            if (!(tolerance >= 0)) throw py::value_error("tolerance must be a non-negative number");
            vac::ValidateOptions vopt;
            vopt.geometry = geometry;
            vopt.evaluated = evaluated;
            vopt.tolerance = tolerance;
            auto report = std::make_unique<Report>(Report{vac::Diagnostics(dopt), {}, s});
            {
                ReadAccess ra(*s);
                for (const vac::Diagnostic& d : s->readDiagnostics) report->diagnostics.add(d);
                report->summary = vac::validate(s->doc, vopt, report->diagnostics, s->sourceMapOrNull());
            }
            return report;
        },
        py::arg("doc"), py::kw_only(), py::arg("geometry") = true, py::arg("evaluated") = true,
        py::arg("tolerance") = 1e-3, py::arg("ignore") = std::vector<std::string>{},
        py::arg("severity") = std::map<std::string, vac::Severity>{}, py::arg("max_issues") = 0,
        R"(Checks every invariant of the catalogue (spec 9, spec/invariants.md).

Returns a Report (a sequence of Diagnostic) that also holds what the reader reported. Options
as vac-validate's: geometry=False skips the geometric invariants, evaluated=False the
checks that evaluate inbetween cells over time (spec 6.14); tolerance is relative (spec
5.3); ignore lists code names not to report; severity maps code names to Severity;
max_issues keeps at most that many distinct issues (0 = all). Releases the GIL.)");

    m.def("_encode", [](const StatePtr& s, const std::string& encoding, bool compress, int level, bool lossy) {
        vac::WriteOptions o = writeOptions(encoding, compress, level, lossy);
        std::string out;
        std::vector<std::string> lost;
        vac::WriteResult w;
        {
            ReadAccess ra(*s);
            w = vac::encodeDocument(s->doc, o, out, &lost);
        }
        return py::make_tuple(writeResult(w, lost), py::bytes(out));
    });
    m.def("_write", [](const StatePtr& s, const std::string& path, const std::string& encoding, bool compress,
                       int level, bool lossy) {
        vac::WriteOptions o = writeOptions(encoding, compress, level, lossy);
        std::vector<std::string> lost;
        vac::WriteResult w;
        {
            ReadAccess ra(*s);
            w = vac::writeDocumentFile(s->doc, path, o, &lost);
        }
        return writeResult(w, lost);
    });
    m.def(
        "detect_format",
        [](const py::bytes& head) -> py::object {
            std::string b = head;
            vac::Format f = vac::detectFormat(b.data(), b.size());
            if (f == vac::Format::Unknown) return py::none();
            return py::str(vac::formatName(f));
        },
        py::arg("head"), "The encoding of bytes that start a file ('xml', 'binary', 'vec'), or None (spec 7.1.1).");
}

}  // namespace vacpy
