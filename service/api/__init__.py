"""The HTTP edge: routes under ``/v1`` (one module per resource) and their dependencies."""
