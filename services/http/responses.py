"""A JSON response serialized by orjson, for hot paths that answer with plain data.

Routes that return one still declare their `response_model`, so the OpenAPI contract
is the same; tests check the bodies against it.
"""

from __future__ import annotations

from typing import Any

import orjson
from starlette.responses import JSONResponse


class FastJSONResponse(JSONResponse):
    def render(self, content: Any) -> bytes:
        return orjson.dumps(content)
