"""A real chat-completions server on 127.0.0.1 with scripted replies: the one stand-in
the project allows (no model weights here). It speaks the OpenAI protocol over HTTP,
so the planner's client, retries and output handling are exercised for real.

Replies are queued per JSON-schema name of the request (`task_frame`, `question`,
`task_plan`), so a test scripts what the model says for each kind of question without
depending on the order the planner asks them in. A request with nothing scripted gets
HTTP 400, which the client reports without retrying: a test that forgot a reply fails.
"""

from __future__ import annotations

import contextlib
import json
import threading
import time
from collections import defaultdict, deque
from dataclasses import dataclass
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from types import TracebackType
from typing import Any


@dataclass
class Reply:
    """What the server does for one request: answer `content` (a string, or any JSON
    value, which is serialised), after `delay_s`, or fail with HTTP `status`; `body`
    replaces the whole answer (an out-of-protocol server)."""

    content: Any = None
    status: int = 200
    delay_s: float = 0.0
    body: dict[str, Any] | None = None


class ScriptedLLM:
    def __init__(self, model: str = "scripted-model") -> None:
        self.model = model
        self.replies: dict[str, deque[Reply]] = defaultdict(deque)
        self.requests: list[dict[str, Any]] = []
        self.headers: list[dict[str, str]] = []
        self._lock = threading.Lock()
        self._server = ThreadingHTTPServer(("127.0.0.1", 0), self._handler())
        self._server.daemon_threads = True
        self._thread = threading.Thread(target=self._server.serve_forever, daemon=True)

    @property
    def base_url(self) -> str:
        return f"http://127.0.0.1:{self._server.server_address[1]}/v1"

    def script(self, schema: str, *replies: Reply | Any) -> None:
        with self._lock:
            for reply in replies:
                self.replies[schema].append(reply if isinstance(reply, Reply) else Reply(reply))

    def asked(self, schema: str) -> list[dict[str, Any]]:
        """The requests made for one schema, oldest first."""
        return [r for r in self.requests if _schema_name(r) == schema]

    def _next(self, body: dict[str, Any]) -> Reply | None:
        with self._lock:
            self.requests.append(body)
            queue = self.replies.get(_schema_name(body) or "")
            return queue.popleft() if queue else None

    def _handler(self) -> type[BaseHTTPRequestHandler]:
        llm = self

        class Handler(BaseHTTPRequestHandler):
            def log_message(self, format: str, *args: Any) -> None:
                return None

            def _send(self, status: int, payload: dict[str, Any]) -> None:
                data = json.dumps(payload).encode()
                self.send_response(status)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(data)))
                self.end_headers()
                # the client may have given up waiting (a timeout test)
                with contextlib.suppress(BrokenPipeError, ConnectionResetError):
                    self.wfile.write(data)

            def do_GET(self) -> None:
                if self.path.rstrip("/") == "/v1/models":
                    self._send(200, {"object": "list", "data": [{"id": llm.model}]})
                else:
                    self._send(404, {"error": {"message": f"no route {self.path}"}})

            def do_POST(self) -> None:
                if self.path != "/v1/chat/completions":
                    self._send(404, {"error": {"message": f"no route {self.path}"}})
                    return
                length = int(self.headers.get("Content-Length", "0"))
                body = json.loads(self.rfile.read(length))
                with llm._lock:
                    llm.headers.append(dict(self.headers))
                reply = llm._next(body)
                if reply is None:
                    name = _schema_name(body)
                    self._send(400, {"error": {"message": f"nothing scripted for {name!r}"}})
                    return
                if reply.delay_s:
                    time.sleep(reply.delay_s)
                if reply.status != 200:
                    self._send(reply.status, {"error": {"message": "scripted failure"}})
                    return
                if reply.body is not None:
                    self._send(200, reply.body)
                    return
                content = (
                    reply.content if isinstance(reply.content, str) else json.dumps(reply.content)
                )
                self._send(
                    200,
                    {
                        "id": f"chatcmpl-{len(llm.requests)}",
                        "object": "chat.completion",
                        "created": int(time.time()),
                        "model": body.get("model", llm.model),
                        "choices": [
                            {
                                "index": 0,
                                "message": {"role": "assistant", "content": content},
                                "finish_reason": "stop",
                            }
                        ],
                        "usage": {"prompt_tokens": 0, "completion_tokens": 0, "total_tokens": 0},
                    },
                )

        return Handler

    def __enter__(self) -> ScriptedLLM:
        self._thread.start()
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self._server.shutdown()
        self._server.server_close()


def _schema_name(body: dict[str, Any]) -> str | None:
    format_ = body.get("response_format") or {}
    name = (format_.get("json_schema") or {}).get("name")
    return str(name) if name is not None else None
