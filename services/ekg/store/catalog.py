"""The named Cypher queries of `graph_schema/queries/`.

One query a file. A file's header comment says what it does, whether it reads or
writes (`// @mode read|write`) and declares every parameter
(`// @param name type  description`, a `?` after the type allows null). Where an
engine needs other text, `NAME.<backend>.cypher` sits beside `NAME.cypher` and wins
for that backend. Python never builds Cypher: it picks a file by name and passes
parameters.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

from services.contracts.errors import InvalidInput, NotFound
from services.settings import REPO_ROOT

QUERIES_DIR = REPO_ROOT / "graph_schema" / "queries"
SCHEMA_DIR = REPO_ROOT / "graph_schema"

ParamType = Literal["string", "integer", "float", "boolean", "list", "map"]
_PARAM_RE = re.compile(r"^//\s*@param\s+([A-Za-z_][A-Za-z0-9_]*)\s+(\w+)(\??)\s*(.*)$")
_MODE_RE = re.compile(r"^//\s*@mode\s+(read|write)\s*$")
_USED_RE = re.compile(r"\$([A-Za-z_][A-Za-z0-9_]*)")
_PY_TYPES: dict[str, tuple[type, ...]] = {
    "string": (str,),
    "integer": (int,),
    "float": (float, int),
    "boolean": (bool,),
    "list": (list,),
    "map": (dict,),
}


@dataclass(frozen=True)
class QueryParam:
    """A declared parameter of a named query."""

    name: str
    type: ParamType
    nullable: bool
    description: str

    def accepts(self, value: Any) -> bool:
        if value is None:
            return self.nullable
        if isinstance(value, bool) and self.type != "boolean":
            return False  # a bool is an int in Python; never in a query
        return isinstance(value, _PY_TYPES[self.type])


@dataclass(frozen=True)
class NamedQuery:
    """One query file: its text for the chosen backend and its declared contract."""

    name: str
    description: str
    mode: Literal["read", "write"]
    params: tuple[QueryParam, ...]
    text: str
    path: Path

    def check_params(self, params: Mapping[str, Any]) -> dict[str, Any]:
        """Return `params` when they match the declaration; raise `InvalidInput`."""
        declared = {p.name: p for p in self.params}
        errors: list[dict[str, Any]] = []
        for missing in sorted(declared.keys() - params.keys()):
            errors.append(_param_error(missing, f"missing parameter {missing!r}", "missing"))
        for extra in sorted(params.keys() - declared.keys()):
            errors.append(
                _param_error(extra, f"query {self.name!r} has no parameter {extra!r}", "extra")
            )
        for key in sorted(declared.keys() & params.keys()):
            param = declared[key]
            if problem := _value_problem(params[key], key):
                where, msg = problem
                errors.append(
                    {"loc": ["body", "params", *where], "path": f"params.{_dotted(where)}",
                     "msg": msg, "type": "value"}
                )  # fmt: skip
            elif not param.accepts(params[key]):
                errors.append(
                    _param_error(
                        key,
                        f"parameter {key!r} must be a {param.type}"
                        + (" or null" if param.nullable else "")
                        + f", got {type(params[key]).__name__}",
                        "type",
                    )
                )
        if errors:
            raise InvalidInput(f"bad parameters for query {self.name!r}", errors=errors)
        return dict(params)


_IDENTIFIER = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_INT64 = 2**63
_MAX_PARAM_DEPTH = 8


def _value_problem(value: Any, name: str, depth: int = 0) -> tuple[list[str | int], str] | None:
    """Why a parameter value cannot travel to the database, with where in it: only
    JSON values, map keys that are Cypher identifiers, 64-bit integers, finite floats,
    text without NUL, a few levels of nesting."""
    loc: list[str | int] = [name]
    if depth > _MAX_PARAM_DEPTH:
        return loc, f"nested deeper than {_MAX_PARAM_DEPTH} levels"
    if value is None or isinstance(value, bool):
        return None
    if isinstance(value, int):
        return None if -_INT64 <= value < _INT64 else (loc, "integer out of the 64-bit range")
    if isinstance(value, float):
        return None if math.isfinite(value) else (loc, f"{value} is not a finite number")
    if isinstance(value, str):
        return None if "\x00" not in value else (loc, "text cannot contain NUL (\\x00)")
    if isinstance(value, list):
        for i, item in enumerate(value):
            if problem := _value_problem(item, name, depth + 1):
                return [name, i, *problem[0][1:]], problem[1]
        return None
    if isinstance(value, dict):
        for key, item in value.items():
            if not isinstance(key, str) or not _IDENTIFIER.match(key):
                return loc, f"map key {key!r} must be a Cypher identifier (letters, digits, _)"
            if problem := _value_problem(item, name, depth + 1):
                return [name, key, *problem[0][1:]], problem[1]
        return None
    return loc, f"a {type(value).__name__} cannot be a query parameter"


def _dotted(loc: list[str | int]) -> str:
    return "".join(
        f"[{p}]" if isinstance(p, int) else (f".{p}" if i else p) for i, p in enumerate(loc)
    )


def _param_error(name: str, msg: str, kind: str) -> dict[str, Any]:
    return {"loc": ["body", "params", name], "path": f"params.{name}", "msg": msg, "type": kind}


def parse_query_file(path: Path, name: str) -> NamedQuery:
    """Read one query file and check its header against the parameters it uses."""
    text = path.read_text(encoding="utf-8")
    description: list[str] = []
    params: list[QueryParam] = []
    mode: Literal["read", "write"] | None = None
    for line in text.splitlines():
        stripped = line.strip()
        if not stripped.startswith("//"):
            continue
        if m := _MODE_RE.match(stripped):
            mode = "read" if m.group(1) == "read" else "write"
        elif m := _PARAM_RE.match(stripped):
            ptype = m.group(2)
            if ptype not in _PY_TYPES:
                raise ValueError(f"{path}: parameter {m.group(1)!r} has unknown type {ptype!r}")
            params.append(QueryParam(m.group(1), ptype, m.group(3) == "?", m.group(4).strip()))  # type: ignore[arg-type]
        elif not stripped.startswith("// @"):
            description.append(stripped.lstrip("/").strip())
    if mode is None:
        raise ValueError(f"{path}: no '// @mode read|write' line")
    body = "\n".join(ln for ln in text.splitlines() if not ln.strip().startswith("//"))
    used = set(_USED_RE.findall(body))
    declared = {p.name for p in params}
    if used != declared:
        raise ValueError(
            f"{path}: parameters used {sorted(used)} differ from those declared {sorted(declared)}"
        )
    return NamedQuery(
        name, " ".join(d for d in description if d), mode, tuple(params), body.strip(), path
    )


class QueryCatalog:
    """Every named query, with the dialect variant of one backend chosen."""

    def __init__(self, backend: str, directory: Path = QUERIES_DIR) -> None:
        self.backend = backend
        self.directory = directory
        self._queries: dict[str, NamedQuery] = {}
        for path in sorted(directory.glob("*.cypher")):
            parts = path.name.split(".")
            if len(parts) == 2:
                self._queries.setdefault(parts[0], parse_query_file(path, parts[0]))
            elif len(parts) == 3 and parts[1] == backend:
                self._queries[parts[0]] = parse_query_file(path, parts[0])
        for path in sorted(directory.glob("*.cypher")):
            parts = path.name.split(".")
            if len(parts) == 2:
                continue
            base = parts[0]
            if not (directory / f"{base}.cypher").exists():
                raise ValueError(f"{path}: a dialect variant needs the portable {base}.cypher")

    def get(self, name: str) -> NamedQuery:
        try:
            return self._queries[name]
        except KeyError:
            raise NotFound(f"no query named {name!r}") from None

    def public(self, name: str) -> NamedQuery:
        """A query a client may run over HTTP: read-only ones only."""
        query = self._queries.get(name)
        if query is None or query.mode != "read":
            known = ", ".join(q.name for q in self.read_queries())
            raise NotFound(f"no read query named {name!r}; known: {known}")
        return query

    def read_queries(self) -> list[NamedQuery]:
        return [q for q in self._queries.values() if q.mode == "read"]

    def all(self) -> list[NamedQuery]:
        return list(self._queries.values())


def schema_statements(backend: str) -> list[str]:
    """The statements of `graph_schema/schema[.backend].cypher`, one a line."""
    path = SCHEMA_DIR / f"schema.{backend}.cypher"
    if not path.exists():
        path = SCHEMA_DIR / "schema.cypher"
    return [
        line.strip()
        for line in path.read_text(encoding="utf-8").splitlines()
        if line.strip() and not line.strip().startswith("//")
    ]
