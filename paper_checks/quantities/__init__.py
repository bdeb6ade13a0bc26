"""Named quantity functions: claims.yaml refers to them by name.

Each takes the Results and the claim's `args` and returns a Scalar, Profile, ProfilePair or
Series (paper_checks.values), or raises NotComputable with the reason.
"""
QUANTITIES = {}


def quantity(name):
    def register(fn):
        QUANTITIES[name] = fn
        return fn
    return register


# Importing the modules fills the registry.
from . import (table2, stopping, velocity, spin, fluctuations, packing,  # noqa: E402,F401
               fabric, forces, steady, outer, experiment)
