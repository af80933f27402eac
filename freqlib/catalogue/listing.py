"""The catalogue as results: the bundled bodies (``freqlib bodies``) and the installation
(``freqlib info``: versions of freqlib and its dependencies, where the tables are).

Both are :class:`~freqlib.foundation.results.Result` s whose ``to_dict()`` is the command's JSON
(docs/cli.md); their JSON Schemas (docs/schemas/) are derived from their ``json_type``.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from importlib import metadata
from typing import TypedDict

from freqlib.catalogue.bodyfile import bundled_names, load_body, tables_location
from freqlib.foundation.results import Result

#: the distributions whose versions ``freqlib info`` reports (None: not installed)
DEPENDENCIES = ("numpy", "scipy", "control", "matplotlib", "click")


class BundledBodyDict(TypedDict):
    name: str
    description: str


class BodyListDict(TypedDict):
    bodies: list[BundledBodyDict]


@dataclass(frozen=True)
class BundledBody(Result):
    """One bundled body table: its name (what :func:`freqlib.load_body` takes) and description."""

    name: str
    description: str

    json_type = BundledBodyDict  #: the TypedDict of ``to_dict()`` (its JSON Schema)


@dataclass(frozen=True)
class BodyList(Result):
    """The bundled bodies, sorted by name (:func:`bundled_bodies`)."""

    bodies: tuple[BundledBody, ...]

    json_type = BodyListDict  #: the TypedDict of ``to_dict()`` (its JSON Schema)

    def __iter__(self):
        return iter(self.bodies)

    def to_dict(self) -> dict:
        return {"bodies": [b.to_dict() for b in self.bodies]}


def bundled_bodies() -> BodyList:
    """Every bundled body table with its description (``freqlib bodies``)."""
    return BodyList(tuple(BundledBody(name, load_body(name).description) for name in bundled_names()))


class VersionsDict(TypedDict):
    python: str
    freqlib: str | None
    numpy: str | None
    scipy: str | None
    control: str | None
    matplotlib: str | None
    click: str | None


class PackageInfoDict(TypedDict):
    versions: VersionsDict
    tables: str
    bodies: list[str]


@dataclass(frozen=True)
class PackageInfo(Result):
    """Versions (None: not installed), where the bundled tables are, and their names (:func:`package_info`)."""

    versions: tuple[tuple[str, str | None], ...]  #: (distribution, version), python and freqlib first
    tables: str
    bodies: tuple[str, ...]

    json_type = PackageInfoDict  #: the TypedDict of ``to_dict()`` (its JSON Schema)

    def to_dict(self) -> dict:
        return {"versions": dict(self.versions), "tables": self.tables, "bodies": list(self.bodies)}


def _version(dist: str) -> str | None:
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        return None


def package_info(freqlib_version: str | None = None) -> PackageInfo:
    """The installation (``freqlib info``).  ``freqlib_version``: the running freqlib's
    ``__version__`` (the facade passes it; default: the installed distribution's metadata)."""
    versions = [("python", sys.version.split()[0]), ("freqlib", freqlib_version or _version("freqlib"))]
    versions += [(dist, _version(dist)) for dist in DEPENDENCIES]
    return PackageInfo(tuple(versions), tables_location(), tuple(bundled_names()))
