//! The pieces of boundary a synthesis searches (docs/synthesis.md, "Reachable contacts"):
//! the polygon's edges, or with `reachable_only` each reachable interval of each edge
//! ([`crate::geometry::reach::reachable_intervals`], or for a round fingertip
//! [`crate::geometry::fingertip::reachable_intervals`]) as an edge of its own, and the contacts
//! found on a piece put back on the polygon's edge (its parameter t, and whether the finger
//! reaches it).

use crate::geometry::fingertip::{self, Fingertip};
use crate::geometry::obstacles::Obstacles;
use crate::geometry::polygon::{Edge, Polygon};
use crate::synthesis::problem::Grasp;

/// The part `[t0, t1]` of `e` as an edge: same index and direction, its own ends, length and
/// torques (τ is linear along an edge); `e` itself for `[0, 1]`.
fn piece(e: &Edge, t0: f64, t1: f64) -> Edge {
    if t0 == 0.0 && t1 == 1.0 {
        // The whole edge, bit for bit (an unblocked edge is searched as without the rule).
        return *e;
    }
    Edge {
        start: e.point_at(t0),
        end: e.point_at(t1),
        length: e.length * (t1 - t0),
        tau_start: e.tau_at(t0),
        tau_end: e.tau_at(t1),
        ..*e
    }
}

/// The edges of `polygon`, or with `reachable_only` their intervals that `tip` reaches (in the
/// polygon's edge order, each edge's pieces by t), each longer than `2 · margin`.
pub(crate) fn searched(
    polygon: &Polygon,
    tip: &Fingertip,
    obstacles: &Obstacles,
    reachable_only: bool,
    margin: f64,
) -> Vec<Edge> {
    let edges = polygon.edges();
    let all: Vec<Edge> = if reachable_only {
        edges
            .iter()
            .flat_map(|e| {
                fingertip::reachable_intervals_among(polygon, tip, obstacles, e.index)
                    .into_iter()
                    .filter_map(move |span| inset(polygon, tip, obstacles, e, span))
                    .map(move |[t0, t1]| piece(e, t0, t1))
            })
            .collect()
    } else {
        edges
    };
    all.into_iter()
        .filter(|e| 2.0 * margin < e.length)
        .collect()
}

/// The reachable interval `[t0, t1]` of `e` with each end whose contact is blocked (it
/// borders a blocked part, or is a vertex blocked alone) moved inwards until the contacts
/// there are reachable too, by [`fingertip::reachable`], after the
/// round trip t → τ → t that [`on_polygon`] makes (an interval's ends are limits of reachable
/// contacts, and the search puts contacts at the ends of its pieces: a hole's corner gave a
/// contact 2·10⁻⁹ from its blocked end, marked unreachable, issue 20). None when nothing of
/// the interval is left.
fn inset(
    polygon: &Polygon,
    tip: &Fingertip,
    obstacles: &Obstacles,
    e: &Edge,
    [t0, t1]: [f64; 2],
) -> Option<[f64; 2]> {
    // The rounding of t_at_tau(tau_at(t)), in t: a few ulps of the torques over the length.
    let step = 8.0 * f64::EPSILON * (1.0 + (e.tau_start.abs() + e.tau_end.abs()) / e.length);
    let reachable = |t: f64| fingertip::reachable_among(polygon, tip, obstacles, e.index, t);
    let end = |from: f64, towards: f64| -> Option<f64> {
        let sign = (towards - from).signum();
        // A free end (most often 0 or 1 of an unblocked edge) stays bit for bit; a vertex
        // jammed against its neighbour (a hole's corner: the blocked part is the vertex
        // alone) does not.
        if reachable(from) && reachable(from + sign * step) {
            return Some(from);
        }
        let mut d = step;
        for _ in 0..64 {
            let t = from + sign * 2.0 * d;
            if (towards - t) * sign <= 0.0 {
                return None;
            }
            if reachable(from + sign * d) && reachable(t) {
                return Some(t);
            }
            d *= 2.0;
        }
        None
    };
    let lo = end(t0, t1)?;
    let hi = end(t1, t0)?;
    (lo < hi).then_some([lo, hi])
}

/// `g` with each contact's `t` and point on its polygon edge (the same values when the
/// piece is the whole edge) and its `reachable` flag (by `tip`, among `obstacles`).
pub(crate) fn on_polygon(
    polygon: &Polygon,
    tip: &Fingertip,
    obstacles: &Obstacles,
    mut g: Grasp,
) -> Grasp {
    for c in &mut g.contacts {
        let e = polygon.edge(c.edge);
        c.t = e.t_at_tau(c.tau).clamp(0.0, 1.0);
        c.point = e.point_at(c.t);
        c.reachable = fingertip::reachable_among(polygon, tip, obstacles, c.edge, c.t);
    }
    g
}
