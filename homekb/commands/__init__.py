"""Subcommands of the ``homekb`` command line, one module each with ``register(commands)``."""
