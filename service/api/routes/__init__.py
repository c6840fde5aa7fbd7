"""One module per resource: health, plans, materials, jobs."""
