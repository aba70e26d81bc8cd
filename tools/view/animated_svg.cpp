// SPDX-License-Identifier: MIT
#include "view/animated_svg.hpp"

#include <cmath>

namespace vacview {

double playbackFps(const vac::Document& doc) {
    return doc.playback && std::isfinite(doc.playback->fps) && doc.playback->fps > 0 ? doc.playback->fps : 24.0;
}

int playbackMode(const vac::Document& doc) {
    if (!doc.playback) return 0;
    return doc.playback->mode == vac::PlayMode::Loop ? 1 : doc.playback->mode == vac::PlayMode::Bounce ? 2 : 0;
}

namespace {

void background(std::string& s, const vac::Document& doc, std::size_t layer) {
    if (layer >= doc.layers.size() || !doc.layers[layer].visible) return;
    if (doc.layers[layer].background && alpha(doc.layers[layer].background->color) > 0)
        s += "<use href=\"#b" + std::to_string(layer) + "\"/>";
}

}  // namespace

std::string animatedSvg(const vac::Document& doc, const Movie& m, double fps, int mode) {
    std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    appendSvgOpen(s, m.box);
    s += "\n<defs>\n";
    for (std::size_t i = 0; i < doc.layers.size(); ++i) {
        const vac::Layer& l = doc.layers[i];
        if (!l.background || alpha(l.background->color) <= 0) continue;
        s += "<rect id=\"b" + std::to_string(i) + "\" x=\"";
        appendNum(s, m.box.x);
        s += "\" y=\"";
        appendNum(s, m.box.y);
        s += "\" width=\"";
        appendNum(s, m.box.width);
        s += "\" height=\"";
        appendNum(s, m.box.height);
        s += "\" fill=\"" + rgb(l.background->color) + "\" fill-opacity=\"";
        appendNum(s, alpha(l.background->color));
        s += "\"/>\n";
    }
    for (std::size_t i = 0; i < m.shapes.size(); ++i) {
        const vac::Drawable& d = m.shapes[i];
        if (static_cast<std::size_t>(d.layer) < doc.layers.size() &&
            !doc.layers[static_cast<std::size_t>(d.layer)].visible)
            continue;
        appendShapeSvg(s, d, " id=\"s" + std::to_string(i) + "\"");
        s += '\n';
    }
    s += "</defs>\n";

    // The order frames are shown in over one cycle of the animation.
    std::vector<std::size_t> seq;
    for (std::size_t k = 0; k < m.frames.size(); ++k) seq.push_back(k);
    if (mode == 2)
        for (std::size_t k = m.frames.size() > 1 ? m.frames.size() - 2 : 0; k >= 1 && k < m.frames.size(); --k)
            seq.push_back(k);
    double total = static_cast<double>(seq.size()) / fps;
    for (std::size_t k = 0; k < m.frames.size(); ++k) {
        s += "<g data-time=\"";
        appendNum(s, m.times[k], 6);
        s += '"';
        if (seq.size() > 1) {
            // Discrete display values at the steps where this frame starts or stops showing.
            std::string values, keyTimes;
            int shown = -1;
            for (std::size_t p = 0; p < seq.size(); ++p) {
                int now = seq[p] == k ? 1 : 0;
                if (now == shown) continue;
                shown = now;
                if (!values.empty()) {
                    values += ';';
                    keyTimes += ';';
                }
                values += now ? "inline" : "none";
                appendNum(keyTimes, static_cast<double>(p) / static_cast<double>(seq.size()), 6);
            }
            s += std::string(" display=\"") + (k == 0 ? "inline" : "none") +
                 "\"><animate attributeName=\"display\" values=\"" + values + "\" keyTimes=\"" + keyTimes +
                 "\" calcMode=\"discrete\" dur=\"";
            appendNum(s, total, 6);
            s += mode == 0 ? "s\" fill=\"freeze\"/>" : "s\" repeatCount=\"indefinite\"/>";
        } else {
            s += '>';
        }
        std::size_t layer = 0;
        for (std::uint32_t id : m.frames[k]) {
            const vac::Drawable& d = m.shapes[id];
            std::size_t l = static_cast<std::size_t>(std::max(0, d.layer));
            for (; layer <= l; ++layer) background(s, doc, layer);
            if (l < doc.layers.size() && !doc.layers[l].visible) continue;
            s += "<use href=\"#s" + std::to_string(id) + "\"/>";
        }
        for (; layer < doc.layers.size(); ++layer) background(s, doc, layer);
        s += "</g>\n";
    }
    s += "</svg>\n";
    return s;
}

}  // namespace vacview
