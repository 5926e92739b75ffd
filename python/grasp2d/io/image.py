"""Polygons from image masks: ``{"file": "part.png"}`` (or ``.jpg``, ``.jpeg``, ``.bmp``,
``.tif``, ``.tiff``), read by :func:`grasp2d.io.files.read_file` before the document reaches
the core.

The polygon is the image's largest foreground region, with its holes:

* the image is read by Pillow as grey levels in [0, 1] (colour by its luminance); when it has
  an alpha channel that is not opaque everywhere, the alpha channel is the mask instead;
* a pixel is foreground when its value exceeds ``threshold`` (default 0.5): bright objects on a
  dark background, or opaque ones on a transparent background; ``"invert": true`` takes the
  dark (transparent) pixels instead;
* the largest 4-connected foreground region (scikit-image ``measure.label``) is kept and its
  contours traced along the pixel edges (marching squares, ``measure.find_contours``, on
  the region with each pixel split in 2 × 2, which puts the level-0.5 contour on the edges
  between foreground and background pixels; the corners it cuts are put back): a region of N
  pixels has an area of N, a rectangle of pixels is that rectangle;
* the contour enclosing the most area is the exterior; every other contour bounds a hole: a
  part of the background the region encloses (8-connected, the dual of the region's
  4-connectivity, so a hole whose pixels touch only at a corner is one hole; a foreground
  island inside a hole is not part of the region and stays in the hole). A hole of fewer than
  ``min_hole`` pixels (default :data:`MIN_HOLE_PIXELS` = 4; the traced area, islands in it
  counted) is dropped, i.e. filled: speckle, JPEG ringing; ``"min_hole"`` larger than the
  image fills every hole. Where a ring's pixels touch only at a corner, the corner is not put
  back, so that the ring passes it on both sides a quarter pixel apart instead of touching;
* the rings are simplified together (shapely's topology-preserving Douglas–Peucker, so no
  ring crosses another) so that each stays within ``tolerance`` pixels of its traced contour
  (default :data:`IMAGE_TOLERANCE` = 1 px): a pixel staircase is not thousands of edges. The
  area moves by at most ``tolerance`` × the perimeter (in practice far less: the cuts fall on
  both sides).

The answer is ``{"exterior": …, "holes": […], "source": {…}}``; ``source`` records the
options used, the region's size in pixels and ``warnings``: one when the region touches the
image border (it is then likely the background: a dark object on a light background needs
``"invert": true``).

Coordinates are pixels, as image viewers show them: x = column to the right, y = row downwards,
the centre of pixel (row i, column j) at (j, i). Scale them (or give lengths in pixels) as you
need: with the default λ = 1/r_max the qualities do not depend on it.

The readers need the optional extra ``grasp2d[image]`` (scikit-image, Pillow, shapely); a
missing one is named in the error.
"""

from __future__ import annotations

import math
import os
from typing import Any

import numpy as np

from grasp2d import _core

# IMAGE_TYPES: the image file types read as masks, by extension (grasp2d.io's table).
from grasp2d.io import IMAGE_TYPES, READERS

#: The default simplification tolerance of a traced contour, in pixels.
IMAGE_TOLERANCE = 1.0

#: Largest image read, in pixels (4000 × 4000): the contour is traced on the largest region's
#: bounding box split 2 × 2, so this bounds that work (a white 4000 × 4000 image peaks at
#: 0.93 GB for the whole command, bench/import_limits.py).
MAX_IMAGE_PIXELS = 16_000_000

#: The most pixel edges the chosen region's boundary may have (its tracing's time and
#: memory grow with it; a 2000 × 2000 square has 8000).
MAX_BOUNDARY_EDGES = 1_000_000

#: Holes of fewer pixels than this (their traced area, in square pixels) are dropped (filled).
MIN_HOLE_PIXELS = 4

#: The keys a ``{"file": …}`` of an image may have.
IMAGE_KEYS = READERS[IMAGE_TYPES[0]].keys

IMAGE_EXTRA = "grasp2d[image]"


def _need(module: str, field: str, invalid: Any) -> Any:
    import importlib

    try:
        return importlib.import_module(module)
    except ImportError:
        raise invalid(
            field,
            f"reading image masks needs the optional dependency {module}: "
            f"pip install '{IMAGE_EXTRA}'",
        ) from None


