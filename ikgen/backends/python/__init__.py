"""The Python backend: a standalone module (standard library only) a robot."""

from .printer import MathPrinter, load_module, render_python

__all__ = ["MathPrinter", "load_module", "render_python"]
