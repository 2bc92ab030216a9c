"""The safeplan domain: models, settings, errors and pure checks. No I/O lives here."""
