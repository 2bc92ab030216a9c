"""The FalkorDB adapter's parameter encoder and reply decoder, on hand-made values."""

from __future__ import annotations

from typing import Any

import pytest
from falkordb.helpers import stringify_param_value
from hypothesis import given
from hypothesis import strategies as st

from services.contracts.errors import InvalidInput, SafeplanError
from services.ekg.store.falkordb import cypher_literal, decode_reply, params_header

scalars = st.one_of(
    st.none(),
    st.integers(min_value=-(2**62), max_value=2**62),
    st.floats(allow_nan=False, allow_infinity=False),
    st.text(max_size=40).filter(lambda t: "\x00" not in t),
)
values = st.recursive(
    scalars,
    lambda inner: st.one_of(
        st.lists(inner, max_size=5),
        st.dictionaries(
            st.text(min_size=1, max_size=8).filter(lambda k: "`" not in k and "\x00" not in k),
            inner,
            max_size=5,
        ),
    ),
    max_leaves=20,
)


@given(values)
def test_same_text_as_the_falkordb_client(value: Any) -> None:
    assert cypher_literal(value) == stringify_param_value(value)


def test_booleans_are_cypher_booleans() -> None:
    assert cypher_literal([True, False]) == "[true,false]"


@pytest.mark.parametrize(
    "bad",
    [float("nan"), float("inf"), {"a`b": 1}, {"": 1}, {"a\x00": 1}, object(), "nul\x00", ["\x00"]],
)
def test_what_cannot_be_a_parameter(bad: Any) -> None:
    with pytest.raises(InvalidInput):
        cypher_literal(bad)


def test_header() -> None:
    assert params_header({}) == ""
    assert params_header({"name": 'mug"', "n": 2}) == 'CYPHER name="mug\\"" n=2 '


def test_decode_compact_reply() -> None:
    reply = [
        [[1, "id"], [1, "props"], [1, "tags"]],
        [
            [
                [2, "mug"],
                [10, ["w", [5, "0.35"], "up", [4, "true"], "none", [1, None]]],
                [6, [[2, "a"], [3, 7]]],
            ]
        ],
        ["Cached execution: 0"],
    ]
    assert decode_reply(reply, "q") == [
        {"id": "mug", "props": {"w": 0.35, "up": True, "none": None}, "tags": ["a", 7]}
    ]
    assert decode_reply([["Nodes created: 1"]], "q") == []


def test_graph_entities_are_refused() -> None:
    with pytest.raises(SafeplanError, match="plain values"):
        decode_reply([[[1, "n"]], [[[8, [1, [0], []]]]], ["stats"]], "q")
