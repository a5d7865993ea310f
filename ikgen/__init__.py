"""ikgen: symbolic analytic inverse-kinematics code generator."""

__version__ = "0.1.0"


def compile(spec, lang: str = "c", tol: float = 1e-6):  # noqa: A001 - the documented API name
    """Build and load the compiled solver of ``spec``; see ``ikgen.compile``'s module docs."""
    from .native import compile as _compile

    return _compile(spec, lang=lang, tol=tol)
