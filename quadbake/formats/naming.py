"""Names a format needs unique (glTF animations and nodes, USD prims, BVH joints)."""

from __future__ import annotations


def unique(name: str, taken: set[str]) -> str:
    """name, or name_2, name_3 ... if taken; records the result as taken."""
    candidate, number = name, 1
    while candidate in taken:
        number += 1
        candidate = f"{name}_{number}"
    taken.add(candidate)
    return candidate
