"""Bounds on the cost of any input.

Every spec is read, validated and derived in bounded time and memory. Each limit is named
(``limit <NAME> = <value>``) in the exit-2 error that it triggers and listed in
docs/limits.md; the values are generous for real plants (the bundled specs use at most a few
percent of each).
"""

from __future__ import annotations

#: bytes in a spec file (the largest bundled spec is ~10 kB)
MAX_FILE_BYTES = 1_000_000
#: YAML nodes after alias expansion (defeats "billion laughs")
MAX_YAML_NODES = 100_000
#: nesting depth of the YAML document (mappings and lists)
MAX_YAML_DEPTH = 40
#: digits of an integer, in YAML or in an expression
MAX_INT_DIGITS = 300
#: characters in one expression
MAX_EXPR_CHARS = 20_000
#: syntax-tree nodes in one expression (the largest bundled expression has 282)
MAX_EXPR_NODES = 5_000
#: nesting depth of one expression's syntax tree (``sin(sin(...))``, parentheses)
MAX_EXPR_DEPTH = 64
#: absolute value of a numeric exponent
MAX_EXPONENT = 64
#: a numeric power may not exceed 10**MAX_POWER_DIGITS in magnitude (``9**64**64``)
MAX_POWER_DIGITS = 300
#: terms of an expression once expanded (estimated from above), per expression
MAX_EXPANDED_TERMS = 20_000
#: joints of a serial_dh chain derived symbolically (``backend: sympy``; 5 joints take ~1 min,
#: 6 ~8 min here); chains evaluated by Pinocchio (the default above 3 joints) are not limited by it
MAX_SERIAL_JOINTS = 6
#: joints of a chain evaluated numerically (Pinocchio: cost linear to quadratic in the joints)
MAX_CHAIN_JOINTS = 64
#: bytes in a URDF file (the bundled ones are 12 and 16 kB; meshes are separate files)
MAX_URDF_BYTES = 10_000_000
#: XML elements in a URDF file (the bundled Panda has 242), counted before any parser runs
MAX_URDF_ELEMENTS = 100_000
#: nesting depth of a URDF file's elements (``robot/link/visual/geometry/mesh`` is 5)
MAX_URDF_DEPTH = 32
#: ``<link>`` elements of a URDF file (Pinocchio's parser recurses once per link: a
#: 5,000-link chain overflows its stack; 1,000 take 0.3 s)
MAX_URDF_LINKS = 1_000
#: ``<joint>`` elements of a URDF file, fixed ones included (60,000 fixed joints take minutes)
MAX_URDF_JOINTS = 1_000
#: mass of one URDF link (kg)
MAX_LINK_MASS = 1e6
#: largest principal moment of inertia of one URDF link about its centre of mass (kg m²)
MAX_LINK_INERTIA = 1e8
#: absolute value of a URDF length: an ``<origin xyz>`` component (m)
MAX_URDF_LENGTH = 1e3
#: coordinates of a lagrangian or matrices plant
MAX_COORDINATES = 12
#: states (and inputs) of a linear plant
MAX_STATES = 200
#: simulated duration (s)
MAX_DURATION = 1_000.0
#: shortest sample time (s)
MIN_SAMPLE_TIME = 1e-6
#: controller samples in one simulation (duration / sample time)
MAX_SAMPLES = 1_000_000
#: ``simulations`` option of a verify entry
MAX_SIMULATIONS = 1_000
#: ``samples`` option of a verify entry (robustness sweeps)
MAX_OPTION_SAMPLES = 10_000
#: entries of a list-valued option (``directions``, ``encoder_counts``)
MAX_OPTION_LIST = 1_000
#: ``substeps`` option (RK4 steps per sample)
MAX_SUBSTEPS = 256


def named(name: str) -> str:
    """``limit NAME = value`` for an error message."""
    value = globals()[name]
    text = f"{value:g}" if isinstance(value, float) else f"{value:,}".replace(",", "_")
    return f"limit {name} = {text}"
