# One image for every safeplan service; the command picks the service:
#   docker run safeplan serve ekg --host 0.0.0.0 --port 8001
FROM python:3.11-slim AS base

ENV PYTHONDONTWRITEBYTECODE=1 \
    PYTHONUNBUFFERED=1 \
    PIP_NO_CACHE_DIR=1 \
    PIP_DISABLE_PIP_VERSION_CHECK=1

# The falkordb-bin wheel's module links libgomp (OpenMP); curl serves the healthchecks.
RUN apt-get update \
    && apt-get install -y --no-install-recommends libgomp1 curl \
    && rm -rf /var/lib/apt/lists/*

RUN useradd --create-home --uid 10001 safeplan
WORKDIR /app

# Dependencies first, so a code change does not reinstall them. No torch: the
# validator evaluates the committed GAT weights with numpy; torch (the `gnn` extra)
# is only for `make train-gat`, on a development machine.
COPY pyproject.toml README.md ./
COPY services/__init__.py services/__init__.py
RUN pip install ".[bridge]" && pip uninstall -y safeplan

COPY services/ services/
COPY graph_schema/ graph_schema/
COPY prompts/ prompts/
COPY api/ api/
# Editable: the services read graph_schema/ and api/ beside the package, in /app.
RUN pip install --no-deps -e . \
    && python -c "import services.ekg.app, services.validator.app, services.bridge.app"

USER safeplan
ENV SAFEPLAN_DATA_DIR=/app/.data
EXPOSE 8000 8001 8002 8003
ENTRYPOINT ["python", "-m", "services"]
CMD ["serve", "ekg", "--host", "0.0.0.0", "--port", "8001"]
