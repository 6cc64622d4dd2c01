"""homekb: a KnowRob-style knowledge base and task planner for household robots."""

__version__ = "0.1.0"
