"""ikgen: symbolic analytic inverse-kinematics code generator."""

__version__ = "0.1.0"
