//! Contacts displaced along the boundary by arc length (issue 23, `docs/robust.md`, "The
//! uncertainty set").
//!
//! A contact at parameter t of edge e may land anywhere within arc length δ of its nominal
//! point along its ring, passing vertices onto the neighbouring edges of the same ring. The set
//! is a list of [`Piece`]s, each a closed interval of one edge's parameter: the nominal edge's
//! part, then whole edges, then a part of the last edge reached, forward and backward. **A
//! vertex** reached exactly ends the piece of the edge the walk is on; the walk moves onto the
//! next edge only past it, and that edge's piece then starts at the vertex itself (t = 0 going
//! forward, t = 1 going backward): a vertex strictly inside the interval is in the set with the
//! normals of both its edges, a vertex at its very end with the normal of the edge it ends on.
//! When 2δ reaches the ring's perimeter, every edge of the ring is a whole piece.

use crate::error::{Error, Result};
use crate::geometry::polygon::Polygon;

/// A closed interval `[t0, t1]` (t0 ≤ t1) of edge `edge`'s parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Piece {
    /// The edge.
    pub edge: usize,
    /// Lower end of the parameter interval.
    pub t0: f64,
    /// Upper end.
    pub t1: f64,
}

/// The edge before edge `e` on its ring.
///
/// ```
/// use grasp2d::robust::arc::previous_edge;
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// assert_eq!(previous_edge(&square, 0), 3);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn previous_edge(poly: &Polygon, e: usize) -> usize {
    let ring = poly.edge(e).ring;
    let r = poly.ring_edges(ring);
    if e == r.start {
        r.end - 1
    } else {
        e - 1
    }
}

/// The perimeter of the ring edge `e` lies on.
///
/// ```
/// use grasp2d::robust::arc::ring_perimeter;
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// assert_eq!(ring_perimeter(&square, 2), 4.0);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn ring_perimeter(poly: &Polygon, e: usize) -> f64 {
    poly.ring_edges(poly.edge(e).ring)
        .map(|i| poly.edge(i).length)
        .sum()
}

fn check_contact(poly: &Polygon, edge: usize, t: f64) -> Result<()> {
    if edge >= poly.len() {
        return Err(Error::invalid(
            "edge",
            format!("edge index {edge} is out of range 0..{}", poly.len() - 1),
        ));
    }
    if !(0.0..=1.0).contains(&t) {
        return Err(Error::invalid("t", format!("must lie in [0, 1], got {t}")));
    }
    Ok(())
}

/// The pieces of the contacts within arc length `delta` (≥ 0) of parameter `t` on `edge`
/// (module docs). The first piece is always the nominal edge's.
///
/// # Errors
/// An edge out of range, t outside [0, 1], or δ negative or not finite.
///
/// ```
/// use grasp2d::robust::arc::pieces;
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// // 0.1 either side of the middle of the bottom side: one piece, t in [0.4, 0.6].
/// let p = pieces(&square, 0, 0.5, 0.1)?;
/// assert_eq!(p.len(), 1);
/// assert!((p[0].t0 - 0.4).abs() < 1e-12 && (p[0].t1 - 0.6).abs() < 1e-12);
/// // Near a corner the set goes round it onto the next side.
/// assert_eq!(pieces(&square, 0, 0.95, 0.1)?.len(), 2);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn pieces(poly: &Polygon, edge: usize, t: f64, delta: f64) -> Result<Vec<Piece>> {
    check_contact(poly, edge, t)?;
    if !(delta.is_finite() && delta >= 0.0) {
        return Err(Error::invalid(
            "delta",
            format!("must be finite and non-negative, got {delta}"),
        ));
    }
    let ring = poly.edge(edge).ring;
    if 2.0 * delta >= ring_perimeter(poly, edge) {
        let mut all = vec![Piece {
            edge,
            t0: 0.0,
            t1: 1.0,
        }];
        all.extend(poly.ring_edges(ring).filter(|&i| i != edge).map(|i| Piece {
            edge: i,
            t0: 0.0,
            t1: 1.0,
        }));
        return Ok(all);
    }
    let len = poly.edge(edge).length;
    let mut out = vec![Piece {
        edge,
        t0: (t - delta / len).max(0.0),
        t1: (t + delta / len).min(1.0),
    }];
    // Forward: past t = 1 onto the next edges.
    let mut rest = delta - (1.0 - t) * len;
    let mut e = edge;
    while rest > 0.0 {
        e = poly.next_edge(e);
        let l = poly.edge(e).length;
        if rest <= l {
            out.push(Piece {
                edge: e,
                t0: 0.0,
                t1: rest / l,
            });
        } else {
            out.push(Piece {
                edge: e,
                t0: 0.0,
                t1: 1.0,
            });
        }
        rest -= l;
    }
    // Backward: past t = 0 onto the previous edges.
    let mut rest = delta - t * len;
    let mut e = edge;
    while rest > 0.0 {
        e = previous_edge(poly, e);
        let l = poly.edge(e).length;
        if rest <= l {
            out.push(Piece {
                edge: e,
                t0: 1.0 - rest / l,
                t1: 1.0,
            });
        } else {
            out.push(Piece {
                edge: e,
                t0: 0.0,
                t1: 1.0,
            });
        }
        rest -= l;
    }
    Ok(out)
}

