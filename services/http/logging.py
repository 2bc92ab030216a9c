"""Logging of every service: structlog, one line an event, plain tracebacks (no locals)."""

from __future__ import annotations

import logging
import re
from typing import Any

import structlog

_TOKEN = re.compile(r"(token=)[^&\s\"']+", re.IGNORECASE)


def redact(value: Any) -> Any:
    """A string with every `token=...` query value masked (other values unchanged)."""
    return _TOKEN.sub(r"\1***", value) if isinstance(value, str) else value


class RedactTokens(logging.Filter):
    """Masks `?token=` in uvicorn's lines: it logs each WebSocket's path with its query
    ("WebSocket /plan/sessions/…/dialogue?token=…" [accepted]) at INFO."""

    def filter(self, record: logging.LogRecord) -> bool:
        record.msg = redact(record.msg)
        if isinstance(record.args, tuple):
            record.args = tuple(redact(a) for a in record.args)
        elif isinstance(record.args, dict):
            record.args = {k: redact(v) for k, v in record.args.items()}
        return True


def configure_logging(level: str) -> None:
    for name in ("uvicorn.error", "uvicorn.access"):
        logger = logging.getLogger(name)
        if not any(isinstance(f, RedactTokens) for f in logger.filters):
            logger.addFilter(RedactTokens())
    structlog.configure(
        processors=[
            structlog.processors.add_log_level,
            structlog.processors.TimeStamper(fmt="%Y-%m-%d %H:%M:%S", utc=True),
            structlog.processors.format_exc_info,
            structlog.dev.ConsoleRenderer(
                colors=False, exception_formatter=structlog.dev.plain_traceback
            ),
        ],
        wrapper_class=structlog.make_filtering_bound_logger(
            logging.getLevelNamesMapping().get(level.upper(), logging.INFO)
        ),
        cache_logger_on_first_use=True,
    )
