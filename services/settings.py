"""Settings: `SAFEPLAN_*` variables (and an optional `.env`), read once per process.

One class per service on a shared base: `ServiceSettings` holds what every service
reads (where the others are, the token, the request limits, Redis, logging);
`EKGSettings`, `PlannerSettings`, `ValidatorSettings` and `BridgeSettings` add their
own. `Settings` has them all, for the tools that start or test the whole stack.
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal, TypeVar

from pydantic import Field, SecretStr, field_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

REPO_ROOT = Path(__file__).resolve().parents[1]

_EMPTY_IS_UNSET = (
    "token",
    "llm_api_key",
    "redis_url",
    "neo4j_uri",
    "neo4j_database",
    "scene",
    "bag_dir",
    "supervisor_state",
)


def _unset_if_empty(value: object) -> object:
    """`SAFEPLAN_TOKEN=` (compose's `${SAFEPLAN_TOKEN:-}`) means no token, not the empty
    token that no client could ever present."""
    if isinstance(value, str) and not value.strip():
        return None
    return value


ABLATIONS = ("ercp", "grounding", "attention", "monitor", "validation")
"""What `SAFEPLAN_ABLATE` can switch off: the planner's questions (it takes the first
candidate), the EKG grounding of names (names as written), the GAT (uniform
attention), the runtime monitor (readings recorded, never acted on), the validation
(plans approved as generated)."""


class ServiceSettings(BaseSettings):
    """What every service reads."""

    model_config = SettingsConfigDict(env_prefix="SAFEPLAN_", env_file=".env", extra="ignore")

    # where the services are (the stack sets them)
    planner_url: str = "http://127.0.0.1:8000"
    ekg_url: str = "http://127.0.0.1:8001"
    validator_url: str = "http://127.0.0.1:8002"
    bridge_url: str = "http://127.0.0.1:8003"
    http_timeout_s: float = Field(5.0, gt=0)

    # the request edge
    token: SecretStr | None = Field(
        None, description="bearer token every endpoint but /healthz and /readyz needs"
    )
    max_body_bytes: int = Field(
        1 << 20, ge=1024, description="largest request body; more is refused with 413"
    )

    # Redis (EKG streams, planner sessions) and the embedded database it defaults to
    falkordb_url: str = Field(
        "redis://127.0.0.1:6390",
        description="FalkorDB server; when it does not answer the EKG starts the embedded one",
    )
    redis_url: str | None = Field(None, description="Redis for streams and sessions")
    graph_name: str = Field(
        "ekg", description="FalkorDB graph key / Neo4j database name; prefixes the Redis keys"
    )
    data_dir: Path = Field(REPO_ROOT / ".data", description="where the embedded database lives")

    supervisor_state: Path | None = Field(
        None, description="the stack's supervision file (the stack sets it): read by /healthz"
    )
    log_level: str = "info"

    ablate: str = Field(
        "",
        description="EVALUATION ONLY, never in a deployment: parts switched off to measure "
        f"what they are worth, comma-separated, of {', '.join(ABLATIONS)}",
    )

    @field_validator("ablate")
    @classmethod
    def _known_parts(cls, value: str) -> str:
        parts = [p.strip() for p in value.split(",") if p.strip()]
        unknown = [p for p in parts if p not in ABLATIONS]
        if unknown:
            raise ValueError(f"unknown parts {unknown}: the ablations are {', '.join(ABLATIONS)}")
        return ",".join(sorted(set(parts)))

    def ablated(self, part: str) -> bool:
        """This part is switched off (an ablation of the evaluation)."""
        assert part in ABLATIONS, part
        return part in self.ablate.split(",")

    @field_validator(*_EMPTY_IS_UNSET, mode="before", check_fields=False)
    @classmethod
    def _empty_is_unset(cls, value: object) -> object:
        return _unset_if_empty(value)

    @property
    def effective_redis_url(self) -> str:
        """Redis for streams: the embedded FalkorDB server unless one is configured."""
        return self.redis_url or self.falkordb_url


class EKGSettings(ServiceSettings):
    """The EKG service: its graph store, scene, observation ingest and events."""

    graph_backend: Literal["falkordb", "neo4j"] = "falkordb"
    embedded_db: bool = Field(True, description="start the embedded FalkorDB if none answers")
    db_port: int = Field(6390, description="port of the embedded FalkorDB/Redis server")
    neo4j_uri: str | None = None
    neo4j_user: str = "neo4j"
    neo4j_password: SecretStr = SecretStr("neo4j")
    neo4j_database: str | None = Field(None, description="Neo4j database (default: the server's)")
    query_timeout_s: float = Field(5.0, gt=0)
    db_max_connections: int = Field(
        64, ge=2, le=10_000, description="connections to FalkorDB; a burst beyond waits for one"
    )
    max_bulk_body_bytes: int = Field(
        32 << 20,
        ge=1024,
        description="largest body of the bulk routes: a scene document (POST /ekg/scene) "
        "and an observation batch of up to 10,000 (POST /ekg/observations)",
    )
    scene: str | None = Field(None, description="seed scene the EKG loads at start")
    scene_on_start: Literal["if_empty", "replace"] = Field(
        "if_empty",
        description="load SAFEPLAN_SCENE only into an empty graph, or replace what is there",
    )
    ingest_batch_size: int = Field(2000, ge=1, le=100_000)
    ingest_block_ms: int = Field(50, ge=1)
    dedup_ttl_s: int = Field(7 * 24 * 3600, ge=60, description="how long (sensor_id, seq) is kept")
    ingest_max_attempts: int = Field(
        3, ge=1, le=100, description="tries before a queued observation is dead-lettered"
    )
    max_stamp_skew_s: float = Field(
        5.0, ge=0.0, le=3600.0, description="how far ahead of the EKG's clock a stamp may be"
    )
    default_min_obstacle_distance_m: float = Field(
        0.7, gt=0, description="used when the scene has no robot: corridors narrower are blocked"
    )
    default_max_handling_temperature_c: float = Field(85.0, description="V_temp default limit")
    events_maxlen: int = Field(10_000, ge=100, description="change events kept in the stream")


class PlannerSettings(ServiceSettings):
    """The planner: its language model backend, dialogues and plan selection."""

    llm_backend: Literal["rules", "openai"] = Field(
        "rules", description="who analyses and writes plans"
    )
    llm_base_url: str = Field(
        "http://127.0.0.1:8100/v1", description="an OpenAI-compatible server (vLLM)"
    )
    llm_model: str = Field(
        "Qwen/Qwen2.5-7B-Instruct", description="the model name the server serves"
    )
    llm_api_key: SecretStr | None = None
    llm_timeout_s: float = Field(30.0, gt=0)
    llm_retries: int = Field(2, ge=0, le=10, description="retries on a timeout or a 5xx answer")
    llm_temperature: float = Field(0.0, ge=0.0, le=2.0)
    session_ttl_s: int = Field(600, ge=10, description="a dialogue expires after this long silent")
    plan_ttl_s: int = Field(7 * 24 * 3600, ge=60, description="how long finished plans are kept")
    knowledge_cache: bool = Field(
        True, description="keep the EKG's catalogue between change events (planner)"
    )
    selection_alpha: float = Field(
        0.2, ge=0.0, le=1.0, description="T' = (1-α)T + αI learning rate"
    )


class ValidatorSettings(ServiceSettings):
    """The validator: how much work it takes at once, and where it does it."""

    validator_threads: int = Field(
        2, ge=1, le=64, description="threads the checks, routes and the GAT run in"
    )
    validator_max_pending: int = Field(
        32,
        ge=1,
        le=10_000,
        description="requests a worker holds (running or waiting); beyond, 429 + Retry-After",
    )
    validator_workers: int = Field(
        1, ge=1, le=32, description="worker processes `services serve validator` starts"
    )
    world_cache: bool = Field(
        True,
        description="keep the hazard rules (static: they change with the scene) between reads",
    )


class BridgeSettings(ServiceSettings):
    """The bridge: bag replays and simulated executions."""

    bag_dir: Path | None = Field(
        None, description="when set, replays read bags under this folder only"
    )
    bridge_max_executions: int = Field(
        4, ge=1, le=64, description="simulations running at once (each a PyBullet client)"
    )
    bridge_max_sim_s: float = Field(
        900.0, gt=0, description="an execution still running after this much simulated time aborts"
    )


class Settings(EKGSettings, PlannerSettings, ValidatorSettings, BridgeSettings):
    """Every setting of every service: for the tools that start or test the whole stack."""


S = TypeVar("S", bound=ServiceSettings)


_READ: dict[type[ServiceSettings], ServiceSettings] = {}


def settings_of(kind: type[S]) -> S:
    """A service's settings, read once per process."""
    if kind not in _READ:
        _READ[kind] = kind()
    found = _READ[kind]
    assert isinstance(found, kind)
    return found


def get_settings() -> Settings:
    return settings_of(Settings)


__all__ = [
    "REPO_ROOT",
    "BridgeSettings",
    "EKGSettings",
    "PlannerSettings",
    "ServiceSettings",
    "Settings",
    "ValidatorSettings",
    "get_settings",
    "settings_of",
]