/// The contact reached by moving arc length `s` (either sign) from parameter `t` of `edge`
/// along its ring: `(edge, t)`. A walk ending exactly on a vertex stays on the edge it
/// arrived by (as [`pieces`] treats the vertex). |s| is reduced modulo the perimeter.
///
/// # Errors
/// As [`pieces`], and s not finite.
///
/// ```
/// use grasp2d::robust::arc::displaced;
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let (edge, t) = displaced(&square, 0, 0.9, 0.3)?; // 0.3 along the ring from t = 0.9
/// assert_eq!(edge, 1);
/// assert!((t - 0.2).abs() < 1e-12);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn displaced(poly: &Polygon, edge: usize, t: f64, s: f64) -> Result<(usize, f64)> {
    check_contact(poly, edge, t)?;
    if !s.is_finite() {
        return Err(Error::invalid("s", format!("must be finite, got {s}")));
    }
    let per = ring_perimeter(poly, edge);
    let s = if s.abs() > per { s % per } else { s };
    let len = poly.edge(edge).length;
    let (mut e, mut t) = (edge, t);
    if s >= 0.0 {
        let mut rest = s - (1.0 - t) * len;
        if rest <= 0.0 {
            return Ok((e, (t + s / len).min(1.0)));
        }
        loop {
            e = poly.next_edge(e);
            let l = poly.edge(e).length;
            if rest <= l {
                return Ok((e, (rest / l).min(1.0)));
            }
            rest -= l;
        }
    }
    let mut rest = -s - t * len;
    if rest <= 0.0 {
        t = (t + s / len).max(0.0);
        return Ok((e, t));
    }
    loop {
        e = previous_edge(poly, e);
        let l = poly.edge(e).length;
        if rest <= l {
            return Ok((e, (1.0 - rest / l).max(0.0)));
        }
        rest -= l;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square_with_hole() -> Polygon {
        Polygon::with_holes(
            vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]],
            vec![vec![[1.0, 1.0], [1.0, 3.0], [3.0, 3.0], [3.0, 1.0]]],
            None,
        )
        .unwrap()
    }

    #[test]
    fn pieces_walk_around_vertices_of_their_own_ring() {
        let p = square_with_hole();
        // Edge 0 at t = 0.9 (x = 3.6), δ = 1: [2.6, 4] of edge 0, then 0.6 of edge 1.
        let ps = pieces(&p, 0, 0.9, 1.0).unwrap();
        assert_eq!(ps.len(), 2);
        assert!((ps[0].t0 - 0.65).abs() < 1e-12 && ps[0].t1 == 1.0);
        assert_eq!(ps[1].edge, 1);
        assert!((ps[1].t1 - 0.15).abs() < 1e-12 && ps[1].t0 == 0.0);
        // On the hole (edges 4..8, side 2): from edge 4 at t = 0.1 back past its start vertex
        // onto edge 7, never onto the exterior.
        let ps = pieces(&p, 4, 0.1, 0.5).unwrap();
        assert_eq!(ps.iter().map(|q| q.edge).collect::<Vec<_>>(), vec![4, 7]);
        assert!((ps[1].t0 - 0.85).abs() < 1e-12);
        // The whole ring.
        assert_eq!(pieces(&p, 5, 0.5, 4.0).unwrap().len(), 4);
        // Exactly at a vertex: no piece of the next edge.
        let ps = pieces(&p, 0, 0.75, 1.0).unwrap();
        assert_eq!(ps.len(), 1);
        assert!(pieces(&p, 0, 0.5, -1.0).is_err());
        assert!(pieces(&p, 9, 0.5, 1.0).is_err());
    }

    #[test]
    fn displaced_lands_in_the_pieces() {
        let p = square_with_hole();
        let mut rng = crate::test_rng::Rng::new(7);
        for _ in 0..2000 {
            let e = rng.below(8);
            let t = rng.next();
            let d = rng.range(0.0, 7.0);
            let s = rng.range(-d, d);
            let (e2, t2) = displaced(&p, e, t, s).unwrap();
            assert_eq!(p.edge(e2).ring, p.edge(e).ring);
            let ps = pieces(&p, e, t, d).unwrap();
            assert!(
                ps.iter()
                    .any(|q| q.edge == e2 && t2 >= q.t0 - 1e-12 && t2 <= q.t1 + 1e-12),
                "{e} {t} {s} -> {e2} {t2}, {ps:?}"
            );
        }
    }
}
