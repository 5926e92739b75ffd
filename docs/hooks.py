"""MkDocs hooks of the manual (mkdocs.yml ``hooks:``): the pages generated from the code.

* ``guide.md``: the README, its links rewritten for the site (the README stays the front page
  of the repository; the site shows the same text, so the two never differ);
* ``reference/cli.md``: the help of every command, from ``grasp2d.cli.build_parser()``;
* ``gallery.md``: the figures of ``grasp2d demo`` (written by ``make docs`` into
  target/docs-demo/) and the playground's screenshots (docs/images/);
* ``reference/schemas.md``: the marker ``<!-- grasp2d:schemas -->`` becomes a table of each
  document form's keys, read from docs/schemas/;
* the rustdoc of the crates (``cargo doc``, target/doc/) is copied to ``rustdoc/``, the demo's
  figures and report to ``gallery/demo/``, and the playground (web/dist/, when ``make web`` has
  built it) to ``playground/app/``.

A missing input (no rustdoc, no demo figures) is a warning, which ``mkdocs build --strict``
turns into a failure that names the command to run.
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import re
from pathlib import Path
from typing import Any

from mkdocs.structure.files import File, Files, InclusionLevel

ROOT = Path(__file__).resolve().parents[1]
TARGET = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
RUSTDOC = TARGET / "doc"
DEMO = TARGET / "docs-demo"
PLAYGROUND = ROOT / "web" / "dist"
SCHEMAS = ROOT / "docs" / "schemas"
COMMANDS = ("fourth-finger", "regions", "check", "polygon", "synthesize")

log = logging.getLogger("mkdocs.hooks.grasp2d")


def _listed(nav: Any) -> set[str]:
    """The pages named in a nav (nested lists and dicts of titles and paths)."""
    if isinstance(nav, str):
        return {nav}
    if isinstance(nav, dict):
        return set().union(*(_listed(v) for v in nav.values()))
    if isinstance(nav, list):
        return set().union(*(_listed(v) for v in nav))
    return set()


def unlisted_pages(nav: Any) -> list[tuple[str, str]]:
    """(title, path) of each page of docs/ the nav does not name, the title its first
    heading: a page added without a nav entry still gets one (under "More")."""
    listed = _listed(nav)
    out = []
    for path in sorted((ROOT / "docs").rglob("*.md")):
        rel = path.relative_to(ROOT / "docs").as_posix()
        if rel not in listed:
            heads = [
                ln for ln in path.read_text(encoding="utf-8").splitlines() if ln.startswith("# ")
            ]
            out.append((heads[0][2:].strip() if heads else rel, rel))
    return out


def on_config(config: Any) -> Any:
    # argparse wraps its help to the terminal's width: the same page on every machine.
    os.environ["COLUMNS"] = "96"
    more = unlisted_pages(config["nav"])
    if more:
        config["nav"].append({"More": [{title: rel} for title, rel in more]})
    return config


def _add_tree(files: Files, config: Any, source: Path, dest: str) -> int:
    """The files under ``source`` as static files of the site under ``dest``."""
    count = 0
    for path in sorted(p for p in source.rglob("*") if p.is_file()):
        rel = f"{dest}/{path.relative_to(source).as_posix()}"
        # A Markdown file in the tree (rustdoc ships a font's licence as .md) becomes a page of
        # its own, outside the navigation.
        files.append(
            File.generated(config, rel, abs_src_path=str(path), inclusion=InclusionLevel.NOT_IN_NAV)
        )
        count += 1
    return count


def _generated(files: Files, config: Any, uri: str, content: str) -> None:
    files.append(File.generated(config, uri, content=content))


# Files of the repository that the site holds under another name.
SITE_NAMES = {
    "README.md": "guide.md",
    "CHANGELOG.md": "changelog.md",
    "CONTRIBUTING.md": "contributing.md",
    "LICENSE-MIT": "licenses/LICENSE-MIT.txt",
    "LICENSE-APACHE": "licenses/LICENSE-APACHE.txt",
    "docs/": "index.md",
    "web/": "playground.md",
}
LINK = re.compile(r"\[([^\]]*)\]\(([^)\s]+)\)")


def site_links(text: str) -> str:
    """A Markdown file of the repository's root with its links made links of the site: into
    docs/ as pages, the README, changelog, guide and licences to their site copies; a link to
    any other file of the repository keeps its text and names the path."""

    def one(m: re.Match[str]) -> str:
        label, target = m.groups()
        path, hash_, anchor = target.partition("#")
        if "://" in target or not path or path.startswith("mailto:"):
            return m.group(0)
        if path in SITE_NAMES:
            return f"[{label}]({SITE_NAMES[path]}{hash_}{anchor})"
        if path.startswith("docs/"):
            return f"[{label}]({path.removeprefix('docs/')}{hash_}{anchor})"
        return label if label.strip("`") == path else f"{label} (`{path}`)"

    return LINK.sub(one, text)


def guide() -> str:
    """The README for the site: links into docs/ become links between pages."""
    text = site_links((ROOT / "README.md").read_text(encoding="utf-8"))
    head = (
        "<!-- Generated from README.md by docs/hooks.py: edit the README. -->\n"
        '!!! note "This page is the repository\'s README"\n'
        "    The README is the front page of the repository; it is shown here whole, so the\n"
        "    two never differ. Its shell examples assume `grasp2d` on the PATH\n"
        "    (`source .venv/bin/activate`, see [Getting started](index.md)).\n\n"
    )
    title, _, body = text.partition("\n")
    return f"{title} — user guide\n\n{head}{body}"


def _subcommands(parser: argparse.ArgumentParser) -> dict[str, argparse.ArgumentParser]:
    for action in parser._actions:  # argparse keeps its subparsers only here
        if isinstance(action, argparse._SubParsersAction):
            return dict(action.choices)
    return {}


def cli_reference() -> str:
    """Every command's ``--help``, from the parser the console script uses."""
    from grasp2d.cli import DOCUMENT_COMMANDS, build_parser

    parser = build_parser()
    out = [
        "# Command line reference",
        "",
        "<!-- Generated from grasp2d.cli.build_parser() by docs/hooks.py. -->",
        "Generated from the parser of the `grasp2d` console script (`grasp2d.cli`), so it is",
        "what `grasp2d COMMAND --help` prints. Each document command reads one JSON document",
        "(FILE, or `-` for standard input) and prints the JSON answer; the documents are",
        "described key by key in [Documents](schemas.md). Exit status 0 on success, 2 for bad",
        "input with one line `grasp2d: error: <field>: <problem>` on standard error, 1 for a",
        "failure that is grasp2d's own (see the [user guide](../guide.md#command-line)).",
        "",
        "## grasp2d",
        "",
        "```text",
        parser.format_help().rstrip(),
        "```",
    ]
    for name, sub in _subcommands(parser).items():
        out += ["", f"## grasp2d {name}", ""]
        if name in DOCUMENT_COMMANDS:
            out += [f"The document's keys: [{name}](schemas.md#{name}).", ""]
        out += ["```text", sub.format_help().rstrip(), "```"]
    return "\n".join(out) + "\n"


