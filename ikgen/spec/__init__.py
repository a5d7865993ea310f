"""Load and validate YAML robot specs and convert them into the product-of-exponentials `Robot`.

A spec gives exactly one geometry form:

* ``dh``: a Denavit-Hartenberg table, ``convention: standard`` (distal) or ``modified`` (Craig);
* ``hp``: joint axes ``H`` (n) and offsets ``P`` (n + 1) at q = 0, optional ``R_tool``;
* ``chain``: URDF-like joint frames, each relative to the previous one (``xyz``, ``rpy``, ``axis``).

plus ``name`` and the optional ``task``, ``description``, ``source``, ``joints`` (dh/hp only) and
``tool`` (any form). Every problem is reported as one `SpecError` line: ``file: field.path: reason``.

Bounds: every number is finite and at most ``MAX_MAGNITUDE`` (1e6: metres, radians or a mimic
multiplier) in magnitude, except the components of a joint axis or a task direction, which may be
any finite numbers (only their direction is used). The YAML itself may nest at most ``MAX_DEPTH``
(100) levels and expand (aliases included) to at most ``MAX_NODES`` (100 000) nodes; a recursive
alias is refused. Real specs have a few hundred nodes and nest about five deep.

The package: ``schema`` (field types and models), ``errors`` (pydantic errors as one line),
``geometry`` (the geometry forms), ``assembly`` (cross-field checks, the Robot) and ``reading``
(safe YAML, the entry points).
"""

from .reading import load_spec, parse_yaml, robot_from_dict
from .schema import MAX_MAGNITUDE, ROBOT_NAME, ROBOT_NAME_LENGTH, SpecError, unit

__all__ = [
    "MAX_MAGNITUDE",
    "ROBOT_NAME",
    "ROBOT_NAME_LENGTH",
    "SpecError",
    "load_spec",
    "parse_yaml",
    "robot_from_dict",
    "unit",
]
