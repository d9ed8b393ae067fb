"""Deprecated: moved to :mod:`fuzzyarm.experiments.steps` (this alias is removed in 0.3)."""

from ._deprecated import alias

alias(__name__)
