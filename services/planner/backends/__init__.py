"""Planner backends: the port and its adapters (rules, OpenAI-compatible)."""