def options(spec: Any, field: str, invalid: Any) -> tuple[float, bool, float]:
    """``threshold`` (in [0, 1), default 0.5), ``invert`` (default false) and ``min_hole``
    (pixels, ≥ 0, default :data:`MIN_HOLE_PIXELS`) of ``spec``."""
    threshold = spec.get("threshold", 0.5)
    if (
        isinstance(threshold, bool)
        or not isinstance(threshold, (int, float))
        or not math.isfinite(threshold)
        or not 0 <= threshold < 1
    ):
        raise invalid(
            f"{field}.threshold",
            f"must be a number in [0, 1) (grey level, 1 = white), got {threshold!r}",
        )
    invert = spec.get("invert", False)
    if not isinstance(invert, bool):
        raise invalid(f"{field}.invert", f"must be true or false, got {invert!r}")
    min_hole = spec.get("min_hole", MIN_HOLE_PIXELS)
    if (
        isinstance(min_hole, bool)
        or not isinstance(min_hole, (int, float))
        or not math.isfinite(min_hole)
        or min_hole < 0
    ):
        raise invalid(
            f"{field}.min_hole",
            f"must be a non-negative number of pixels, got {min_hole!r}",
        )
    return float(threshold), invert, float(min_hole)


def grey_levels(path: str, field: str, invalid: Any) -> np.ndarray:
    """The image as an (h, w) float array in [0, 1]: its alpha channel when that is not
    opaque everywhere, else its luminance."""
    image_mod = _need("PIL.Image", field, invalid)
    name = os.path.basename(path)
    unreadable = (OSError, SyntaxError, ValueError, image_mod.DecompressionBombError)
    try:
        im = image_mod.open(path)
    except unreadable as e:
        raise invalid(field, f"{name}: is not a readable image ({e})") from None
    with im:
        w, h = im.size
        if w * h > MAX_IMAGE_PIXELS:
            raise invalid(
                field,
                f"{name}: has {w} × {h} pixels, above the limit of {MAX_IMAGE_PIXELS}; "
                "downscale the mask (the outline needs far fewer pixels)",
            )
        try:
            levels = _levels(im)
        except unreadable as e:
            raise invalid(field, f"{name}: is not a readable image ({e})") from None
    bad = int(np.count_nonzero(~np.isfinite(levels)))
    if bad:
        raise invalid(
            field,
            f"{name}: has {bad} pixel{'s' * (bad > 1)} that {'are' if bad > 1 else 'is'} not a "
            "finite number (NaN or infinite)",
        )
    return levels


def _levels(im: Any) -> np.ndarray:
    im.load()
    bands = im.getbands()
    if "A" in bands or (im.mode == "P" and "transparency" in im.info):
        alpha = np.asarray(im.convert("RGBA").getchannel("A"), dtype=float) / 255.0
        if alpha.min() < 1.0:
            return alpha
    if im.mode in ("I", "I;16", "I;16B", "F"):
        a = np.asarray(im, dtype=float)
        if not np.isfinite(a).all():
            return a  # refused by grey_levels, which names the pixels
        lo, hi = float(a.min()), float(a.max())
        return (a - lo) / (hi - lo) if hi > lo else np.zeros_like(a)
    return np.asarray(im.convert("L"), dtype=float) / 255.0


