"""The API's JSON answer, shared by the API and the console's routes (so neither imports the other)."""

from __future__ import annotations

import json
from typing import Any

from starlette.responses import Response


def json_response(status: int, body: Any, headers: dict[str, str] | None = None) -> Response:
    """A JSON answer (``json.dumps`` as the old server wrote it: NaN stays legal for status figures)."""
    data = json.dumps(body).encode()
    return Response(data, status_code=status, media_type="application/json",
                    headers={"Cache-Control": "no-store", **(headers or {})})
