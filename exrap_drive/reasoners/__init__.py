"""Who answers the "LLM" calls: the embedded reasoner (default) and language models."""
