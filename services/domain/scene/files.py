"""Scene documents from text and from the seed scenes shipped with safeplan (reads
files: the one I/O of the scene package)."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from services.contracts.errors import InvalidInput, NotFound
from services.contracts.wire import field_errors
from services.domain.scene.document import SceneDocument
from services.domain.scene.references import check_references

# --- reading documents -------------------------------------------------------------


class _SceneYamlLoader(yaml.SafeLoader):
    """YAML with YAML 1.2 booleans: only true/false are booleans.

    YAML 1.1 (PyYAML's default) reads `on`, `off`, `yes`, `no` as booleans, so
    `on: dining_table` or `state: off` would silently become `True: ...`/`False`.
    """


_SceneYamlLoader.yaml_implicit_resolvers = {
    key: [(tag, regex) for tag, regex in resolvers if tag != "tag:yaml.org,2002:bool"]
    for key, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_SceneYamlLoader.add_implicit_resolver(
    "tag:yaml.org,2002:bool",
    re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"),
    list("tTfF"),
)


def parse_yaml(text: str, what: str = "the scene document") -> Any:
    """Parse YAML text with YAML 1.2 booleans (`state: off` stays a word); raise
    `InvalidInput` naming `what` when it is not YAML."""
    try:
        return yaml.load(text, Loader=_SceneYamlLoader)  # noqa: S506 - a SafeLoader subclass
    except yaml.YAMLError as exc:
        raise InvalidInput(f"{what} is not valid YAML: {exc}") from exc


def parse_scene_yaml(text: str) -> Any:
    """Parse a scene document's YAML text (YAML 1.2 booleans); raise `InvalidInput`."""
    return parse_yaml(text)


# --- the seed scenes ----------------------------------------------------------------

SCENES_DIR = Path(__file__).resolve().parents[3] / "graph_schema" / "scenes"
"""The seed worlds shipped with safeplan (`home`, `hospital`, `office`)."""


def seed_scene_names(directory: Path = SCENES_DIR) -> list[str]:
    return sorted(p.stem for p in directory.glob("*.yaml"))


def parse_document(raw: Any, prefix: tuple[str | int, ...] = ("body", "document")) -> SceneDocument:
    """Validate a scene document and its references; raise `InvalidInput` with paths."""
    try:
        doc = SceneDocument.model_validate(raw)
    except ValidationError as exc:
        raise InvalidInput(
            f"{exc.error_count()} error(s) in the scene document",
            errors=field_errors(exc.errors(include_url=False), prefix),
        ) from None
    check_references(doc, prefix)
    return doc


def seed_document(name: str, directory: Path = SCENES_DIR) -> SceneDocument:
    path = directory / f"{name}.yaml"
    if name not in seed_scene_names(directory):
        raise NotFound(
            f"no seed scene named {name!r}; known: {', '.join(seed_scene_names(directory))}"
        )
    return parse_document(parse_scene_yaml(path.read_text(encoding="utf-8")), prefix=(name,))
