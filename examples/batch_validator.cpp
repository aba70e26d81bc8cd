// SPDX-License-Identifier: MIT
// A batch validator, as a pipeline would run one over an asset folder: every file of a
// folder (any encoding, detected from the content) is read and validated, and one JSON
// report (spec/report.schema.json) lists them all.
//   batch_validator FOLDER [REPORT.json]   (the report goes to standard output by default)
// Exit status: 0 every file valid, 1 some file invalid or unreadable, 2 bad arguments.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <vac/io.hpp>
#include <vac/report.hpp>
#include <vac/validate.hpp>

namespace fs = std::filesystem;

int main(int argc, char** argv) {
    if (argc < 2 || argc > 3) {
        std::fprintf(stderr, "usage: batch_validator FOLDER [REPORT.json]\n");
        return 2;
    }
    std::error_code ec;
    std::vector<std::string> paths;
    for (const fs::directory_entry& e : fs::directory_iterator(argv[1], ec)) {
        if (e.is_regular_file()) paths.push_back(e.path().string());
    }
    if (ec) {
        std::fprintf(stderr, "%s: %s\n", argv[1], ec.message().c_str());
        return 2;
    }
    std::sort(paths.begin(), paths.end());

    // The report points at each file's diagnostics: they must outlive it.
    std::vector<std::unique_ptr<vac::Diagnostics>> diagnostics;
    std::vector<vac::FileReport> files;
    std::size_t invalid = 0;
    for (const std::string& path : paths) {
        diagnostics.push_back(std::make_unique<vac::Diagnostics>());
        vac::Diagnostics& diags = *diagnostics.back();
        vac::Format format = vac::Format::Unknown;
        vac::ReadResult r = vac::readDocumentFile(path, {}, diags, &format);
        vac::FileReport file;
        file.file = path;
        file.format = vac::formatName(format);
        file.readable = r.ok();
        file.diagnostics = &diags;
        if (r.ok()) {
            vac::validate(r.document, {}, diags, &r.sourceMap);
            file.statistics = vac::computeStatistics(r.document);
        }
        if (!r.ok() || diags.hasErrors()) ++invalid;
        files.push_back(std::move(file));
    }

    const std::string json = vac::reportJson(files);
    if (argc == 3) {
        std::ofstream out(argv[2], std::ios::binary);
        out << json;
        if (!out) {
            std::fprintf(stderr, "%s: cannot write the report\n", argv[2]);
            return 2;
        }
    } else {
        std::fwrite(json.data(), 1, json.size(), stdout);
    }
    std::fprintf(stderr, "%zu files, %zu valid, %zu invalid or unreadable\n", files.size(), files.size() - invalid,
                 invalid);
    return invalid == 0 ? 0 : 1;
}