def _title(name: str) -> str:
    return name.removesuffix(".png").replace("_", " ").replace("-", " ")


def gallery(demo: list[str], shots: list[str]) -> str:
    out = [
        "# Gallery",
        "",
        "<!-- Generated by docs/hooks.py from target/docs-demo/ and docs/images/. -->",
        "The figures `grasp2d demo` draws for the papers' worked examples (each also as SVG;",
        "[the demo's whole report](gallery/demo/report.html)), and screenshots of the",
        "[playground](playground.md). Any answer can be drawn the same way with `--plot FILE`",
        "(see the [user guide](guide.md#pictures)).",
        "",
        "## The papers' examples (`grasp2d demo`)",
        "",
    ]
    for name in demo:
        out += [f"### {_title(name)}", "", f"![{_title(name)}](gallery/demo/{name})", ""]
    out += ["## The playground", ""]
    for name in shots:
        out += [f"### {_title(name)}", "", f"![{_title(name)}](images/{name})", ""]
    return "\n".join(out)


def on_files(files: Files, config: Any) -> Files:
    _generated(files, config, "guide.md", guide())
    _generated(files, config, "reference/cli.md", cli_reference())
    for name in ("CHANGELOG.md", "CONTRIBUTING.md"):
        text = site_links((ROOT / name).read_text(encoding="utf-8"))
        _generated(files, config, SITE_NAMES[name], text)
    for name in ("LICENSE-MIT", "LICENSE-APACHE"):
        files.append(File.generated(config, SITE_NAMES[name], abs_src_path=str(ROOT / name)))
    if (RUSTDOC / "grasp2d" / "index.html").is_file():
        _add_tree(files, config, RUSTDOC, "rustdoc")
    else:
        log.warning(
            "no rustdoc in %s: run `cargo doc --no-deps -p grasp2d -p grasp2d-json` "
            "(make docs does)",
            RUSTDOC,
        )
    demo = sorted(p.name for p in DEMO.glob("*.png")) if DEMO.is_dir() else []
    if demo:
        _add_tree(files, config, DEMO, "gallery/demo")
    else:
        log.warning(
            "no demo figures in %s: run `grasp2d demo --out %s --force` (make docs does)",
            DEMO,
            DEMO,
        )
    shots = sorted(p.name for p in (ROOT / "docs" / "images").glob("playground-*.png"))
    _generated(files, config, "gallery.md", gallery(demo, shots))
    if (PLAYGROUND / "index.html").is_file():
        _add_tree(files, config, PLAYGROUND, "playground/app")
    return files


