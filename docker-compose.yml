# The full stack on Neo4j and Redis: `make up` (docker compose up -d --build), `make down`.
# The EKG reads its graph from Neo4j and keeps streams and dialogue sessions in Redis.
# The planner plans with the deterministic `rules` backend unless told otherwise; with
# a GPU, `docker compose --profile gpu up -d` adds a vLLM server, and
#   SAFEPLAN_LLM_BACKEND=openai SAFEPLAN_LLM_MODEL=Qwen/Qwen2.5-7B-Instruct \
#   docker compose --profile gpu up -d
# makes the planner use it (HF_TOKEN for gated models). The bridge replays bags from
# ./bags (mounted read-only at /data/bags: POST /bridge/replays {"bag": "/data/bags/..."})
# and runs plans in PyBullet (DIRECT mode: no display needed). Healthchecks probe /readyz:
# ready means what a service needs is there (the EKG: its store and its scene loaded),
# so `depends_on: service_healthy` never starts a service on an empty world.

x-safeplan-env: &safeplan-env
  SAFEPLAN_GRAPH_BACKEND: neo4j
  SAFEPLAN_NEO4J_URI: bolt://neo4j:7687
  SAFEPLAN_NEO4J_USER: neo4j
  SAFEPLAN_NEO4J_PASSWORD: ${SAFEPLAN_NEO4J_PASSWORD:-safeplan-dev-password}
  SAFEPLAN_REDIS_URL: redis://redis:6379/0
  SAFEPLAN_EMBEDDED_DB: "false"
  SAFEPLAN_EKG_URL: http://ekg:8001
  SAFEPLAN_VALIDATOR_URL: http://validator:8002
  SAFEPLAN_PLANNER_URL: http://planner:8000
  SAFEPLAN_BRIDGE_URL: http://bridge:8003
  SAFEPLAN_TOKEN: ${SAFEPLAN_TOKEN:-}
  SAFEPLAN_LOG_LEVEL: ${SAFEPLAN_LOG_LEVEL:-info}

services:
  neo4j:
    image: neo4j:5.26-community
    environment:
      NEO4J_AUTH: neo4j/${SAFEPLAN_NEO4J_PASSWORD:-safeplan-dev-password}
      NEO4J_server_memory_heap_initial__size: 512m
      NEO4J_server_memory_heap_max__size: 1g
    ports:
      - "7474:7474"
      - "7687:7687"
    volumes:
      - neo4j-data:/data
    healthcheck:
      test: ["CMD-SHELL", "wget -q --spider http://localhost:7474 || exit 1"]
      interval: 5s
      timeout: 5s
      retries: 30
      start_period: 20s

  redis:
    image: redis:7-alpine
    command: ["redis-server", "--appendonly", "yes", "--appendfsync", "everysec"]
    ports:
      - "6379:6379"
    volumes:
      - redis-data:/data
    healthcheck:
      test: ["CMD", "redis-cli", "ping"]
      interval: 5s
      timeout: 3s
      retries: 20

  ekg:
    build:
      context: .
      dockerfile: deploy/Dockerfile
    image: safeplan:latest
    command: ["serve", "ekg", "--host", "0.0.0.0", "--port", "8001"]
    environment:
      <<: *safeplan-env
      SAFEPLAN_SCENE: home
    ports:
      - "8001:8001"
    depends_on:
      neo4j:
        condition: service_healthy
      redis:
        condition: service_healthy
    healthcheck:
      test: ["CMD", "curl", "-fsS", "http://localhost:8001/readyz"]
      interval: 5s
      timeout: 3s
      retries: 20
      start_period: 10s

  validator:
    image: safeplan:latest
    build:
      context: .
      dockerfile: deploy/Dockerfile
    command: ["serve", "validator", "--host", "0.0.0.0", "--port", "8002"]
    environment:
      <<: *safeplan-env
    ports:
      - "8002:8002"
    depends_on:
      ekg:
        condition: service_healthy
    healthcheck:
      test: ["CMD", "curl", "-fsS", "http://localhost:8002/readyz"]
      interval: 5s
      timeout: 3s
      retries: 20
      start_period: 20s

  planner:
    image: safeplan:latest
    build:
      context: .
      dockerfile: deploy/Dockerfile
    command: ["serve", "planner", "--host", "0.0.0.0", "--port", "8000"]
    environment:
      <<: *safeplan-env
      SAFEPLAN_LLM_BACKEND: ${SAFEPLAN_LLM_BACKEND:-rules}
      SAFEPLAN_LLM_BASE_URL: ${SAFEPLAN_LLM_BASE_URL:-http://vllm:8000/v1}
      SAFEPLAN_LLM_MODEL: ${SAFEPLAN_LLM_MODEL:-Qwen/Qwen2.5-7B-Instruct}
      SAFEPLAN_LLM_API_KEY: ${SAFEPLAN_LLM_API_KEY:-}
      SAFEPLAN_SESSION_TTL_S: ${SAFEPLAN_SESSION_TTL_S:-600}
    ports:
      - "8000:8000"
    depends_on:
      ekg:
        condition: service_healthy
      validator:
        condition: service_healthy
    healthcheck:
      test: ["CMD", "curl", "-fsS", "http://localhost:8000/readyz"]
      interval: 5s
      timeout: 3s
      retries: 20
      start_period: 10s

  bridge:
    image: safeplan:latest
    build:
      context: .
      dockerfile: deploy/Dockerfile
    command: ["serve", "bridge", "--host", "0.0.0.0", "--port", "8003"]
    environment:
      <<: *safeplan-env
      SAFEPLAN_BAG_DIR: /data/bags
      SAFEPLAN_BRIDGE_MAX_EXECUTIONS: ${SAFEPLAN_BRIDGE_MAX_EXECUTIONS:-4}
    ports:
      - "8003:8003"
    volumes:
      - ./bags:/data/bags:ro
    depends_on:
      ekg:
        condition: service_healthy
      validator:
        condition: service_healthy
      planner:
        condition: service_healthy
    healthcheck:
      test: ["CMD", "curl", "-fsS", "http://localhost:8003/readyz"]
      interval: 5s
      timeout: 3s
      retries: 20
      start_period: 10s

  # An OpenAI-compatible model server for SAFEPLAN_LLM_BACKEND=openai; GPU hosts only.
  vllm:
    image: vllm/vllm-openai:${VLLM_TAG:-v0.6.4}
    profiles: ["gpu"]
    command:
      - "--model"
      - "${SAFEPLAN_LLM_MODEL:-Qwen/Qwen2.5-7B-Instruct}"
      - "--max-model-len"
      - "${VLLM_MAX_MODEL_LEN:-8192}"
    environment:
      HUGGING_FACE_HUB_TOKEN: ${HF_TOKEN:-}
    ipc: host
    ports:
      - "8100:8000"
    volumes:
      - hf-cache:/root/.cache/huggingface
    deploy:
      resources:
        reservations:
          devices:
            - driver: nvidia
              count: all
              capabilities: [gpu]
    healthcheck:
      test:
        - "CMD"
        - "python3"
        - "-c"
        - "import urllib.request; urllib.request.urlopen('http://localhost:8000/health')"
      interval: 10s
      timeout: 5s
      retries: 60
      start_period: 120s

volumes:
  neo4j-data:
  redis-data:
  hf-cache:
