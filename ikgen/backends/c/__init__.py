"""The C backend: a C99 solver (<math.h> only), its Python binding and loader; ``native`` builds, loads
and checks it (``ikgen.compile``)."""

from .printer import CMathPrinter, render_c

__all__ = ["CMathPrinter", "render_c"]
