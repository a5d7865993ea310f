"""Robot families: which joints a pattern solves, recognised from the axes alone.

One module per family (``position_task``, ``wrist_centre``, ``three_parallel``, ``orientation``,
``heading``, ``look_at``, ``direction_wrist``, ``level_arm``), the position families of a sub-chain
(``position``) and the wrists (``wrists``); ``registry`` holds the table of rules per task and
``choose_decomposition``; ``merged`` and ``reversal`` wrap a chain with joints that move together or
read from the tool to the base.
"""

from .base import Decomposition, NoDecomposition, PoseSymbols
from .registry import choose_decomposition

__all__ = ["Decomposition", "NoDecomposition", "PoseSymbols", "choose_decomposition"]
