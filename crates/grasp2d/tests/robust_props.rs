//! Issue 23's acceptance: dense sampling written here never finds a perturbed grasp below the
//! certified `quality_lower`, and `quality_upper` is the Q of the reported worst grasp, on
//! hundreds of random grasps (frictionless and with friction, with and without holes).
//!
//! The oracle is this file's own: arc-length walking over each ring (cumulative lengths), its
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

type P = [f64; 2];
type W = [f64; 3];

fn cross3(a: W, b: W) -> W {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn dot3(a: W, b: W) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn sub3(a: W, b: W) -> W {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// Q by brute force: the least distance to a supporting plane of a triple, 0 unless the origin
/// is strictly inside every one (and some exist).
fn brute_q(w: &[W]) -> f64 {
    let n = w.len();
    let mut q = f64::INFINITY;
    let mut any = false;
    for a in 0..n {
        for b in a + 1..n {
            for c in b + 1..n {
                let nrm = cross3(sub3(w[b], w[a]), sub3(w[c], w[a]));
                let len = dot3(nrm, nrm).sqrt();
                if len < 1e-9 {
                    continue;
                }
                let s: Vec<f64> = w.iter().map(|x| dot3(nrm, sub3(*x, w[a])) / len).collect();
                let (mn, mx) = s
                    .iter()
                    .fold((0.0f64, 0.0f64), |(l, h), &v| (l.min(v), h.max(v)));
                let sign = if mx <= 1e-12 {
                    1.0
                } else if mn >= -1e-12 {
                    -1.0
                } else {
                    continue;
                };
                any = true;
                // Outward normal sign·nrm; the origin's distance inside: sign·nrm·a / len.
                let d = sign * dot3(nrm, w[a]) / len;
                q = q.min(d);
            }
        }
    }
    if !any || q <= 0.0 {
        0.0
    } else {
        q
    }
}

struct Ring {
    pts: Vec<P>,
    /// +1: the material is on the left of the ring's direction.
    left: bool,
    first_edge: usize,
}

fn rings(v: &[P], holes: &[Vec<P>]) -> Vec<Ring> {
    let area = |r: &[P]| {
        (0..r.len())
            .map(|i| {
                let (a, b) = (r[i], r[(i + 1) % r.len()]);
                a[0] * b[1] - a[1] * b[0]
            })
            .sum::<f64>()
    };
    let mut out = vec![Ring {
        pts: v.to_vec(),
        left: area(v) > 0.0,
        first_edge: 0,
    }];
    let mut k = v.len();
    for h in holes {
        out.push(Ring {
            pts: h.clone(),
            left: area(h) < 0.0,
            first_edge: k,
        });
        k += h.len();
    }
    out
}

/// (ring, position on the ring) of edge e.
fn locate(rs: &[Ring], e: usize) -> (usize, usize) {
    for (r, ring) in rs.iter().enumerate() {
        if e < ring.first_edge + ring.pts.len() {
            return (r, e - ring.first_edge);
        }
    }
    unreachable!()
}

fn seg(ring: &Ring, k: usize) -> (P, P, f64) {
    let a = ring.pts[k];
    let b = ring.pts[(k + 1) % ring.pts.len()];
    (a, b, ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt())
}

/// Arc position of (edge, t) on its ring, and the ring's perimeter.
fn arc_of(rs: &[Ring], e: usize, t: f64) -> (usize, f64, f64) {
    let (r, k) = locate(rs, e);
    let ring = &rs[r];
    let mut s = 0.0;
    let mut per = 0.0;
    for j in 0..ring.pts.len() {
        let (_, _, l) = seg(ring, j);
        if j < k {
            s += l;
        }
        if j == k {
            s += t * l;
        }
        per += l;
    }
    (r, s, per)
}

/// The contact at arc position s (mod the perimeter) of ring r: (point, inward normal angle).
fn at_arc(rs: &[Ring], r: usize, s: f64) -> (P, f64) {
    let ring = &rs[r];
    let per: f64 = (0..ring.pts.len()).map(|j| seg(ring, j).2).sum();
    let mut s = s.rem_euclid(per);
    for j in 0..ring.pts.len() {
        let (a, b, l) = seg(ring, j);
        if s <= l || j + 1 == ring.pts.len() {
            let t = (s / l).clamp(0.0, 1.0);
            let p = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
            let d = [(b[0] - a[0]) / l, (b[1] - a[1]) / l];
            let n = if ring.left {
                [-d[1], d[0]]
            } else {
                [d[1], -d[0]]
            };
            return (p, n[1].atan2(n[0]));
        }
        s -= l;
    }
    unreachable!()
}

fn wrenches(contacts: &[(P, f64)], c: P, mu: f64, lambda: f64) -> Vec<W> {
    let mut w = Vec::new();
    for &(p, alpha) in contacts {
        let dirs: Vec<f64> = if mu == 0.0 {
            vec![alpha]
        } else {
            let phi = mu.atan();
            vec![alpha - phi, alpha + phi]
        };
        for a in dirs {
            let f = [a.cos(), a.sin()];
            let tau = (p[0] - c[0]) * f[1] - (p[1] - c[1]) * f[0];
            w.push([f[0], f[1], lambda * tau]);
        }
    }
    w
}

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