def read_mask(path: str, spec: Any, field: str, tol: float | None, invalid: Any) -> Any:
    """The ``polygon`` form of the largest foreground region of the image at ``path``: its
    exterior's vertices, or ``{"exterior", "holes"}`` (see the module documentation);
    ``field`` names ``polygon.file``."""
    name = os.path.basename(path)
    parent = field.rsplit(".", 1)[0]
    threshold, invert, min_hole = options(spec, parent, invalid)
    tol = spec.get("tolerance")
    tol = IMAGE_TOLERANCE if tol is None else float(tol)
    measure = _need("skimage.measure", field, invalid)
    shapely = _need("shapely", field, invalid)
    grey = grey_levels(path, field, invalid)
    mask = grey > threshold
    if invert:
        mask = ~mask
    if not mask.any():
        side, hint = ("dark", "drop") if invert else ("bright", "set")
        hint += ' "invert" for ' + ("bright" if invert else "dark")
        raise invalid(
            field,
            f"{name}: has no foreground pixel (no {side} pixel beyond threshold {threshold}; "
            f"{hint} objects)",
        )
    labels = measure.label(mask, connectivity=1)
    sizes = np.bincount(labels.ravel())
    sizes[0] = 0
    region = labels == int(np.argmax(sizes))
    h, w = mask.shape
    # Only the region is traced: the image's levels and labels go before the tracing's arrays
    # (about 16 bytes a pixel) are made.
    del grey, mask, labels
    pixels = int(region.sum())
    if pixels < 3:
        raise invalid(
            field,
            f"{name}: its largest foreground region has only {pixels} pixel{'s' * (pixels > 1)}",
        )
    rows, cols = np.nonzero(region)
    r0, c0 = int(rows.min()), int(cols.min())
    r1, c1 = int(rows.max()), int(cols.max())
    crop = region[r0 : r1 + 1, c0 : c1 + 1]
    # The boundary's pixel edges bound the tracing's time and memory (a comb of one-pixel
    # teeth has millions in a few kB of PNG): counted, and refused past the limit.
    edges = int(np.count_nonzero(np.diff(np.pad(crop, 1), axis=0))) + int(
        np.count_nonzero(np.diff(np.pad(crop, 1), axis=1))
    )
    if edges > MAX_BOUNDARY_EDGES:
        raise invalid(
            field,
            f"{name}: its region's boundary has {edges} pixel edges, above the limit of "
            f"{MAX_BOUNDARY_EDGES} (MAX_BOUNDARY_EDGES); smooth or downscale the mask",
        )
    warnings = []
    if r0 == 0 or c0 == 0 or r1 == h - 1 or c1 == w - 1:
        side = "dark" if not invert else "bright"
        warnings.append(
            "the region touches the image border: it may be the background rather than the "
            f'object (for a {side} object on a {"light" if not invert else "dark"} background '
            f'set "invert": {"true" if not invert else "false"})'
        )
    # Each pixel as 2 × 2 sub-pixels: marching squares then runs along the pixel edges (midway
    # between the sub-pixel centres on either side of an edge), cutting each corner by a
    # quarter pixel, which _pixel_corners puts back: the contour is the region's boundary.
    # uint8: find_contours makes its own float64 copy (one copy, not two).
    fine = np.pad(crop, 1).repeat(2, axis=0).repeat(2, axis=1).astype(np.uint8)
    # Low values fully connected: the background 8-connected, the region 4-connected, as
    # labelled above, so each hole is one closed contour.
    contours = measure.find_contours(fine, 0.5, fully_connected="low")
    # Sub-pixel u's centre is at u/2 − 1/4 in the padded crop's pixel coordinates.
    rings = [_pixel_corners(c[:, ::-1] / 2.0 - 0.25 - 1.0 + [c0, r0]) for c in contours]
    areas = [abs(_core.signed_area(np.ascontiguousarray(r, dtype=float))) for r in rings]
    # The exterior is the contour enclosing the most area; every other one bounds a hole.
    k = int(np.argmax(areas))
    holes = [r for i, r in enumerate(rings) if i != k and areas[i] >= max(min_hole, 1e-9)]
    outline = shapely.Polygon(rings[k], holes).simplify(tol, preserve_topology=True)
    if outline.is_empty or outline.geom_type != "Polygon":
        raise invalid(field, f"{name}: the contour vanishes at tolerance {tol} px")
    exterior = np.asarray(outline.exterior.coords, dtype=float)[:-1].tolist()
    kept = [np.asarray(h.coords, dtype=float)[:-1].tolist() for h in outline.interiors]
    source = {
        "format": "image",
        "file": name,
        "units": "pixels (x the column to the right, y the row downwards)",
        "tolerance": tol,
        "threshold": threshold,
        "invert": invert,
        "min_hole": min_hole,
        "pixels": pixels,
        "size": [w, h],
        "warnings": warnings,
    }
    return {"exterior": exterior, "holes": kept, "source": source}


def _pixel_corners(xy: np.ndarray) -> np.ndarray:
    """The traced contour with its cut corners restored: each point lies on a pixel edge, one
    coordinate on the lattice of edges (half-integers), and a diagonal step from a horizontal
    edge to a vertical one (or back) cuts the lattice corner between them, which is put back
    unless the contour cuts that corner twice (pixels that touch only there): restored, the
    ring would touch itself."""
    if len(xy) > 1 and np.array_equal(xy[0], xy[-1]):
        xy = xy[:-1]  # find_contours closes the ring by repeating its first point
    on = np.isclose(np.abs((xy + 0.5) % 1.0 - 0.5), 0.5)  # (x on an edge, y on an edge)
    out: list[tuple[np.ndarray, bool]] = []
    n = len(xy)
    for i in range(n):
        a, b = xy[i], xy[(i + 1) % n]
        out.append((a, False))
        if a[0] != b[0] and a[1] != b[1]:
            j = (i + 1) % n
            if on[i, 1] and on[j, 0]:
                out.append((np.array([b[0], a[1]]), True))
            elif on[i, 0] and on[j, 1]:
                out.append((np.array([a[0], b[1]]), True))
    seen: dict[tuple[float, float], int] = {}
    for p, corner in out:
        if corner:
            seen[(float(p[0]), float(p[1]))] = seen.get((float(p[0]), float(p[1])), 0) + 1
    ring = np.asarray(
        [p for p, corner in out if not corner or seen[(float(p[0]), float(p[1]))] == 1]
    )
    # Start at a corner (both coordinates on the lattice): the simplification keeps the first
    # point, which must not be one a side passes through.
    corners = np.flatnonzero(np.isclose(np.abs((ring + 0.5) % 1.0 - 0.5), 0.5).all(axis=1))
    return np.roll(ring, -int(corners[0]), axis=0) if len(corners) else ring
