"""grasp2d.report: a self-contained HTML report of every worked example, with its figures."""

from __future__ import annotations

import base64
import re
import xml.etree.ElementTree as ET
from html.parser import HTMLParser

import pytest

from grasp2d import report
from grasp2d.demo import solve_examples

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
SECTIONS = [
    "paper000_case_1",
    "paper000_case_2",
    "paper000_case_3",
    "paper000_case_4",
    "paper000_degenerate_case_2",
    "paper000_synthesis",
    "paper001_regions",
]


class Collector(HTMLParser):
    """Tags, attributes and text of an HTML document; checks that tags are balanced."""

    VOID = frozenset({"meta", "img", "br", "hr", "link", "input"})

    def __init__(self):
        super().__init__()
        self.tags: list = []
        self.stack: list = []
        self.text: list = []
        self.errors: list = []

    def handle_starttag(self, tag, attrs):
        self.tags.append((tag, dict(attrs)))
        if tag not in self.VOID:
            self.stack.append(tag)

    def handle_endtag(self, tag):
        if not self.stack or self.stack[-1] != tag:
            self.errors.append(f"unbalanced </{tag}> (open: {self.stack[-3:]})")
        else:
            self.stack.pop()

    def handle_data(self, data):
        self.text.append(data)


@pytest.fixture(scope="module")
def written(tmp_path_factory) -> tuple:
    out = tmp_path_factory.mktemp("report")
    path = report.write_report(out, samples=41, dpi=40)
    parser = Collector()
    parser.feed(path.read_text(encoding="utf-8"))
    parser.close()
    return out, path, parser


def test_report_is_one_valid_self_contained_file(written):
    out, path, parser = written
    assert path == out / "report.html"
    assert parser.errors == [] and parser.stack == []
    tags = [t for t, _ in parser.tags]
    assert tags[0] == "html" and "script" not in tags and "link" not in tags
    ids = [a["id"] for t, a in parser.tags if t == "section"]
    assert ids == SECTIONS
    # No external resources: every image is embedded, no URL is fetched.
    images = [a["src"] for t, a in parser.tags if t == "img"]
    assert len(images) == len(SECTIONS) + 1  # and the object
    for src in images:
        assert src.startswith("data:image/png;base64,")
        assert base64.b64decode(src.split(",", 1)[1]).startswith(PNG_SIGNATURE)
    html = path.read_text(encoding="utf-8")
    assert not re.search(r"(src|href)=['\"]?(https?:)?//", html)
    assert "@import" not in html and "url(" not in html


def test_report_writes_png_and_svg_next_to_it(written):
    out, _, parser = written
    for key in [*SECTIONS, "paper_object"]:
        png = (out / f"{key}.png").read_bytes()
        assert png.startswith(PNG_SIGNATURE) and len(png) > 1000
        root = ET.parse(out / f"{key}.svg").getroot()
        assert root.tag.endswith("svg")
    links = {a["href"] for t, a in parser.tags if t == "a" and not a["href"].startswith("#")}
    keys = [*SECTIONS, "paper_object"]
    assert links == {f"{k}.{e}" for k in keys for e in ("png", "svg")}


def test_report_holds_every_computed_number(written):
    _, _, parser = written
    text = "".join(parser.text)
    rows = solve_examples()
    assert len(rows) == 5
    for row in rows:
        c = row.computed
        for value in (c["tau_opt"], c["quality"], c["q_f"]):
            assert report.fmt(value) in text, (row.name, value)
        lo, hi = c["fc_range"]
        assert report._range(c["fc_range"]) in text
        assert lo is None or report.fmt(lo) in text
        assert hi is None or report.fmt(hi) in text
        for p in ("tau_opt", "q_f"):
            assert report.fmt(row.printed[p], 3) in text
    section = report._paper001_section()
    assert len(section.answer["grasps"]) == 12
    for g in section.answer["grasps"]:
        assert report.fmt(g["min_length"]) in text
        for r in g["regions"]:
            assert report._range(r, 3) in text
    table = report.paper001_example()["table"]
    assert len(table) == 12
    for row in table:
        assert report.fmt(row["min_length"], 3) in text
    # Every example matches the paper, and the report says so.
    assert "7 of 7 match" in text
    assert "✗" not in text


def test_sections_compare_with_the_paper():
    sections = report.build_sections(samples=11)
    assert [s.key for s in sections] == SECTIONS
    assert all(s.ok for s in sections)
    best = sections[-1].answer["best"]
    assert best["grasp"] == ["1r", "1l", "2l", "3r"]
    assert abs(best["min_length"] - 1.172) <= report.L_TOLERANCE
