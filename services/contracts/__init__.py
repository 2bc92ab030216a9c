"""The wire contracts: what crosses HTTP, one module a service (ekg, planner,
validator, bridge) and the shared ones (plan, errors, wire). Pydantic models and their
validation only: no I/O, no logic; `api/` is generated from them."""
