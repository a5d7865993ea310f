"""The errors a user can cause that are raised deep in the generator, defined apart from the modules
that raise them: the command line catches them without importing the derivation (and sympy) first,
so that a bad spec or option is reported in a fraction of a second."""

from __future__ import annotations

METHODS = ("auto", "analytic", "numeric", "general6r")  # derive's methods (see ikgen.derive.derive)
LANGUAGES = ("python", "c", "ikfast")  # the backends' languages (see ikgen.backends)


class NoDecomposition(Exception):
    """No analytic family fits this robot and task; the message says why."""


class CompilerNotFound(RuntimeError):
    """No C compiler on the machine (set $CC or install cc, gcc or clang)."""


class CompileFailed(RuntimeError):
    """The C compiler ran and failed (a broken $CC, say); the message has its first error line."""
