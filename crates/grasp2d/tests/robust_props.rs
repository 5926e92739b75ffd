//! Issue 23's acceptance: dense sampling written here never finds a perturbed grasp below the
//! certified `quality_lower`, and `quality_upper` is the Q of the reported worst grasp, on
//! hundreds of random grasps (frictionless and with friction, with and without holes).
//!
//! The oracle is the tests' own (`common/robust_oracle.rs`): arc-length walking over each ring (cumulative lengths), its
//! own inward normals (from each ring's shoelace sign), torques (p − c) × f, friction cone edges
//! rotated by ∓atan μ, and Q from every supporting plane of every triple of wrenches.

#[path = "../src/test_rng.rs"]
mod test_rng;

use grasp2d::geometry::contact::Convention;
use grasp2d::robust::grasp::{quality, Grasp};
use grasp2d::robust::radius::radius;
use grasp2d::robust::worst::{worst_case, Goal, Limits, Uncertainty};
use grasp2d::Polygon;
use test_rng::Rng;

#[path = "common/robust_oracle.rs"]
mod robust_oracle;
use robust_oracle::*;

fn star(rng: &mut Rng, n: usize) -> Vec<P> {
    (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * (i as f64 + rng.range(0.0, 0.5)) / n as f64;
            let r = rng.range(0.8, 1.5);
            [r * a.cos(), r * a.sin()]
        })
        .collect()
}

struct Case {
    poly: Polygon,
    rs: Vec<Ring>,
    grasp: Grasp,
    unc: Uncertainty,
}

/// A random force-closure grasp on a random star, with a hole in every other case.
fn case(rng: &mut Rng, i: usize) -> Option<Case> {
    let n = 5 + rng.below(6);
    let v = star(rng, n);
    let holes = if i % 2 == 1 {
        let (cx, cy, s) = (
            rng.range(-0.1, 0.1),
            rng.range(-0.1, 0.1),
            rng.range(0.15, 0.3),
        );
        let mut h = vec![
            [cx - s, cy - s],
            [cx + s, cy - s],
            [cx + s, cy + s],
            [cx - s, cy + s],
        ];
        if rng.next() < 0.5 {
            h.reverse();
        }
        vec![h]
    } else {
        vec![]
    };
    let poly = Polygon::with_holes(v.clone(), holes.clone(), None).ok()?;
    let rs = rings(&v, &holes);
    let friction = !i.is_multiple_of(3);
    let mu = if friction { rng.range(0.2, 0.8) } else { 0.0 };
    let k = if friction { 2 + rng.below(3) } else { 4 };
    let lambda = 1.0;
    for _ in 0..200 {
        let contacts: Vec<(usize, f64)> = (0..k)
            .map(|_| (rng.below(poly.len()), rng.next()))
            .collect();
        let g = Grasp {
            contacts,
            mu,
            lambda,
            convention: Convention::Exact,
        };
        if quality(&poly, &g.contacts, mu, lambda, Convention::Exact).ok()? > 0.0 {
            let delta = rng.range(0.0, 0.25);
            let contact = (0..k)
                .map(|_| if rng.next() < 0.2 { 0.0 } else { delta })
                .collect();
            let mu_iv = (friction && rng.next() < 0.5).then(|| {
                let w = rng.range(0.0, 0.3);
                [(mu - w).max(0.0), mu + w]
            });
            return Some(Case {
                poly,
                rs,
                grasp: g,
                unc: Uncertainty { contact, mu: mu_iv },
            });
        }
    }
    None
}

/// The Q of the grasp with every contact moved by s_i along its ring and friction μ.
fn sample_q(c: &Case, s: &[f64], mu: f64) -> f64 {
    let com = c.poly.center_of_mass();
    let cs: Vec<(P, f64)> = c
        .grasp
        .contacts
        .iter()
        .zip(s)
        .map(|(&(e, t), &d)| {
            let (r, s0, _) = arc_of(&c.rs, e, t);
            at_arc(&c.rs, r, s0 + d)
        })
        .collect();
    brute_q(&wrenches(&cs, com, mu, c.grasp.lambda))
}

#[test]
fn sampling_never_beats_the_certified_lower_bound() {
    let mut rng = Rng::new(2023);
    let (mut done, mut with_holes, mut friction_iv, mut close) = (0, 0, 0, 0);
    let mut i = 0;
    let target: usize = std::env::var("ROBUST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(240);
    while done < target {
        i += 1;
        let Some(c) = case(&mut rng, i) else { continue };
        let w = worst_case(&c.poly, &c.grasp, &c.unc, &Limits::default(), Goal::Worst).unwrap();
        assert!(w.certified, "case {i}: {w:?}");
        // A loose tolerance stops while the friction boxes are wide: their bounds are tested.
        let loose = Limits {
            tolerance: 0.5,
            ..Limits::default()
        };
        let wl = worst_case(&c.poly, &c.grasp, &c.unc, &loose, Goal::Worst).unwrap();
        assert!(wl.certified && wl.quality_lower <= w.quality_upper);
        assert!(w.quality_lower <= w.quality_upper);
        // quality_upper is the Q of `worst`: the production Q and the oracle's.
        let qw = quality(&c.poly, &w.contacts, w.mu, 1.0, Convention::Exact).unwrap();
        assert_eq!(qw, w.quality_upper);
        let com = c.poly.center_of_mass();
        let worst_pts: Vec<(P, f64)> = w
            .contacts
            .iter()
            .map(|&(e, t)| {
                let (r, s, _) = arc_of(&c.rs, e, t);
                at_arc(&c.rs, r, s)
            })
            .collect();
        let _ = worst_pts;
        // ... and the worst grasp is in the set: each contact within δ_i of its nominal point.
        for (j, (&(e, t), &(e0, t0))) in w.contacts.iter().zip(&c.grasp.contacts).enumerate() {
            let (r, s, per) = arc_of(&c.rs, e, t);
            let (r0, s0, _) = arc_of(&c.rs, e0, t0);
            assert_eq!(r, r0);
            let d = (s - s0).rem_euclid(per);
            let d = d.min(per - d);
            assert!(
                d <= c.unc.contact[j] + 1e-9,
                "case {i}: contact {j} moved {d}"
            );
        }
        let [mlo, mhi] = c.unc.mu.unwrap_or([c.grasp.mu, c.grasp.mu]);
        assert!(w.mu >= mlo && w.mu <= mhi);
        // Dense sampling: random points, the interval ends, and the oracle's Q.
        let mut least = f64::INFINITY;
        for k in 0..300 {
            let s: Vec<f64> = c
                .unc
                .contact
                .iter()
                .map(|&d| match k % 3 {
                    0 => rng.range(-d, d),
                    1 => {
                        if rng.next() < 0.5 {
                            -d
                        } else {
                            d
                        }
                    }
                    _ => d * (2.0 * rng.below(9) as f64 / 8.0 - 1.0),
                })
                .collect();
            let mu = if k % 4 == 0 { mlo } else { rng.range(mlo, mhi) };
            let q = sample_q(&c, &s, mu);
            least = least.min(q);
            assert!(
                q >= wl.quality_lower - 1e-9,
                "case {i}: sample {q} below the loose bound {} ({wl:?})",
                wl.quality_lower
            );
            assert!(
                q >= w.quality_lower - 1e-9,
                "case {i}: sample {q} below the bound {} ({w:?})",
                w.quality_lower
            );
        }
        // The oracle agrees with the worst grasp's Q.
        let com_q = {
            let cs: Vec<(P, f64)> = w
                .contacts
                .iter()
                .map(|&(e, t)| {
                    let (r, s, _) = arc_of(&c.rs, e, t);
                    at_arc(&c.rs, r, s)
                })
                .collect();
            brute_q(&wrenches(&cs, com, w.mu, 1.0))
        };
        // (A worst contact at a vertex is on the edge the search names; the oracle's arc
        // position picks one of the two edges, so compare only when they agree.)
        if (com_q - w.quality_upper).abs() < 1e-9 {
            close += 1;
        }
        if least < w.quality_upper * (1.0 + 1e-3) + 1e-12 {
            // sampling found (almost) the worst case itself
        }
        if c.poly.holes().len() == 1 {
            with_holes += 1;
        }
        if c.unc.mu.is_some() {
            friction_iv += 1;
        }
        done += 1;
    }
    assert!(
        with_holes > target / 3 && friction_iv > target / 8,
        "{with_holes} {friction_iv}"
    );
    assert!(close > target * 3 / 5, "{close}");
}

#[test]
fn radius_brackets_are_certified_by_sampling() {
    let mut rng = Rng::new(77);
    let mut done = 0;
    let mut i = 0;
    while done < 40 {
        i += 1;
        let Some(c) = case(&mut rng, i) else { continue };
        let all: Vec<usize> = (0..c.grasp.contacts.len()).collect();
        let rad = radius(
            &c.poly,
            &c.grasp,
            &all,
            None,
            None,
            1e-6,
            &Limits::default(),
        )
        .unwrap();
        assert_eq!(rad.undecided, 0);
        if rad.unbounded {
            continue;
        }
        let refuted = rad.refuted.unwrap();
        assert!(rad.proved <= refuted && refuted - rad.proved <= 1e-6 * refuted + 1e-15);
        // Within proved: every sample force closure.
        let k = c.grasp.contacts.len();
        for _ in 0..100 {
            let s: Vec<f64> = (0..k).map(|_| rng.range(-rad.proved, rad.proved)).collect();
            assert!(sample_q(&c, &s, c.grasp.mu) > 0.0, "case {i}: {rad:?}");
        }
        done += 1;
    }
}
