// SPDX-License-Identifier: MIT
#include "view/report_html.hpp"

#include <algorithm>
#include <cmath>

#include "vac/report.hpp"
#include "vac/slice.hpp"
#include "view/movie.hpp"

namespace vacview {

namespace {

const char* kStyle = R"CSS(body{font:14px sans-serif;margin:1em 2em;color:#222}
h1{font-size:1.4em}h2{font-size:1.15em;margin-top:1.6em}
.valid{color:#070}.invalid{color:#b00}
table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #ccc;padding:3px 6px;vertical-align:top;text-align:left}
th{background:#f0f0f0}.fatal,.error{color:#b00;font-weight:bold}.warning{color:#a60}.info{color:#357}
.pic svg{border:1px solid #999;background:#fff;display:block}
.key{font-size:12px;color:#555}.key b{display:inline-block;width:10px;height:10px;margin:0 3px 0 8px}
)CSS";

bool pictured(const vac::Diagnostic& d) { return d.time && std::isfinite(*d.time) && !d.cells.empty(); }

std::string location(const vac::Location& l) {
    std::string s;
    if (l.line) s = std::to_string(l.line) + ":" + std::to_string(l.column);
    else if (l.offset != vac::kNoOffset) s = "@" + std::to_string(l.offset);
    if (!l.path.empty()) s += (s.empty() ? "" : " ") + l.path;
    return s;
}

// The slice at the issue's time: the blamed cell red, related cells blue, the rest faded.
std::string picture(const vac::Document& doc, const vac::Diagnostic& d) {
    Movie m = buildMovie(doc, {*d.time});
    auto role = [&](vac::Id id, int layer) {
        if (d.layer >= 0 && layer != d.layer) return 0;
        if (id == d.cells.front()) return 1;
        return std::find(d.cells.begin() + 1, d.cells.end(), id) != d.cells.end() ? 2 : 0;
    };
    Box view = m.box;  // a margin, so that rings at the border show whole
    double margin = std::max(view.width, view.height) * 0.05;
    view = Box{view.x - margin, view.y - margin, view.width + 2 * margin, view.height + 2 * margin};
    std::string s;
    appendSvgOpen(s, view, 320, 240);
    std::string marked;
    static const char* colour[3] = {"", "rgb(220,0,0)", "rgb(0,90,220)"};
    double line = std::max(view.width, view.height) / 160;
    for (const auto& f : m.frames)
        for (std::uint32_t id : f) {
            vac::Drawable dr = m.shapes[id];
            int r = role(dr.cell, dr.layer);
            if (r == 0) {
                appendShapeSvg(s, dr, " opacity=\"0.3\"");
                continue;
            }
            std::string extra = " stroke=\"" + std::string(colour[r]) + "\" stroke-width=\"";
            appendNum(extra, line);
            extra += "\"";
            dr.color = vac::Color{r == 1 ? 220.0 : 0.0, r == 1 ? 0.0 : 90.0, r == 1 ? 0.0 : 220.0, 0.6};
            appendShapeSvg(marked, dr, extra);
        }
    // Vertices have no drawable: a ring at their position in the slice.
    vac::SliceResult sl = vac::slice(doc, *d.time);
    for (std::size_t li = 0; li < sl.document.layers.size(); ++li)
        for (const vac::KeyVertex& v : sl.document.layers[li].keyVertices) {
            int r = role(v.id, static_cast<int>(li));
            if (r == 0) continue;
            marked += "<circle fill=\"none\" stroke=\"" + std::string(colour[r]) + "\" stroke-width=\"";
            appendNum(marked, line);
            marked += "\" cx=\"";
            appendNum(marked, v.position.x);
            marked += "\" cy=\"";
            appendNum(marked, v.position.y);
            marked += "\" r=\"";
            appendNum(marked, line * 4);
            marked += "\"/>";
        }
    return s + marked + "</svg>";
}

}  // namespace

bool wantsPictures(const ReportFile& f) {
    if (!f.document || !f.diagnostics) return false;
    for (const vac::Diagnostic& d : f.diagnostics->items())
        if (pictured(d)) return true;
    return false;
}

std::string reportHtml(const std::vector<ReportFile>& files, const ReportOptions& options) {
    std::string h =
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>VAC validation "
        "report</title>\n<style>\n";
    h += kStyle;
    h += "</style>\n</head>\n<body>\n<h1>VAC validation report</h1>\n<p class=\"key\">In the pictures:<b "
         "style=\"background:rgb(220,0,0)\"></b>the cell blamed"
         "<b style=\"background:rgb(0,90,220)\"></b>related cells; the others faded. A picture opens the player at its "
         "time.</p>\n";
    h += "<table><tr><th>file</th><th>format</th><th>result</th><th>errors</th><th>warnings</th><th>info</th></tr>\n";
    for (std::size_t i = 0; i < files.size(); ++i) {
        const ReportFile& f = files[i];
        const vac::Diagnostics& d = *f.diagnostics;
        bool valid = f.document && !d.hasErrors();
        h += "<tr><td><a href=\"#file" + std::to_string(i) + "\">" + escape(f.file) + "</a></td><td>" +
             escape(f.format) + "</td><td class=\"" +
             (valid        ? "valid\">valid"
              : f.document ? "invalid\">invalid"
                           : "invalid\">unreadable") +
             "</td><td>" + std::to_string(d.count(vac::Severity::Error) + d.count(vac::Severity::Fatal)) + "</td><td>" +
             std::to_string(d.count(vac::Severity::Warning)) + "</td><td>" +
             std::to_string(d.count(vac::Severity::Info)) + "</td></tr>\n";
    }
    h += "</table>\n";
    static const vac::Severity order[4] = {vac::Severity::Fatal, vac::Severity::Error, vac::Severity::Warning,
                                           vac::Severity::Info};
    for (std::size_t i = 0; i < files.size(); ++i) {
        const ReportFile& f = files[i];
        const vac::Diagnostics& d = *f.diagnostics;
        h += "<h2 id=\"file" + std::to_string(i) + "\">" + escape(f.file) + "</h2>\n";
        if (f.document && !f.player.empty())
            h += "<p><a href=\"" + escape(f.player) + "\">Play the animation</a></p>\n";
        if (d.items().empty()) {
            h += "<p>No issues.</p>\n";
            continue;
        }
        std::size_t pictures = 0;
        for (vac::Severity sev : order) {
            bool any = false;
            for (const vac::Diagnostic& x : d.items()) {
                if (x.severity != sev) continue;
                if (!any) {
                    h += std::string("<h3 class=\"") + vac::severityName(sev) + "\">" + vac::severityName(sev) +
                         "</h3>\n<table><tr><th>code</th><th>severity</th><th>clause</th><th>message</th><th>location</"
                         "th>"
                         "<th>layer</th><th>cells</th><th>time</th><th>count</th><th>picture</th></tr>\n";
                    any = true;
                }
                const vac::CodeInfo& ci = vac::codeInfo(x.code);
                h += "<tr><td>" + std::string(ci.name) + "</td><td class=\"" + vac::severityName(x.severity) + "\">" +
                     vac::severityName(x.severity) + "</td><td>" + escape(ci.clause) + "</td><td>" + escape(x.message) +
                     "</td><td>" + escape(location(x.location)) + "</td><td>" +
                     (x.layer >= 0 ? std::to_string(x.layer) : std::string()) + "</td><td>";
                for (std::size_t c = 0; c < x.cells.size(); ++c) h += (c ? ", " : "") + std::to_string(x.cells[c]);
                h += "</td><td>";
                if (x.time) appendNum(h, *x.time, 6);
                h += "</td><td>" + std::to_string(x.count) + "</td><td class=\"pic\">";
                if (f.document && pictured(x) && pictures < options.maxPictures) {
                    ++pictures;
                    std::string t;
                    appendNum(t, *x.time, 6);
                    if (!f.player.empty())
                        h += "<a href=\"" + escape(f.player) + "#t=" + t + "\" title=\"open the player at t=" + t +
                             "\">";
                    h += picture(*f.document, x);
                    if (!f.player.empty()) h += "</a>";
                }
                h += "</td></tr>\n";
            }
            if (any) h += "</table>\n";
        }
        if (d.truncated()) h += "<p>" + std::to_string(d.dropped()) + " more issues not shown (--max-issues).</p>\n";
    }
    h += "</body>\n</html>\n";
    return h;
}

}  // namespace vacview
