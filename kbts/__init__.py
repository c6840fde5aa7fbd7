"""Knowledge-based technology system: masonry knowledge from wall plans to robot programs (layer 2)."""
