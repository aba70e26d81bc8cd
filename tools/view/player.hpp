// SPDX-License-Identifier: MIT
// The self-contained HTML player of vac-view (page format: spec/viewing.md B.2).
#pragma once

#include <string>

#include "view/movie.hpp"

namespace vacview {

struct PlayerOptions {
    std::string title;
    int subframes = 1;  ///< steps per frame
};

/// Sizes of a written page, for reports and --stats.
struct PageStats {
    std::size_t pageBytes = 0;
    std::size_t frames = 0;
    std::size_t shapes = 0;
    std::size_t drawables = 0;     ///< over all frames
    std::size_t shapeBytes = 0;    ///< base64 of the shape table
    std::size_t frameBytes = 0;    ///< base64 of the frame lists
};

/// The whole page: data, script and style inline; no network use.
std::string playerHtml(const vac::Document& doc, const Movie& movie, const PlayerOptions& options,
                       PageStats* stats = nullptr);

}  // namespace vacview
