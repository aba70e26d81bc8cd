#include "view/player.hpp"

#include <cmath>

#include "view/player_script.hpp"

namespace vacview {

namespace {

void jsonNum(std::string& s, double v) {
    if (!std::isfinite(v)) v = 0;
    appendNum(s, v, 6);
}

std::string jsonStr(const std::string& in) {
    std::string s = "\"";
    for (unsigned char c : in) {
        if (c == '"' || c == '\\') {
            s += '\\';
            s += static_cast<char>(c);
        } else if (c < 0x20 || c == '<' || c == '>' || c == '&') {
            // '<' escaped too, so that "</script>" cannot end the data block
            static const char hex[] = "0123456789abcdef";
            s += "\\u00";
            s += hex[c >> 4];
            s += hex[c & 15];
        } else {
            s += static_cast<char>(c);
        }
    }
    return s + "\"";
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
        auto putU = [&](std::uint64_t v) {
            while (v >= 0x80) {
                frames += static_cast<char>((v & 0x7f) | 0x80);
                v >>= 7;
            }
            frames += static_cast<char>(v);
        };
        const std::vector<std::uint32_t>* prev = nullptr;
        for (const auto& f : m.frames) {
            putU(f.size());
            drawables += f.size();
            for (std::size_t k = 0; k < f.size(); ++k) {
                std::int64_t d = static_cast<std::int64_t>(f[k]) -
                                 (prev && k < prev->size() ? static_cast<std::int64_t>((*prev)[k]) : 0);
                putU(d >= 0 ? static_cast<std::uint64_t>(d) * 2 : static_cast<std::uint64_t>(-(d + 1)) * 2 + 1);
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