def _type(prop: dict) -> str:
    """A short type for the schema table."""
    if "$ref" in prop:
        return prop["$ref"].rsplit("/", 1)[-1]
    if "enum" in prop:
        return " \\| ".join(f"`{json.dumps(v)}`" for v in prop["enum"])
    kind = prop.get("type", "")
    kinds = kind if isinstance(kind, list) else [kind]
    text = " \\| ".join(k for k in kinds if k)
    lo = prop.get("minimum", prop.get("exclusiveMinimum"))
    hi = prop.get("maximum")
    if lo is not None or hi is not None:
        op = ">" if "exclusiveMinimum" in prop else "≥"
        bounds = [f"{op} {lo}" if lo is not None else "", f"≤ {hi}" if hi is not None else ""]
        text += f" ({', '.join(b for b in bounds if b)})"
    if kind == "array":
        n = (prop.get("minItems"), prop.get("maxItems"))
        if n[0] is not None and n[0] == n[1]:
            text += f" of {n[0]}"
        elif n[1] is not None:
            text += f" of {n[0] or 0}–{n[1]}"
        items = prop.get("items", {})
        if "$ref" in items:
            text += f": {items['$ref'].rsplit('/', 1)[-1]}"
    return text


def _table(form: dict, common: dict) -> list[str]:
    """The keys of one object schema: name, required, type, meaning."""
    out = ["| key | required | type | meaning |", "|---|---|---|---|"]
    for name, prop in form["properties"].items():
        described = prop.get("description")
        if described is None and "$ref" in prop:
            described = common["$defs"].get(prop["$ref"].rsplit("/", 1)[-1], {}).get("description")
        required = "yes" if name in form.get("required", []) else ""
        meaning = (described or "").replace("|", "\\|")
        out.append(f"| `{name}` | {required} | {_type(prop)} | {meaning} |")
    return out


def _load(name: str) -> dict:
    schema: dict = json.loads((SCHEMAS / f"{name}.schema.json").read_text(encoding="utf-8"))
    return schema


def schema_tables() -> str:
    common = _load("common")
    out = []
    for command in COMMANDS:
        schema = _load(command)
        answer = _load(f"{command}.answer")
        out += [
            f"## {command}",
            "",
            f"{schema['description']} Schemas: "
            f"[{command}.schema.json](../schemas/{command}.schema.json) (the document), "
            f"[{command}.answer.schema.json](../schemas/{command}.answer.schema.json) "
            "(the answer).",
            "",
        ]
        for key, form in schema["$defs"].items():
            if key == "problem":
                continue
            out += [f"### {command}: {key.replace('_', ' ')}", "", form["description"], ""]
            out += _table(form, common)
            example = json.dumps(form["examples"][0])
            out += ["", "Example:", "", "```json", example, "```", ""]
        out += [f"### {command}: the answer", "", answer["description"], ""]
        for key, form in answer["$defs"].items():
            if "properties" in form:
                if key != "answer":
                    out += [f"{form.get('description') or key}", ""]
                out += [*_table(form, common), ""]
    out += ["## Shared definitions", "", f"{common['description']}", ""]
    out += ["| name | meaning |", "|---|---|"]
    for name, d in common["$defs"].items():
        meaning = (d.get("description") or "").replace("|", "\\|")
        out.append(f"| `{name}` | {meaning} |")
    return "\n".join(out) + "\n"


def on_page_markdown(markdown: str, page: Any, config: Any, files: Files) -> str:
    if "<!-- grasp2d:schemas -->" in markdown:
        markdown = markdown.replace("<!-- grasp2d:schemas -->", schema_tables())
    if "<!-- grasp2d:playground -->" in markdown:
        if (PLAYGROUND / "index.html").is_file():
            link = (
                "**[Open the playground](playground/app/index.html)** (served over HTTP, e.g. "
                "`python3 -m http.server -d site`: browsers load the WebAssembly module only "
                "from a server)."
            )
        else:
            link = (
                "The playground is not in this build of the manual: `make web` builds it into "
                "web/dist/, and `make docs` then copies it into the site."
            )
        markdown = markdown.replace("<!-- grasp2d:playground -->", link)
    return markdown
