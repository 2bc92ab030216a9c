"""Secrets stay out of the logs."""

from __future__ import annotations

import logging

from services.http.logging import configure_logging


class Keep(logging.Handler):
    def __init__(self) -> None:
        super().__init__()
        self.lines: list[str] = []

    def emit(self, record: logging.LogRecord) -> None:
        self.lines.append(record.getMessage())


def test_websocket_tokens_are_masked_in_uvicorn_lines() -> None:
    configure_logging("info")
    configure_logging("info")  # idempotent: one filter, not two
    logger = logging.getLogger("uvicorn.error")
    keep = Keep()
    logger.addHandler(keep)
    old_level = logger.level
    logger.setLevel(logging.INFO)
    try:
        # exactly how uvicorn's WebSocket protocol logs an accepted connection
        logger.info(
            '%s - "WebSocket %s" [accepted]',
            "127.0.0.1:50000",
            "/plan/sessions/ab12/dialogue?token=s3cret-token&x=1",
        )
        logger.info("token=another-secret in the message itself")
    finally:
        logger.removeHandler(keep)
        logger.setLevel(old_level)
    assert keep.lines[0] == (
        '127.0.0.1:50000 - "WebSocket /plan/sessions/ab12/dialogue?token=***&x=1" [accepted]'
    )
    assert "another-secret" not in keep.lines[1]
    assert sum(type(f).__name__ == "RedactTokens" for f in logger.filters) == 1
