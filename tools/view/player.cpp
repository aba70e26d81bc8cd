// SPDX-License-Identifier: MIT
#include "view/player.hpp"

#include <cmath>

#include "vac/report.hpp"
#include "view/player_script.hpp"

namespace vacview {

namespace {

void jsonNum(std::string& s, double v) {
    if (!std::isfinite(v)) v = 0;
    appendNum(s, v, 6);
}

// A JSON string that cannot end the data block: '<', '>' and '&' as \u escapes too (they
// stand only inside strings of vac::jsonString's output).
std::string jsonStr(const std::string& in) {
    std::string s;
    for (char c : vac::jsonString(in)) {
        if (c == '<') s += "\\u003c";
        else if (c == '>') s += "\\u003e";
        else if (c == '&') s += "\\u0026";
        else s += c;
    }
    return s;
}

const char* modeName(const vac::Document& doc) {
    if (!doc.playback) return "once";
    switch (doc.playback->mode) {
        case vac::PlayMode::Loop: return "loop";
        case vac::PlayMode::Bounce: return "bounce";
        default: return "once";
    }
}

}  // namespace

std::string playerHtml(const vac::Document& doc, const Movie& m, const PlayerOptions& options, PageStats* stats) {
    std::string shapes;
    for (const std::string& r : m.records) shapes += r;
    std::string frames;
    std::size_t drawables = 0;
    {
        const std::vector<std::uint32_t>* prev = nullptr;
        for (const auto& f : m.frames) {
            appendVarint(frames, f.size());
            drawables += f.size();
            for (std::size_t k = 0; k < f.size(); ++k) {
                std::int64_t d = static_cast<std::int64_t>(f[k]) -
                                 (prev && k < prev->size() ? static_cast<std::int64_t>((*prev)[k]) : 0);
                appendZigzag(frames, d);
            }
            prev = &f;
        }
    }
    std::string shapes64 = base64(shapes), frames64 = base64(frames);

    std::string data = "{\"version\":1,\"box\":[";
    jsonNum(data, m.box.x);
    data += ',';
    jsonNum(data, m.box.y);
    data += ',';
    jsonNum(data, m.box.width);
    data += ',';
    jsonNum(data, m.box.height);
    data += "],\"scale\":";
    jsonNum(data, m.scale);
    data += ",\"fps\":";
    double fps = doc.playback && std::isfinite(doc.playback->fps) && doc.playback->fps > 0 ? doc.playback->fps : 24;
    jsonNum(data, fps * std::max(1, options.subframes));
    data += ",\"mode\":\"";
    data += modeName(doc);
    data += "\",\"times\":[";
    for (std::size_t k = 0; k < m.times.size(); ++k) {
        if (k) data += ',';
        jsonNum(data, m.times[k]);
    }
    data += "],\"layers\":[";
    for (std::size_t i = 0; i < doc.layers.size(); ++i) {
        const vac::Layer& l = doc.layers[i];
        if (i) data += ',';
        data += "{\"name\":" + jsonStr(l.name.empty() ? "layer " + std::to_string(i) : l.name);
        data += std::string(",\"visible\":") + (l.visible ? "true" : "false");
        if (l.background && alpha(l.background->color) > 0) {
            data += ",\"background\":\"" + rgb(l.background->color) + "\",\"backgroundOpacity\":";
            appendNum(data, alpha(l.background->color));
        }
        data += '}';
    }
    data += "],\"shapeCount\":" + std::to_string(m.records.size());
    data += ",\"shapes\":\"" + shapes64 + "\",\"frames\":\"" + frames64 + "\"}";

    std::string title = options.title.empty() ? "VAC player" : options.title;
    std::string page;
    page.reserve(data.size() + 16384);
    page += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + escape(title) +
            "</title>\n<style>\n";
    page += kPlayerStyle;
    page += "</style>\n</head>\n<body>\n";
    page += kPlayerBody;
    page += "<script id=\"vac-data\" type=\"application/json\">";
    page += data;
    page += "</script>\n<script>\n";
    page += kPlayerScript;
    page += "</script>\n</body>\n</html>\n";
    if (stats) {
        stats->pageBytes = page.size();
        stats->frames = m.frames.size();
        stats->shapes = m.records.size();
        stats->drawables = drawables;
        stats->shapeBytes = shapes64.size();
        stats->frameBytes = frames64.size();
    }
    return page;
}

}  // namespace vacview
