// SPDX-License-Identifier: MIT
// A main() for the fuzz targets when libFuzzer is not used (any compiler): runs every file
// given, and every regular file under every directory given, once through
// LLVMFuzzerTestOneInput, in sorted order. A broken invariant aborts, which fails the test.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace fs = std::filesystem;

int main(int argc, char** argv) {
    std::vector<fs::path> files;
    for (int i = 1; i < argc; ++i) {
        fs::path p(argv[i]);
        std::error_code ec;
        if (fs::is_directory(p, ec)) {
            for (auto it = fs::recursive_directory_iterator(p, ec); !ec && it != fs::recursive_directory_iterator();
                 it.increment(ec))
                if (it->is_regular_file() && it->path().filename().string()[0] != '.') files.push_back(it->path());
        } else if (fs::is_regular_file(p, ec)) {
            files.push_back(p);
        } else {
            std::fprintf(stderr, "note: %s does not exist, skipped\n", argv[i]);
        }
    }
    std::sort(files.begin(), files.end());
    double slowest = 0.0;
    std::string slowestName;
    for (const fs::path& f : files) {
        std::ifstream in(f, std::ios::binary);
        std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        std::fprintf(stderr, "running %s (%zu bytes)\n", f.string().c_str(), bytes.size());
        auto t0 = std::chrono::steady_clock::now();
        LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
        double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (s > slowest) {
            slowest = s;
            slowestName = f.string();
        }
    }
    std::printf("replayed %zu inputs; slowest %.3f s (%s)\n", files.size(), slowest, slowestName.c_str());
    return 0;
}
