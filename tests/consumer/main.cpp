// SPDX-License-Identifier: MIT
// Reads a file with the installed SDK and prints its cell count: proves the package works.
#include <cstdio>

#include <vac/io.hpp>
#include <vac/validate.hpp>
#include <vac/version.hpp>

int main(int argc, char** argv) {
    if (argc != 2) return 2;
    vac::Diagnostics diags;
    vac::ReadResult r = vac::readDocumentFile(argv[1], {}, diags);
    if (!r.ok()) return 2;
    vac::validate(r.document, {}, diags, &r.sourceMap);
    std::printf("libvac %s: %zu cells, %s\n", vac::libraryVersion(), r.document.cellCount(),
                diags.hasErrors() ? "invalid" : "valid");
    return diags.hasErrors() ? 1 : 0;
}
