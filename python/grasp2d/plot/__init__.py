"""Figures of grasp2d's answers (matplotlib), after the figures of the papers.

Every ``plot_*`` function draws into the matplotlib ``Axes`` it is given (or into a new
figure when ``ax`` is None) and returns that Axes. The inputs are the plain answers of the
API — :class:`grasp2d.Answer` objects or the dicts the command line prints — plus the
polygon where a figure shows the object. Nothing here needs a display: new figures are
:class:`matplotlib.figure.Figure` objects (no pyplot, no GUI backend); save them with
``ax.figure.savefig("out.png")`` (PNG, SVG, PDF … by extension).

Paper 000 (the optimal fourth finger; :mod:`grasp2d.plot.paper000`):

* :func:`plot_face_distances` — D1, D2, D3 and the fixed face D0 as functions of τ4, the
  lower envelope Q(τ4), R4 ∩ R_fc4 and the optimum (Figures 4-8 a). Needs the answer of a
  document with ``"samples": N`` (its ``profile``).
* :func:`plot_fourth_finger_object` — the object, the three fingers, the feasible segment
  on the fourth edge and the optimal contact (Figures 4-8 b).
* :func:`plot_wrench_space` — the tetrahedron P1 = conv{ω1..ω4} and the largest ball
  centred at the origin inside it (radius Q); :func:`plot_force_space` — the polygon P_f of
  the unit forces, the circle of radius Q_f and the internal bounds C_ij (Figure 2).

Paper 001 (independent regions; :mod:`grasp2d.plot.paper001`):

* :func:`plot_regions` — the regions on the object's edges (Figure 4 a);
* :func:`plot_region_box` — the box of the regions in τ_n space (Figure 4 b);
* :func:`plot_primitive_wrenches` — the primitive forces of the friction contacts, those of
  the best non-redundant grasp highlighted.

:func:`plot_jaw` draws a parallel-jaw grasp (``check`` with ``jaw``, ``synthesize`` with
``gripper``): the jaws at their pose, the closing line, the opening (docs/gripper.md).

:func:`plot_check` draws the contacts of a polygon ``check`` answer, their forces and
friction cones (the figure of ``grasp2d check --plot``, :func:`check_figure`). With
``"uncertainty"`` (docs/robust.md) the figure is :func:`robust_figure`: the worst case on the
object (:func:`plot_robust_worst`) and Q along each finger's interval
(:func:`plot_robust_profiles`).

:func:`plot_object` draws a polygon with its centre of mass, edge labels and contacts. Every
function that takes a ``polygon`` takes one with holes too, ``{"exterior": …, "holes": […]}``
(issue 10): holes are left blank, edges numbered the exterior's first and then each hole's, and
a contact on a hole's edge pushes from inside the hole into the material.
The helpers :func:`tau_to_point` and :func:`edge_torques` convert between a contact's
torque τ = (p − c) × f (f the unit inward normal) and its point on an edge; they, the
inward normals and the centroid come from the core (``grasp2d._core.polygon_edges``).

Units: τ, region lengths and the object's coordinates are in the polygon's length unit;
Q, Q_f, C_ij and the face distances D are Euclidean distances in wrench space
(f_x, f_y, λτ), forces being unit.

The figures the command line writes (``--plot FILE``) are :func:`fourth_finger_figure`,
:func:`regions_figure`, :func:`check_figure`, :func:`synthesis_figure` and the polygon's;
:func:`save_plots` runs a document and writes them, and
:func:`solve_and_plot` is the command line's driver (one solve for answer and figures).
"""

from grasp2d.plot._common import _fmt
from grasp2d.plot._files import (
    FIGURES,
    PLOT_FORMATS,
    PROFILE_SAMPLES,
    progress,
    save_plots,
    solve_and_plot,
    write_plots,
)
from grasp2d.plot._object import (
    centroid,
    edge_labels_for,
    edge_torques,
    inward_normal,
    plot_object,
    tau_to_point,
)
from grasp2d.plot.check import check_figure, plot_check
from grasp2d.plot.gripper import plot_jaw
from grasp2d.plot.paper000 import (
    feasible_range,
    fourth_finger_figure,
    plot_face_distances,
    plot_force_space,
    plot_fourth_finger_object,
    plot_wrench_space,
)
from grasp2d.plot.paper001 import (
    plot_primitive_wrenches,
    plot_region_box,
    plot_regions,
    regions_figure,
)
from grasp2d.plot.robust import plot_robust_profiles, plot_robust_worst, robust_figure
from grasp2d.plot.synthesis import plot_bounds, plot_synthesis, synthesis_figure

__all__ = [
    "FIGURES",
    "PLOT_FORMATS",
    "PROFILE_SAMPLES",
    "_fmt",
    "centroid",
    "check_figure",
    "edge_labels_for",
    "edge_torques",
    "feasible_range",
    "fourth_finger_figure",
    "inward_normal",
    "plot_bounds",
    "plot_check",
    "plot_face_distances",
    "plot_force_space",
    "plot_fourth_finger_object",
    "plot_jaw",
    "plot_object",
    "plot_primitive_wrenches",
    "plot_region_box",
    "plot_regions",
    "plot_robust_profiles",
    "plot_robust_worst",
    "plot_synthesis",
    "plot_wrench_space",
    "progress",
    "regions_figure",
    "robust_figure",
    "save_plots",
    "solve_and_plot",
    "synthesis_figure",
    "tau_to_point",
    "write_plots",
]
