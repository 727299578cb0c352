"""vmbeam: finite elements for slender elastic bodies of variable mass.

The program's verbs as functions: ``check``, ``modes`` and ``run`` take a deck (a file's path or
a dict of its tables) and ``set=`` overrides, and return dicts and NumPy arrays named as the
program's JSON and CSV outputs. Bad input raises ``InputError`` (a ``ValueError``) with
``key``, ``value`` and ``reason``.
"""
from ._vmbeam import InputError, check, modes, run

__all__ = ["InputError", "check", "modes", "run"]
