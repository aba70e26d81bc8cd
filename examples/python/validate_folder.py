#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Validates every .vac, .vacb and .vec file under a folder and writes one CSV row per issue
(and one row for each file without issues).

    python3 validate_folder.py FOLDER [-o report.csv]

Exit status as vac-validate's: 0 every file valid, 1 some file has errors, 2 some file could
not be read.
"""
import argparse
import csv
import os
import sys

import vac

COLUMNS = ["file", "format", "readable", "valid", "code", "severity", "clause", "line", "column", "cells",
           "time", "message"]


def files_under(folder):
    for root, dirs, files in os.walk(folder):
        dirs.sort()
        for name in sorted(files):
            if name.endswith((".vac", ".vacb", ".vec")):
                yield os.path.join(root, name)


def rows_of(path, folder):
    name = os.path.relpath(path, folder)
    try:
        doc = vac.read(path)
    except vac.ReadError as e:
        return 2, [dict(file=name, format="", readable=False, valid=False, **issue(d)) for d in e.diagnostics]
    report = vac.validate(doc)
    base = dict(file=name, format=doc.format, readable=True, valid=report.valid)
    rows = [dict(base, **issue(d)) for d in report] or [base]
    return (0 if report.valid else 1), rows


def issue(d):
    return dict(code=d.code, severity=str(d.severity), clause=d.clause, line=d.line or "", column=d.column or "",
                cells=" ".join(map(str, d.cells)), time="" if d.time is None else repr(d.time), message=d.message)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("folder")
    p.add_argument("-o", "--output", help="CSV file (default: standard output)")
    args = p.parse_args(argv)
    out = open(args.output, "w", newline="", encoding="utf-8") if args.output else sys.stdout
    writer = csv.DictWriter(out, COLUMNS)
    writer.writeheader()
    status = 0
    for path in files_under(args.folder):
        file_status, rows = rows_of(path, args.folder)
        status = max(status, file_status)
        writer.writerows(rows)
    if out is not sys.stdout:
        out.close()
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
