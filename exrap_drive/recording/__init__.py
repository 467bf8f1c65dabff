"""Episode recording to MCAP (JSON messages with JSON Schema)."""
