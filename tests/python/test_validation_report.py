"""docs/validation.md's large-deflection table names both differences of each model from
CalculiX (issue 27: "differs by 22.1 %" was the vectors' difference while the magnitudes differed
by 5 %): every cell "direction and size / size", the second never above the first (the triangle
inequality ||a| - |b|| <= |a - b|, to the table's rounding of 0.005 %)."""
import os
import re

REPORT = os.path.join(os.path.dirname(__file__), "..", "..", "docs", "validation.md")


def large_deflection_rows():
    with open(REPORT, encoding="utf-8") as report:
        text = report.read()
    section = text[text.index("## Large deflections"):text.index("## Why they differ")]
    lines = [line for line in section.splitlines() if line.startswith("| ")]
    return lines[0], lines[1:]


def test_each_difference_is_named_both_ways():
    header, rows = large_deflection_rows()
    assert "nonlinear MSA dp: direction and size / size (%)" in header
    assert "linear MSA dp: direction and size / size (%)" in header
    assert len(rows) == 18  # 3 cases x 6 load levels
    for row in rows:
        cells = [cell.strip() for cell in row.strip("|").split("|")]
        pairs = cells[-4:]  # nonlinear dp, phi, linear dp, phi
        for pair in pairs:
            match = re.fullmatch(r"(\d+\.\d\d) / (\d+\.\d\d)", pair)
            assert match, (pair, row)
            direction_and_size, size = (float(x) for x in match.groups())
            assert 0 <= size <= direction_and_size + 0.005, row
