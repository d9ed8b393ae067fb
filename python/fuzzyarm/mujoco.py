"""Deprecated: moved to :mod:`fuzzyarm.sim.mujoco` (this alias is removed in 0.3)."""

from ._deprecated import alias

alias(__name__)
