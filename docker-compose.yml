# The full stack on Neo4j and Redis: `make up` (docker compose up -d --build), `make down`.
# The EKG reads its graph from Neo4j and keeps streams and dialogue sessions in Redis.
# The planner and the bridge join this file as they land.

x-safeplan-env: &safeplan-env
  SAFEPLAN_GRAPH_BACKEND: neo4j
  SAFEPLAN_NEO4J_URI: bolt://neo4j:7687
  SAFEPLAN_NEO4J_USER: neo4j
  SAFEPLAN_NEO4J_PASSWORD: ${SAFEPLAN_NEO4J_PASSWORD:-safeplan-dev-password}
  SAFEPLAN_REDIS_URL: redis://redis:6379/0
  SAFEPLAN_EMBEDDED_DB: "false"
  SAFEPLAN_EKG_URL: http://ekg:8001
  SAFEPLAN_VALIDATOR_URL: http://validator:8002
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
      test: ["CMD", "curl", "-fsS", "http://localhost:8001/healthz"]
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
      test: ["CMD", "curl", "-fsS", "http://localhost:8002/healthz"]
      interval: 5s
      timeout: 3s
      retries: 20
      start_period: 20s

volumes:
  neo4j-data:
  redis-data:
