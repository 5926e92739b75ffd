//! No region has slack to be centred in (docs/paper001.md, "Margin, and why windows are not
//! re-centred").
//!
//! For random frictionless and friction problems (fixed seeds), every window of every
//! force-closure grasp that is shorter than its edge is slid along it, the other windows held,
//! and the box is tested at 400 positions by brute force — all its vertices force-closure,
//! decided by grasp2d::metrics::check on the grasp's four primitive wrenches, not by δ/ε. No
//! shift of a step or more passes: the growth left no window room to slide (room would have let
//! it grow). Windows shorter than their edge must occur, and half of each must be seen to slide
//! inside it, so the test is not vacuous.

use grasp2d::metrics::check::check;
use grasp2d::regions::{solve, GraspRegions, RegionProblem};
use std::f64::consts::TAU;

#[path = "../src/test_rng.rs"]
mod rng;
use rng::Rng;

/// Whether every vertex of the box `regions`, each side pulled in by [`INSET`] (a region's box
/// touches the boundary of force closure, where Q = 0), is force-closure for grasp `g`.
fn box_is_force_closure(p: &RegionProblem, g: &GraspRegions, regions: &[[f64; 2]]) -> bool {
    let m = g.contacts.len();
    (0..1u32 << m).all(|mask| {
        let tau = |c: usize| {
            let q = g.contacts.iter().position(|&x| x == c).unwrap();
            let [lo, hi] = regions[c];
            let inset = INSET * (hi - lo);
            if (mask >> q) & 1 == 0 {
                lo + inset
            } else {
                hi - inset
            }
        };
        let w: Vec<_> = g
            .grasp
            .wrenches
            .iter()
            .map(|&i| {
                let prim = &p.primitives()[i];
                prim.wrench(tau(prim.contact), 1.0)
            })
            .collect();
        check(&w).map(|c| c.force_closure).unwrap_or(false)
    })
}

/// How far (relative to its length) each side of a box is pulled in before its vertices are
/// tested; far below the 1/400 of the room that a shift step is.
const INSET: f64 = 1e-7;

#[test]
fn no_window_has_room_to_slide() {
    let mut rng = Rng(0xce17_0010);
    let mut shorter = 0;
    for case in 0..120 {
        let n = 3 + (case % 2);
        let contacts: Vec<(f64, [f64; 2], f64)> = (0..n)
            .map(|_| {
                let lo = rng.range(-2.0, 1.0);
                (
                    rng.range(0.0, TAU),
                    [lo, lo + rng.range(0.3, 2.5)],
                    rng.range(-0.5, 0.5),
                )
            })
            .collect();
        let p = if n == 4 {
            RegionProblem::frictionless(&contacts.iter().map(|c| (c.0, c.1)).collect::<Vec<_>>())
        } else {
            RegionProblem::with_friction(
                &contacts,
                0.4,
                grasp2d::geometry::contact::Convention::Exact,
            )
        };
        let Ok(p) = p else { continue };
        let Ok(r) = solve(&p) else { continue };
        for g in &r.grasps {
            for &c in &g.contacts {
                let [e0, e1] = p.ranges()[c];
                let [a, b] = g.regions[c];
                let len = b - a;
                let (left, right) = (a - e0, e1 - b);
                if left + right < 1e-6 * (e1 - e0) {
                    continue;
                }
                let steps = 400;
                let h = (left + right) / steps as f64;
                let ok = |s: f64| {
                    let mut regions = g.regions.clone();
                    regions[c] = [a + s, a + s + len];
                    box_is_force_closure(&p, g, &regions)
                };
                // The reach of the feasible shifts on each side (the window itself passes).
                let reach = |dir: f64, room: f64| {
                    let k_max = (room / h).floor() as usize;
                    (1..=k_max)
                        .take_while(|&k| ok(dir * k as f64 * h))
                        .last()
                        .unwrap_or(0) as f64
                        * h
                };
                assert!(
                    ok(0.0),
                    "case {case}: the region's own box fails the brute force"
                );
                let (down, up) = (reach(-1.0, left), reach(1.0, right));
                assert!(
                    down == 0.0 && up == 0.0,
                    "case {case}, grasp {:?}, contact {c}: slides {down} down, {up} up",
                    g.labels
                );
                // The brute force does see room: half the window slides by an eighth of it
                // either way and stays inside the region, hence force-closure.
                let half = |s: f64| {
                    let mut regions = g.regions.clone();
                    regions[c] = [a + 0.25 * len + s, a + 0.75 * len + s];
                    box_is_force_closure(&p, g, &regions)
                };
                if len > 0.0 {
                    assert!(half(0.125 * len) && half(-0.125 * len), "case {case}");
                }
                shorter += 1;
            }
        }
    }
    assert!(
        shorter >= 50,
        "only {shorter} windows shorter than their edge"
    );
}
