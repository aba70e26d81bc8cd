// SPDX-License-Identifier: MIT
// An SVG that plays without script: every distinct shape once in <defs>, one group per frame
// shown in turn by SMIL <animate> of `display` (discrete), with the playback's fps and mode.
#pragma once

#include <string>

#include "view/movie.hpp"

namespace vacview {

/// `fps` frames per second; `mode` 0 once (the last frame stays), 1 loop, 2 bounce.
std::string animatedSvg(const vac::Document& doc, const Movie& movie, double fps, int mode);

/// fps and mode (as animatedSvg() takes them) of a document's playback settings.
double playbackFps(const vac::Document& doc);
int playbackMode(const vac::Document& doc);

}  // namespace vacview
