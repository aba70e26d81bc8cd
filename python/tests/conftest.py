# SPDX-License-Identifier: MIT
"""Options of the Python tests (CTest passes them; tests that need one skip without it)."""
import os

import pytest


def pytest_addoption(parser):
    parser.addoption("--tools", default=None, help="folder of the vac-* tools (vac-slice)")
    parser.addoption("--conformance", default=None, help="the conformance/ folder")
    parser.addoption("--examples", default=None, help="the examples/python/ folder")
    parser.addoption("--shared", default=None, help="the team's shared material (optional)")


def _folder(request, name):
    path = request.config.getoption(name)
    if not path or not os.path.isdir(path):
        pytest.skip(f"--{name} not given")
    return os.path.abspath(path)


@pytest.fixture(scope="session")
def conformance(request):
    return _folder(request, "conformance")


@pytest.fixture(scope="session")
def tools(request):
    return _folder(request, "tools")


@pytest.fixture(scope="session")
def examples(request):
    return _folder(request, "examples")
