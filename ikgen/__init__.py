"""ikgen: symbolic analytic inverse-kinematics code generator."""

from .version import __version__

__all__ = ["__version__", "compile"]


def compile(spec, lang: str = "c", tol: float = 1e-5, check: bool = True, method: str = "auto"):  # noqa: A001
    """Build, check and load the compiled solver of ``spec`` (see ``ikgen.backends.c.native.compile``)."""
    from .backends.c.native import compile as _compile

    return _compile(spec, lang=lang, tol=tol, check=check, method=method)
