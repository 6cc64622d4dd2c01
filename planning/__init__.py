"""Task planning from the knowledge base (PDDL generation, solving, policies)."""
