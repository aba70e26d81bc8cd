// SPDX-License-Identifier: MIT
// The HTML validation report of vac-validate --format html: every issue of every file, and
// for each issue with a cell and a time a picture of the slice at that time with the blamed
// cell in red and the related cells in blue, linked to a player page opened at that time.
#pragma once

#include <string>
#include <vector>

#include "vac/diagnostics.hpp"
#include "vac/document.hpp"

namespace vacview {

struct ReportFile {
    std::string file;
    std::string format;                   ///< "xml", "binary", "vec" or "unknown"
    const vac::Document* document = nullptr;  ///< null when unreadable
    const vac::Diagnostics* diagnostics = nullptr;
    /// Relative address of the player page of this file ("" = none); pictures link to
    /// player + "#t=" + time.
    std::string player;
};

struct ReportOptions {
    std::size_t maxPictures = 50;  ///< pictures per file; later issues are listed without one
};

/// Does the report want a picture (and so a player) for some issue of this file?
bool wantsPictures(const ReportFile& f);

std::string reportHtml(const std::vector<ReportFile>& files, const ReportOptions& options = {});

}  // namespace vacview
