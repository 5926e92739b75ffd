//! The lexicographic (max-min) growth of one grasp's regions after L (docs/paper001.md, "The
//! algorithm and what goes beyond the paper" and "Dedicated box solve", step 7).
//!
//! Only the shortest region is fixed by "max L". Progressive filling grows the others: with the
//! blocked contacts held at their levels and the others at ≥ t, a free contact is blocked when
//! even alone it cannot exceed t; the contacts that can each exceed t can do so together (the
//! branch is convex), so the next level t is one more "max common length" with the blocked
//! ones held. At most four contacts, so at most four rounds.

use crate::error::Result;
use crate::regions::box_exact::{Quadbox, MAX_INVOLVED};
use crate::regions::box_lp::{BoxSolver, Ctx, Objective, Placed};
use crate::regions::problem::Branch;
use crate::tolerances::REGION_GROWTH;

/// The levels reached (one per involved contact) and the box reaching them.
pub(crate) type Grown = ([f64; MAX_INVOLVED], Quadbox);

/// Lexicographic max-min growth of `ctx`'s regions in `branch` from the stage-one box `boxes`
/// of L = `l1`. Returns the levels and the box reaching them (the last box found, placed once).
///
/// The LP path ([`BoxSolver::Lp`]) first maximises the free contacts' total length to spot most
/// contacts that can grow and asks only the others one by one; the closed form asks every free
/// contact directly, all in one pass ([`Ctx::max_lengths`]).
pub(crate) fn grow(ctx: &Ctx<'_>, branch: Branch, l1: f64, mut boxes: Placed) -> Result<Grown> {
    let m = ctx.contacts().len();
    let tol = REGION_GROWTH * ctx.scale;
    let mut full = [0.0; MAX_INVOLVED];
    let mut level: [Option<f64>; MAX_INVOLVED] = [Some(0.0); MAX_INVOLVED];
    for q in 0..m {
        full[q] = ctx.full(q);
        level[q] = if ctx.positive(q) { None } else { Some(0.0) };
    }
    if ctx.whole_edges_fit(branch) {
        let mut edges = [[0.0; 2]; MAX_INVOLVED];
        edges[..m].copy_from_slice(ctx.ranges());
        return Ok((full, edges));
    }
    let mut t = l1;
    loop {
        // A contact whose whole edge is no longer than t cannot grow.
        for q in 0..m {
            if level[q].is_none() && full[q] <= t + tol {
                level[q] = Some(t.min(full[q]));
            }
        }
        let mut free = [0usize; MAX_INVOLVED];
        let mut n_free = 0;
        for q in (0..m).filter(|&q| level[q].is_none()) {
            free[n_free] = q;
            n_free += 1;
        }
        if n_free == 0 {
            break;
        }
        if n_free == 1 {
            // The last free contact: its level is simply its largest length.
            let q = free[0];
            match ctx.solve_placed(branch, &level[..m], Objective::Common)? {
                Some((next, b)) if next >= t => {
                    level[q] = Some(next);
                    boxes = b;
                }
                _ => level[q] = Some(t),
            }
            break;
        }
        let mut floors = [None; MAX_INVOLVED];
        for q in 0..m {
            floors[q] = Some(level[q].unwrap_or(t));
        }
        let summed = if ctx.solver == BoxSolver::Lp {
            let mask = free[..n_free].iter().fold(0u32, |acc, &q| acc | 1 << q);
            let Some((_, summed)) = ctx.solve_box(branch, &floors[..m], Objective::Sum(mask))?
            else {
                break;
            };
            boxes = Placed::Box(summed);
            Some(summed)
        } else {
            None
        };
        // The free contacts the summed box does not show growing are asked one by one.
        let mut ask = [0usize; MAX_INVOLVED];
        let mut n_ask = 0;
        for &q in &free[..n_free] {
            if !summed.as_ref().is_some_and(|b| b[q][1] - b[q][0] > t + tol) {
                ask[n_ask] = q;
                n_ask += 1;
            }
        }
        let lengths = ctx.max_lengths(branch, &floors[..m], &ask[..n_ask])?;
        let mut blocked = [false; MAX_INVOLVED];
        for &q in &ask[..n_ask] {
            match lengths[q] {
                Some(len) if len > t + tol => {}
                _ => blocked[q] = true,
            }
        }
        for q in 0..m {
            if blocked[q] {
                level[q] = Some(t);
            }
        }
        let left = level[..m].iter().filter(|l| l.is_none()).count();
        if left == 0 {
            break;
        }
        if left == 1 {
            continue;
        }
        match ctx.solve_placed(branch, &level[..m], Objective::Common)? {
            Some((next, b)) if next > t + tol => {
                t = next;
                boxes = b;
            }
            // Numerically stalled: hold the rest at t (the current box reaches it).
            _ => {
                for l in level[..m].iter_mut().filter(|l| l.is_none()) {
                    *l = Some(t);
                }
                break;
            }
        }
    }
    let mut levels = [0.0; MAX_INVOLVED];
    for q in 0..m {
        levels[q] = level[q].unwrap_or(t);
    }
    Ok((levels, ctx.place(branch, &boxes)))
}
