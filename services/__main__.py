"""`python -m services serve ekg [--host H] [--port P]`: run one service with uvicorn.

This is the command of the Docker image (one image, the argument picks the service).
"""

from __future__ import annotations

from typing import Annotated

import typer
import uvicorn

from services.settings import ServiceSettings, ValidatorSettings, settings_of
from services.stack import SERVICES

cli = typer.Typer(add_completion=False, help="Run one safeplan service.")


@cli.command()
def serve(
    service: Annotated[str, typer.Argument(help=f"one of: {', '.join(SERVICES)}")],
    host: Annotated[str, typer.Option(help="interface to bind")] = "127.0.0.1",
    port: Annotated[int | None, typer.Option(help="port (default: the service's own)")] = None,
) -> None:
    spec = SERVICES.get(service)
    if spec is None:
        raise typer.BadParameter(f"unknown service {service!r}; known: {', '.join(SERVICES)}")
    workers = settings_of(ValidatorSettings).validator_workers if spec.name == "validator" else 1
    uvicorn.run(
        spec.app,
        host=host,
        port=port or 8000 + spec.offset,
        log_level=settings_of(ServiceSettings).log_level,
        access_log=False,
        workers=workers,
    )


@cli.command()
def version() -> None:
    """Print the version."""
    typer.echo("safeplan 0.1.0")


if __name__ == "__main__":
    cli()
