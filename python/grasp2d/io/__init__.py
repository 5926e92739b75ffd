"""grasp2d's file formats: the one table, by extension, of what reads each kind of file into a
``polygon`` form, used by :func:`grasp2d.load_polygon` and every ``{"polygon": {"file": …}}``
(:func:`grasp2d.io.files.read_file`), by ``grasp2d polygon FILE`` and by the catalog.

The readers (docs/formats.md says what each reads and refuses):

* :mod:`grasp2d.io.svg` — ``.svg``, the filled area as resvg draws it (crates/grasp2d-svg);
* :mod:`grasp2d.io.dxf` — ``.dxf``, ezdxf's entities as CAD draws them (the extra ``[io]``);
* :mod:`grasp2d.io.files` — ``.wkt`` (the text, parsed by the JSON front end) and ``.geojson``
  / ``.json`` (strict JSON), and the resolution of ``{"file": …}`` in documents;
* :mod:`grasp2d.io.image` — image masks ``.png``, ``.jpg``, … (the extra ``[image]``).

This module imports nothing heavy: a reader's module (numpy, ezdxf, scikit-image) is imported
when a file of its kind is read, so the command line starts without them.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

#: Image file types read as masks, by extension.
IMAGE_TYPES = (".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff")


@dataclass(frozen=True)
class Format:
    """One kind of file: its extensions, the keys its ``{"file": …}`` may have, and its
    reader, ``module.function(path, spec, field, tolerance, invalid)`` (``field`` names
    ``polygon.file``; ``invalid(field, reason)`` makes the error to raise)."""

    name: str
    extensions: tuple[str, ...]
    keys: tuple[str, ...]
    module: str
    function: str
    #: ``grasp2d polygon FILE`` reads a file of this kind as the geometry itself (a ``.json``
    #: file is a document instead).
    geometry: bool = True
    #: Checks the options of the ``{"file": …}`` before the file is opened (``spec``,
    #: ``field`` naming the polygon, ``invalid``), if any: ``module.function``.
    options: str | None = None

    def reader(self) -> Callable[..., Any]:
        return getattr(importlib.import_module(self.module), self.function)

    def check_options(self, spec: Any, field: str, invalid: Any) -> None:
        if self.options is not None:
            name, _, function = self.options.rpartition(".")
            getattr(importlib.import_module(name), function)(spec, field, invalid)


#: Every format read, in the order error messages list them.
FORMATS = (
    Format("svg", (".svg",), ("file", "tolerance", "stroke"), "grasp2d.io.svg", "read_svg"),
    Format("dxf", (".dxf",), ("file", "tolerance"), "grasp2d.io.dxf", "read_dxf"),
    Format("wkt", (".wkt",), ("file", "tolerance"), "grasp2d.io.files", "read_wkt"),
    Format("geojson", (".geojson",), ("file", "tolerance"), "grasp2d.io.files", "read_geojson"),
    Format(
        "json", (".json",), ("file", "tolerance"), "grasp2d.io.files", "read_geojson",
        geometry=False,
    ),
    Format(
        "image",
        IMAGE_TYPES,
        ("file", "tolerance", "threshold", "invert", "min_hole"),
        "grasp2d.io.image",
        "read_mask",
        options="grasp2d.io.image.options",
    ),
)

#: The reader of each extension (lower case, with its dot).
READERS: dict[str, Format] = {ext: f for f in FORMATS for ext in f.extensions}

#: The file types read, by extension.
FILE_TYPES = tuple(READERS)

#: What ``grasp2d polygon FILE`` reads as a geometry file rather than a JSON document.
GEOMETRY_FILES = tuple(ext for ext, f in READERS.items() if f.geometry)
