"""The Python front of ``grasp2d synthesize`` (docs/synthesis.md): the certified best grasp of
a polygon, for fingers (frictionless or with friction, point or round fingertips, among
obstacles), a parallel-jaw gripper, the least friction, paper 001's regions, or the worst case
over an uncertainty set. The document is built here and run through the JSON front end of the
Rust core as every function of :mod:`grasp2d.api` is, with the search's progress reported
while it runs.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any, cast

import numpy as np

from grasp2d._answer import Answer, wrap
from grasp2d._document import invalid
from grasp2d._progress import SearchBar, SearchProgress, adapter
from grasp2d.api import _solve, run

__all__ = ["synthesize"]


def synthesize(
    polygon: Any,
    *,
    center_of_mass: Sequence[float] | None = None,
    fingers: int = 4,
    mu: float = 0.0,
    lambda_: float | str | None = None,
    margin: float = 0.0,
    tolerance: float = 1e-3,
    top: int = 1,
    certify_top: bool = False,
    time_limit: float | None = None,
    reachable_only: bool | None = None,
    progress: Callable[[SearchProgress], Any] | bool | None = None,
    objective: str = "quality",
    simplify: float | None = None,
    gripper: Mapping[str, Any] | None = None,
    obstacles: Sequence[Any] | None = None,
    finger: Mapping[str, float] | None = None,
    uncertainty: Mapping[str, Any] | None = None,
) -> Answer:
    """The certified best grasp of a polygon, as ``grasp2d synthesize`` (docs/synthesis.md).

    ``fingers`` (2, 3 or 4) anywhere on the boundary, frictionless (``mu`` 0: only four can
    reach force closure, fewer are an answer with the reason) or with friction ``mu`` > 0
    (each contact two primitive wrenches, the physical convention), each keeping ``margin``
    from its edge's ends, objective the Ferrari-Canny Q.
    Returns an :class:`Answer` with ``quality`` (Q of ``contacts``),
    ``upper_bound`` (no grasp has a larger Q), ``gap``, ``certified`` (gap ≤ ``tolerance``),
    ``contacts`` (``edge``, ``t``, ``point``, ``tau``, ``reachable``), ``wrenches``,
    ``grasps`` (the ``top`` best on distinct edge sets), ``stats``, ``trace``
    (``[seconds, lower, upper]`` rows, the bounds against time), ``timed_out``,
    ``box_limit_reached`` and ``reason`` (when Q is 0).
    ``time_limit`` (seconds) stops early with the bound reached, ``certified`` false.
    ``certify_top=True`` searches on after the best is certified until each of the ``top``
    grasps is (its ``certified`` label: within ``tolerance`` of its edge set's optimum and
    of every edge set not listed), or until ``time_limit`` stops it (the best stays
    certified then).
    ``simplify`` = tol first drops the outline's vertices within tol of it (Douglas-Peucker,
    as :func:`polygon`); the contacts' edges are those of the simplified polygon.
    ``polygon`` may also be the answer of :func:`polygon` (its edge numbers are kept).
    ``reachable_only=True`` searches only the parts of the edges a finger coming along the
    normal reaches (the certificate then holds over those contacts; ``margin`` is kept from
    the ends of each reachable part too).
    ``finger={"radius": r}``: round fingertips, discs of radius r that touch only where they
    fit (not into slots narrower than 2r) and come from outside along the normal without
    meeting the object; ``reachable_only`` is then true unless set (docs/gripper.md).
    ``obstacles`` (rings of points) without a gripper: the fingers' approach along the normal
    must not meet them either (``reachable_only`` true unless set).
    ``progress``: a callable, called about every 50 ms while the search runs with a
    :class:`grasp2d.SearchProgress` (``boxes``, ``lower``, ``upper``, ``gap``, ``seconds``;
    an exception it raises stops the search), or ``True`` for the command line's one-line
    bar on stderr (only on a terminal, after a second).

    >>> a = synthesize([[0, 0], [1, 0], [1, 1], [0, 1]])
    >>> a.certified, round(a.quality, 3), round(a["lambda"], 4)  # λ = 1/r_max = √2 by default
    (True, 0.408, 1.4142)
    >>> b = synthesize([[0, 0], [1, 0], [1, 1], [0, 1]], fingers=2, mu=0.5)
    >>> b.certified, len(b.contacts), len(b.wrenches)
    (True, 2, 4)

    ``objective="regions"``: paper 001's independent regions over every choice of edges, the
    ``regions`` answer of the edge set with the longest L plus ``edges``, ``min_length``,
    ``upper_bound`` (no edge set has a longer L), ``gap``, ``certified`` (false only when
    ``time_limit`` stopped the search), ``timed_out``, ``top`` and ``stats``; ``progress``
    reads edge sets solved as ``boxes`` and L as the bounds (``tolerance`` does not apply).

    ``gripper={"type": "parallel-jaw", "max_opening": w, "min_opening": 0}``: the certified
    best parallel-jaw grasp instead (point pads, friction ``mu``; docs/gripper.md), with
    ``jaw`` (``angle``, ``offset``, ``opening``, ``min_mu``); ``fingers``, ``margin``, ``top``
    do not apply; ``obstacles`` (rings of points) must not meet the jaws' approach.
    ``objective="min_mu"``: the two-finger (or jaw) grasp needing the least
    friction, certified: ``min_mu``, ``lower_bound``, ``contacts``, ``quality`` at ``mu``.

    >>> j = synthesize([[0, 0], [2, 0], [2, 1], [0, 1]], mu=0.4,
    ...                gripper={"type": "parallel-jaw", "max_opening": 1.5})
    >>> j.certified, j.jaw.opening <= 1.5
    (True, True)

    ``uncertainty={"contact": δ, "mu": [lo, hi]}``: robust synthesis (docs/robust.md), the
    grasp whose worst-case Q over every contact within arc length δ of its nominal point
    (and μ over the interval) is largest: ``quality`` is that grasp's proved worst case,
    ``upper_bound`` bounds every grasp's worst case, and ``robust`` adds
    ``nominal_quality``, ``nominal_optimum`` and ``given_up`` (the nominal Q given up).
    ``progress`` is not reported for it.

    >>> r = synthesize([[0, 0], [2, 0], [2, 1], [0, 1]], fingers=2, mu=0.5,
    ...                uncertainty={"contact": 0.2})
    >>> r.certified, r.quality <= r.robust.nominal_quality
    (True, True)
    """
    document: dict[str, Any]
    if gripper is not None or objective == "min_mu":
        # Two contacts: the finger fields are sent only when set, to be refused by name.
        document = {"polygon": polygon, "mu": mu, "objective": objective}
        document["tolerance"] = tolerance
        if gripper is not None:
            document["gripper"] = dict(gripper)
        if obstacles is not None:
            document["obstacles"] = [np.asarray(r, dtype=float).tolist() for r in obstacles]
        if fingers not in (2, 4) or (gripper is None and fingers == 2):
            document["fingers"] = fingers
        if margin != 0.0:
            document["margin"] = margin
        if top != 1:
            document["top"] = top
    else:
        document = {"polygon": polygon, "fingers": fingers, "mu": mu}
        document |= {"margin": margin, "top": top, "objective": objective}
        if obstacles is not None:
            document["obstacles"] = [np.asarray(r, dtype=float).tolist() for r in obstacles]
    if objective not in ("regions", "min_mu") and gripper is None:
        document["tolerance"] = tolerance
    if reachable_only is not None:
        document["reachable_only"] = reachable_only
    if finger is not None:
        document["finger"] = dict(finger)
    if certify_top is not False:
        document["certify_top"] = certify_top
    if lambda_ is not None:
        document["lambda"] = lambda_
    if center_of_mass is not None:
        document["center_of_mass"] = center_of_mass
    if time_limit is not None:
        document["time_limit"] = time_limit
    if simplify is not None:
        document["simplify"] = simplify
    if uncertainty is not None:
        document["uncertainty"] = dict(uncertainty)
    if progress is None or progress is False:
        return cast(Answer, run("synthesize", document))
    bar = SearchBar() if progress is True else None
    callback = bar if bar is not None else progress
    if not callable(callback):
        kind = type(progress).__name__
        raise invalid("progress", f"must be a callable, True or None, got {kind}")
    try:
        answer = _solve("synthesize", document, adapter(callback))
    finally:
        if bar is not None:
            bar.close()
    return cast(Answer, wrap(answer))
