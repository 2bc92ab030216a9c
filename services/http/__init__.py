"""The HTTP edge every service shares: the app factory, the request guard, errors,
auth, metrics, probes and OpenAPI on the server side; the client base on the other."""
