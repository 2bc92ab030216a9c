"""What every safeplan FastAPI service shares: errors, auth, metrics, the HTTP client."""
