"""Robot families: which joints a pattern solves, recognised from the axes alone."""

from .decompose import Decomposition, NoDecomposition, PoseSymbols, choose_decomposition

__all__ = ["Decomposition", "NoDecomposition", "PoseSymbols", "choose_decomposition"]
