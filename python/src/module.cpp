// SPDX-License-Identifier: MIT
// The extension module vac._vac; the package vac (vac/__init__.py) is its public face.
#include "state.hpp"
#include "vac/version.hpp"

PYBIND11_MODULE(_vac, m) {
    m.doc() = "libvac bindings (use the package `vac`).";
    vacpy::bindValues(m);
    vacpy::bindDocument(m);
    vacpy::bindIo(m);
    vacpy::bindEval(m);
    vacpy::bindBuild(m);
    m.attr("library_version") = vac::libraryVersion();
    m.attr("format_version") = pybind11::make_tuple(VAC_FORMAT_VERSION_MAJOR, VAC_FORMAT_VERSION_MINOR);
}
