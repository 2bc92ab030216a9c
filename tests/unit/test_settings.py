"""Settings from the environment, as compose and the stack pass them."""

from __future__ import annotations

import pytest
from pydantic import ValidationError

from services.settings import Settings


def test_empty_variables_mean_unset(monkeypatch: pytest.MonkeyPatch) -> None:
    """compose writes `SAFEPLAN_TOKEN: ${SAFEPLAN_TOKEN:-}`: an empty value is no token
    (an empty token would lock every client out)."""
    monkeypatch.setenv("SAFEPLAN_TOKEN", "")
    monkeypatch.setenv("SAFEPLAN_LLM_API_KEY", " ")
    monkeypatch.setenv("SAFEPLAN_REDIS_URL", "")
    settings = Settings(_env_file=None)  # type: ignore[call-arg]
    assert settings.token is None and settings.llm_api_key is None
    assert settings.effective_redis_url == settings.falkordb_url


def test_values_are_checked(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("SAFEPLAN_TOKEN", "s3cret")
    assert Settings(_env_file=None).token.get_secret_value() == "s3cret"  # type: ignore[call-arg,union-attr]
    monkeypatch.setenv("SAFEPLAN_SELECTION_ALPHA", "1.5")
    with pytest.raises(ValidationError, match="selection_alpha"):
        Settings(_env_file=None)  # type: ignore[call-arg]
    monkeypatch.setenv("SAFEPLAN_SELECTION_ALPHA", "0.2")
    monkeypatch.setenv("SAFEPLAN_LLM_BACKEND", "gpt")
    with pytest.raises(ValidationError, match="llm_backend"):
        Settings(_env_file=None)  # type: ignore[call-arg]
