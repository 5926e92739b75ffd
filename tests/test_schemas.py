"""The JSON Schema files of the documents (docs/schemas/) agree with the JSON front end.

The schemas are written once and serve the manual's reference page and other languages'
validators. Here, against the core itself:

* each schema is a valid draft 2020-12 schema, and each form's example is valid and answered;
* each form lists exactly the keys the front end accepts for it (the core names them in its
  "unknown field; expected one of [...]" error);
* every example document of the README and of the manual's pages that the core answers is
  valid under its command's schema (the schemas refuse nothing the core takes).
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import jsonschema
import pytest
from referencing import Registry, Resource

from grasp2d import Grasp2dError, _core

ROOT = Path(__file__).resolve().parents[1]
SCHEMAS = ROOT / "docs" / "schemas"
COMMANDS = ("fourth-finger", "regions", "check", "polygon", "synthesize")
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def load(name: str) -> dict:
    return json.loads((SCHEMAS / f"{name}.schema.json").read_text(encoding="utf-8"))


REGISTRY: Registry = Registry().with_resources(
    (s["$id"], Resource.from_contents(s))
    for s in (load(n) for n in ("common", *COMMANDS, *(f"{c}.answer" for c in COMMANDS)))
)


def validator(command: str) -> jsonschema.protocols.Validator:
    schema = load(command)
    cls = jsonschema.validators.validator_for(schema)
    return cls(schema, registry=REGISTRY, format_checker=cls.FORMAT_CHECKER)


def forms(command: str) -> dict:
    defs: dict = load(command)["$defs"]
    return defs


def answered(command: str, document: object) -> bool:
    """Whether the core answers ``document`` (an error naming a field: it does not)."""
    try:
        _core.run(command, json.dumps(document))
    except Grasp2dError:
        return False
    return True


@pytest.mark.parametrize("name", ["common", *COMMANDS, *(f"{c}.answer" for c in COMMANDS)])
def test_each_schema_is_valid(name: str):
    schema = load(name)
    jsonschema.validators.validator_for(schema).check_schema(schema)
    assert schema["$id"].endswith(f"/{name}.schema.json")


def answer_errors(command: str, document: object) -> list[str]:
    """What the answer schema finds wrong with the core's answer to ``document``, and the
    answers' top-level fields that it does not describe."""
    answer = json.loads(_core.run(command, json.dumps(document)))
    schema = load(f"{command}.answer")
    v = validator(f"{command}.answer")
    errors = [f"{'/'.join(map(str, e.absolute_path))}: {e.message}" for e in v.iter_errors(answer)]
    forms = [schema["$defs"][k] for k in schema["$defs"] if k != "grasp"]
    described = set().union(*(f.get("properties", {}) for f in forms))
    for a in answer if isinstance(answer, list) else [answer]:
        errors += [f"{key}: not in the answer schema" for key in set(a) - described]
    return errors


@pytest.mark.parametrize("command", COMMANDS)
def test_each_forms_example_is_valid_and_answered(command: str):
    v = validator(command)
    examples = [
        e for k, f in forms(command).items() if k != "problem" for e in f.get("examples", [])
    ]
    assert examples
    for example in [*examples, examples, *load(command)["examples"]]:
        v.validate(example)
        assert answered(command, example), example
        assert not answer_errors(command, example), example
    bad_documents: list[object] = [[], {}, [examples[0], {}], {**examples[0], "no_such_key": 1}]
    for bad in bad_documents:
        assert not v.is_valid(bad), bad
        assert not answered(command, bad), bad


@pytest.mark.parametrize("command", COMMANDS)
def test_each_form_has_the_keys_the_core_accepts(command: str):
    for key, form in forms(command).items():
        if key == "problem":
            continue
        example = form["examples"][0]
        with pytest.raises(Grasp2dError, match="unknown field") as e:
            _core.run(command, json.dumps({**example, "zz_unknown": 1}))
        listed = re.search(r"expected one of \[(.*?)\]", str(e.value))
        assert listed, str(e.value)
        accepted = set(json.loads(f"[{listed.group(1)}]"))
        assert set(form["properties"]) == accepted, (command, key)


HEREDOC = re.compile(r"cat > (\S+\.json) <<'EOF'\n(.*?)\nEOF\n(.*?)(?=^```)", re.S | re.M)
ECHO = re.compile(r"echo '([\[{][^']*)'\s*(?:\\\n\s*)?\|\s*grasp2d ([a-z-]+) -", re.S)


def example_documents() -> list[tuple[str, str, object]]:
    """(where, command, document) of every JSON document fed to grasp2d in the pages."""
    found = []
    for page in PAGES:
        text = page.read_text(encoding="utf-8")
        for m in HEREDOC.finditer(text):
            name, body, rest = m.groups()
            use = re.search(rf"grasp2d ([a-z-]+) {re.escape(name)}", rest)
            if use and use.group(1) in COMMANDS:
                found.append((f"{page.name}: {name}", use.group(1), json.loads(body)))
        for m in ECHO.finditer(text):
            body, command = m.groups()
            if command in COMMANDS:
                found.append((f"{page.name}: echo", command, json.loads(body)))
    return found


def test_there_are_example_documents_of_every_command():
    docs = example_documents()
    assert len(docs) >= 15
    assert {c for _, c, _ in docs} == set(COMMANDS)


@pytest.mark.parametrize(
    ("where", "command", "document"), example_documents(), ids=lambda x: str(x)[:40]
)
def test_the_example_documents_are_valid(where: str, command: str, document: object):
    v = validator(command)
    has_file = '"file"' in json.dumps(document)
    if has_file or answered(command, document):
        errors = [
            f"{'/'.join(map(str, e.absolute_path))}: {e.message}" for e in v.iter_errors(document)
        ]
        assert not errors, (where, errors)
    if not has_file and answered(command, document):
        assert not answer_errors(command, document), where
