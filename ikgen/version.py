"""The package version (one place: ``ikgen.__version__`` and the generated files' headers read it)."""

__version__ = "0.1.0"
