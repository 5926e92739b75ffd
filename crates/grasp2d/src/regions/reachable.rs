//! Independent regions on the reachable parts of the edges only (issue 10; docs/paper001.md,
//! "Reachable regions").
//!
//! On a non-convex object part of an edge may be hidden from a finger approaching along its
//! normal ([`crate::geometry::reach`]). With `reachable_only`, each contact's torque range is
//! one reachable part of its edge instead of the whole edge; an edge cut into several parts
//! gives one problem per choice of a part for every contact, each solved as in paper 001, and
//! the choice whose best grasp has the largest L is the answer (ties: the first choice, in
//! edge order). The box of a grasp must lie in one interval per contact, so this is exact: a
//! box crossing a hidden stretch would contain unreachable contacts.

use crate::cancel;
use crate::error::{Error, Result};
use crate::geometry::contact::Primitive;
use crate::geometry::polygon::{Edge, Polygon};
use crate::geometry::reach::reachable_intervals;
use crate::regions::{solve_cancellable, RegionProblem, Regions};
use std::sync::atomic::AtomicBool;

/// Most choices of reachable parts solved for one document (each is a full regions problem).
pub const MAX_REACHABLE_CHOICES: usize = 256;

/// The torque ranges `[τ_lo, τ_hi]` of the reachable parts of `edge` of `poly` (parts of zero
/// length dropped).
///
/// ```
/// use grasp2d::regions::reachable::reachable_tau_ranges;
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let e = square.edge(0);
/// assert_eq!(reachable_tau_ranges(&square, &e), vec![e.tau_range()]);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn reachable_tau_ranges(poly: &Polygon, edge: &Edge) -> Vec<[f64; 2]> {
    reachable_intervals(poly, edge.index)
        .iter()
        .map(|&[a, b]| {
            let (x, y) = (edge.tau_at(a), edge.tau_at(b));
            [x.min(y), x.max(y)]
        })
        .filter(|r| r[1] > r[0])
        .collect()
}

/// The regions of contacts on `edges` of `poly` with their `primitives`, each contact held to
/// a reachable part of its edge, `margin` from its ends; and the torque range each contact was
/// held to. When an edge
/// has no reachable part, the answer is no grasp, with the reason.
///
/// ```
/// use grasp2d::geometry::contact::Primitive;
/// use grasp2d::regions::reachable::solve_reachable;
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let edges = square.edges();
/// let p: Vec<Primitive> = edges.iter().enumerate().map(|(c, e)| Primitive::frictionless(c, e.alpha)).collect();
/// let (regions, held) = solve_reachable(&square, &edges, p, 0.0, &grasp2d::cancel::NEVER)?;
/// assert!(regions.best.is_some() && held.len() == 4); // a convex square: every edge reachable
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn solve_reachable(
    poly: &Polygon,
    edges: &[Edge],
    primitives: Vec<Primitive>,
    margin: f64,
    cancel: &AtomicBool,
) -> Result<(Regions, Vec<[f64; 2]>)> {
    crate::error::non_negative("margin", margin)?;
    // Each part kept `margin` from its ends (parts too short for it dropped).
    let parts: Vec<Vec<[f64; 2]>> = edges
        .iter()
        .map(|e| {
            reachable_tau_ranges(poly, e)
                .into_iter()
                .filter(|r| margin == 0.0 || r[1] - r[0] > 2.0 * margin)
                .map(|r| [r[0] + margin, r[1] - margin])
                .collect()
        })
        .collect();
    if let Some(c) = parts.iter().position(Vec::is_empty) {
        let regions = Regions {
            best: None,
            grasps: Vec::new(),
            reason: Some(format!(
                "no contact on edge {} (contact {}) is reachable{}: a finger along its normal \
                 meets the object elsewhere first",
                edges[c].index,
                c + 1,
                if margin > 0.0 {
                    format!(" {margin} away from the ends of a reachable part")
                } else {
                    String::new()
                }
            )),
            unsolved: 0,
        };
        return Ok((regions, edges.iter().map(|e| e.tau_range()).collect()));
    }
    let choices = parts
        .iter()
        .try_fold(1usize, |n, p| n.checked_mul(p.len()))
        .filter(|&n| n <= MAX_REACHABLE_CHOICES)
        .ok_or_else(|| {
            Error::invalid(
                "reachable_only",
                format!(
                    "the edges' reachable parts give more than {MAX_REACHABLE_CHOICES} \
                     choices of one part per contact ({:?} parts); use fewer contacts on \
                     edges cut by the object's shadow",
                    parts.iter().map(Vec::len).collect::<Vec<_>>()
                ),
            )
        })?;
    let mut best: Option<(Regions, Vec<[f64; 2]>)> = None;
    for k in 0..choices {
        cancel::check(cancel)?;
        let mut rest = k;
        let ranges: Vec<[f64; 2]> = parts
            .iter()
            .map(|p| {
                let r = p[rest % p.len()];
                rest /= p.len();
                r
            })
            .collect();
        let problem = RegionProblem::new(ranges.clone(), primitives.clone())?;
        let r = solve_cancellable(&problem, cancel)?;
        let length = |x: &Regions| x.best.as_ref().map_or(f64::NEG_INFINITY, |g| g.min_length);
        if best.as_ref().is_none_or(|(b, _)| length(&r) > length(b)) {
            best = Some((r, ranges));
        }
    }
    best.ok_or_else(|| Error::Solver("no choice of reachable parts was solved".into()))
}
