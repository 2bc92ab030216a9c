"""Settings of every safeplan service: one pydantic-settings class, `SAFEPLAN_` variables."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Literal

from pydantic import Field, SecretStr, field_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

REPO_ROOT = Path(__file__).resolve().parents[1]


class Settings(BaseSettings):
    """Read once per process from the environment (`SAFEPLAN_*`) and an optional `.env`."""

    model_config = SettingsConfigDict(env_prefix="SAFEPLAN_", env_file=".env", extra="ignore")

    # graph store
    graph_backend: Literal["falkordb", "neo4j"] = "falkordb"
    graph_name: str = Field("ekg", description="FalkorDB graph key / Neo4j database name")
    falkordb_url: str = Field(
        "redis://127.0.0.1:6390",
        description="FalkorDB server; when it does not answer the EKG starts the embedded one",
    )
    embedded_db: bool = Field(True, description="start the embedded FalkorDB if none answers")
    db_port: int = Field(6390, description="port of the embedded FalkorDB/Redis server")
    data_dir: Path = Field(REPO_ROOT / ".data", description="where the embedded database lives")
    neo4j_uri: str | None = None
    neo4j_user: str = "neo4j"
    neo4j_password: SecretStr = SecretStr("neo4j")
    neo4j_database: str | None = Field(None, description="Neo4j database (default: the server's)")
    redis_url: str | None = Field(None, description="Redis for streams and sessions")
    query_timeout_s: float = Field(5.0, gt=0)

    # service URLs (the stack sets them)
    planner_url: str = "http://127.0.0.1:8000"
    ekg_url: str = "http://127.0.0.1:8001"
    validator_url: str = "http://127.0.0.1:8002"
    bridge_url: str = "http://127.0.0.1:8003"
    http_timeout_s: float = Field(5.0, gt=0)
    max_body_bytes: int = Field(
        1 << 20, ge=1024, description="largest request body; more is refused with 413"
    )
    max_bulk_body_bytes: int = Field(
        32 << 20,
        ge=1024,
        description="largest body of the bulk routes: a scene document (POST /ekg/scene) "
        "and an observation batch of up to 10,000 (POST /ekg/observations)",
    )

    # security
    token: SecretStr | None = Field(
        None, description="bearer token every endpoint but /healthz needs"
    )

    # EKG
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

    # planner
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

    # bridge
    bag_dir: Path | None = Field(
        None, description="when set, replays read bags under this folder only"
    )
    bridge_max_executions: int = Field(
        4, ge=1, le=64, description="simulations running at once (each a PyBullet client)"
    )
    bridge_max_sim_s: float = Field(
        900.0, gt=0, description="an execution still running after this much simulated time aborts"
    )

    supervisor_state: Path | None = Field(
        None, description="the stack's supervision file (the stack sets it): read by /healthz"
    )

    log_level: str = "info"

    @field_validator(
        "token",
        "llm_api_key",
        "redis_url",
        "neo4j_uri",
        "neo4j_database",
        "scene",
        "bag_dir",
        "supervisor_state",
        mode="before",
    )
    @classmethod
    def _empty_is_unset(cls, value: object) -> object:
        """`SAFEPLAN_TOKEN=` (compose's `${SAFEPLAN_TOKEN:-}`) means no token, not the
        empty token that no client could ever present."""
        if isinstance(value, str) and not value.strip():
            return None
        return value

    @property
    def effective_redis_url(self) -> str:
        """Redis for streams: the embedded FalkorDB server unless one is configured."""
        return self.redis_url or self.falkordb_url


@lru_cache
def get_settings() -> Settings:
    return Settings()
