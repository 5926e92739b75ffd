//! Robust synthesis (issue 23, item 4) against a brute force written here: a grid of nominal
//! grasps on small outlines, each grasp's worst case by dense sampling of its uncertainty set
//! (a product grid of arc displacements per contact, both sides of every vertex in reach, and
//! of μ over its interval), with the oracle of `common/robust_oracle.rs`. The certified
//! answer's proved worst case is at least the grid's best sampled worst case (less the
//! sampling error in μ and the tolerance), its upper bound is too, and no sample of the
//! answer's own set goes below its proved worst case.

use grasp2d::robust::synthesis::{robust_synthesize, SetUncertainty};
use grasp2d::synthesis::Rules;
use grasp2d::Polygon;

#[path = "common/robust_oracle.rs"]
mod robust_oracle;
use robust_oracle::*;

struct Outline {
    poly: Polygon,
    rs: Vec<Ring>,
}

fn outline(v: Vec<P>, holes: Vec<Vec<P>>) -> Outline {
    let rs = rings(&v, &holes);
    Outline {
        poly: Polygon::with_holes(v, holes, None).unwrap(),
        rs,
    }
}

/// Displacements sampled for one contact at arc position s0 of ring r: `p` evenly over
/// [−δ, δ] (ends included) and 10⁻⁹ either side of every vertex strictly within reach.
fn displacements(o: &Outline, r: usize, s0: f64, delta: f64, p: usize) -> Vec<f64> {
    let mut d: Vec<f64> = (0..p)
        .map(|j| -delta + 2.0 * delta * j as f64 / (p - 1) as f64)
        .collect();
    let ring = &o.rs[r];
    let per: f64 = (0..ring.pts.len()).map(|j| seg(ring, j).2).sum();
    let mut v = 0.0;
    for j in 0..ring.pts.len() {
        for shift in [-per, 0.0, per] {
            let x = v + shift - s0;
            if x.abs() < delta {
                d.extend([x - 1e-9, x + 1e-9]);
            }
        }
        v += seg(ring, j).2;
    }
    d
}

/// The least sampled Q of the grasp with contacts at `(edge, t)`, radius δ, μ samples.
fn sampled_worst(o: &Outline, contacts: &[(usize, f64)], delta: f64, mus: &[f64], p: usize) -> f64 {
    let com = o.poly.center_of_mass();
    let arcs: Vec<(usize, f64)> = contacts
        .iter()
        .map(|&(e, t)| {
            let (r, s, _) = arc_of(&o.rs, e, t);
            (r, s)
        })
        .collect();
    let ds: Vec<Vec<f64>> = arcs
        .iter()
        .map(|&(r, s)| displacements(o, r, s, delta, p))
        .collect();
    let mut worst = f64::INFINITY;
    let mut idx = vec![0usize; ds.len()];
    loop {
        let cs: Vec<(P, f64)> = arcs
            .iter()
            .zip(&idx)
            .zip(&ds)
            .map(|((&(r, s), &i), d)| at_arc(&o.rs, r, s + d[i]))
            .collect();
        for &mu in mus {
            worst = worst.min(brute_q(&wrenches(&cs, com, mu, 1.0)));
        }
        let mut j = 0;
        loop {
            if j == idx.len() {
                return worst;
            }
            idx[j] += 1;
            if idx[j] < ds[j].len() {
                break;
            }
            idx[j] = 0;
            j += 1;
        }
    }
}

/// The best sampled worst case over a grid of `m` positions per edge (ends included).
fn brute_best(o: &Outline, k: usize, delta: f64, mus: &[f64], m: usize, p: usize) -> f64 {
    let n = o.poly.len();
    let mut best = 0.0_f64;
    let mut edges = vec![0usize; k];
    let mut pos = vec![0usize; k];
    loop {
        // Every multiset of edges, every grid position of each finger.
        if edges.windows(2).all(|w| w[0] <= w[1]) {
            pos.iter_mut().for_each(|x| *x = 0);
            loop {
                let contacts: Vec<(usize, f64)> = edges
                    .iter()
                    .zip(&pos)
                    .map(|(&e, &j)| (e, j as f64 / (m - 1) as f64))
                    .collect();
                let com = o.poly.center_of_mass();
                let nominal: Vec<(P, f64)> = contacts
                    .iter()
                    .map(|&(e, t)| {
                        let (r, s, _) = arc_of(&o.rs, e, t);
                        at_arc(&o.rs, r, s)
                    })
                    .collect();
                // A worst case is at most the nominal Q: skip what cannot beat the best.
                let q0 = mus
                    .iter()
                    .map(|&mu| brute_q(&wrenches(&nominal, com, mu, 1.0)))
                    .fold(f64::INFINITY, f64::min);
                if q0 > best {
                    best = best.max(sampled_worst(o, &contacts, delta, mus, p));
                }
                let mut j = 0;
                while j < k {
                    pos[j] += 1;
                    if pos[j] < m {
                        break;
                    }
                    pos[j] = 0;
                    j += 1;
                }
                if j == k {
                    break;
                }
            }
        }
        let mut j = 0;
        while j < k {
            edges[j] += 1;
            if edges[j] < n {
                break;
            }
            edges[j] = 0;
            j += 1;
        }
        if j == k {
            return best;
        }
    }
}

struct Case {
    name: &'static str,
    o: Outline,
    k: usize,
    mu: f64,
    unc: SetUncertainty,
    /// Grid positions per edge, displacement samples per contact.
    m: usize,
    p: usize,
}

fn cases() -> Vec<Case> {
    let rect = || vec![[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]];
    let tri = || vec![[0.0, 0.0], [2.0, 0.0], [0.6, 1.4]];
    let plate = || {
        outline(
            vec![[0.0, 0.0], [3.0, 0.0], [3.0, 2.0], [0.0, 2.0]],
            vec![vec![[1.0, 0.6], [1.0, 1.4], [2.0, 1.4], [2.0, 0.6]]],
        )
    };
    vec![
        Case {
            name: "rectangle, 2 friction fingers",
            o: outline(rect(), vec![]),
            k: 2,
            mu: 0.5,
            unc: SetUncertainty {
                contact: 0.2,
                mu: None,
            },
            m: 21,
            p: 9,
        },
        Case {
            name: "plate with a hole, 2 friction fingers",
            o: plate(),
            k: 2,
            mu: 0.4,
            unc: SetUncertainty {
                contact: 0.25,
                mu: None,
            },
            m: 13,
            p: 7,
        },
        Case {
            name: "triangle, 3 friction fingers",
            o: outline(tri(), vec![]),
            k: 3,
            mu: 0.3,
            unc: SetUncertainty {
                contact: 0.15,
                mu: None,
            },
            m: 11,
            p: 5,
        },
        Case {
            name: "rectangle, 2 fingers, friction interval",
            o: outline(rect(), vec![]),
            k: 2,
            mu: 0.5,
            unc: SetUncertainty {
                contact: 0.2,
                mu: Some([0.3, 0.6]),
            },
            m: 21,
            p: 7,
        },
        Case {
            name: "square, 4 frictionless fingers",
            o: outline(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], vec![]),
            k: 4,
            mu: 0.0,
            unc: SetUncertainty {
                contact: 0.1,
                mu: None,
            },
            m: 9,
            p: 3,
        },
    ]
}

#[test]
fn robust_synthesis_beats_the_brute_force_grid() {
    for c in cases() {
        let rules = Rules {
            fingers: c.k,
            mu: c.mu,
            ..Rules::default()
        };
        let a = robust_synthesize(&c.o.poly, &rules, &c.unc, &grasp2d::cancel::NEVER).unwrap();
        assert!(a.certified, "{}: {a:?}", c.name);
        assert!(a.quality_lower > 0.0, "{}", c.name);
        let (mus, mu_err): (Vec<f64>, f64) = match c.unc.mu {
            None => (vec![c.mu], 0.0),
            Some([lo, hi]) => {
                let n = 9;
                let mus: Vec<f64> = (0..n)
                    .map(|j| lo + (hi - lo) * j as f64 / (n - 1) as f64)
                    .collect();
                // The sampled worst case over μ is within half a step in φ times the wrench
                // norm's bound of the true one (docs/robust.md, "Friction").
                let step = (hi.atan() - lo.atan()) / (n - 1) as f64;
                (mus, 0.5 * step * (1.0 + 4.0_f64).sqrt())
            }
        };
        let best = brute_best(&c.o, c.k, c.unc.contact, &mus, c.m, c.p);
        assert!(best > 0.0, "{}", c.name);
        let tol = 1e-3 * best + mu_err + 1e-9;
        assert!(
            a.quality_lower >= best - tol,
            "{}: proved {} below the grid's best sampled worst case {best}",
            c.name,
            a.quality_lower
        );
        assert!(
            a.upper_bound >= best - mu_err - 1e-9,
            "{}: bound {} < {best}",
            c.name,
            a.upper_bound
        );
        // The answer's own set: no sample below its proved worst case.
        let own: Vec<(usize, f64)> = a.contacts.iter().map(|x| (x.edge, x.t)).collect();
        let w = sampled_worst(&c.o, &own, c.unc.contact, &mus, 2 * c.p + 1);
        assert!(
            w >= a.quality_lower - 1e-9,
            "{}: sampled {w} < proved {}",
            c.name,
            a.quality_lower
        );
        assert!(a.quality_upper >= a.quality_lower && a.quality_upper <= w + mu_err + 1e-9);
        // The nominal Q given up: the plain optimum against this grasp's nominal Q.
        assert!(a.nominal_quality >= a.quality_lower - 1e-12);
        assert!(
            a.nominal_optimum >= a.nominal_quality * (1.0 - 2e-3),
            "{}",
            c.name
        );
        assert_eq!(a.given_up, a.nominal_optimum - a.nominal_quality);
        eprintln!(
            "{}: proved {:.6} bound {:.6} grid best {best:.6}; nominal {:.6} of optimum {:.6}; {} boxes, {:.2} s",
            c.name, a.quality_lower, a.upper_bound, a.nominal_quality, a.nominal_optimum, a.boxes, a.seconds
        );
    }
}

#[test]
fn a_time_limit_stops_uncertified_with_a_proved_worst_case() {
    let star: Vec<P> = (0..12)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / 12.0;
            let r = if i % 2 == 0 { 1.0 } else { 0.6 };
            [r * a.cos(), r * a.sin()]
        })
        .collect();
    let o = outline(star, vec![]);
    let rules = Rules {
        fingers: 3,
        mu: 0.5,
        time_limit: Some(0.05),
        ..Rules::default()
    };
    let unc = SetUncertainty {
        contact: 0.05,
        mu: None,
    };
    let a = robust_synthesize(&o.poly, &rules, &unc, &grasp2d::cancel::NEVER).unwrap();
    assert!(a.timed_out && !a.certified, "{a:?}");
    assert!(a.upper_bound >= a.quality_lower);
    if !a.contacts.is_empty() {
        let own: Vec<(usize, f64)> = a.contacts.iter().map(|x| (x.edge, x.t)).collect();
        let w = sampled_worst(&o, &own, unc.contact, &[0.5], 9);
        assert!(
            w >= a.quality_lower - 1e-9,
            "sampled {w} < proved {}",
            a.quality_lower
        );
    }
}

/// With δ = 0 and μ fixed, every set is its nominal grasp: the robust optimum is the plain
/// synthesis' optimum (both certified to 10⁻³), found by an independent search.
#[test]
fn zero_uncertainty_is_the_plain_synthesis() {
    for c in cases().into_iter().filter(|c| c.unc.mu.is_none()) {
        let rules = Rules {
            fingers: c.k,
            mu: c.mu,
            ..Rules::default()
        };
        let zero = SetUncertainty {
            contact: 0.0,
            mu: None,
        };
        let a = robust_synthesize(&c.o.poly, &rules, &zero, &grasp2d::cancel::NEVER).unwrap();
        let plain = grasp2d::synthesis::synthesize(&c.o.poly, &rules).unwrap();
        assert!(a.certified && plain.certified, "{}", c.name);
        assert!(
            a.quality_lower >= plain.quality * (1.0 - 2e-3) && a.quality_lower <= plain.upper_bound,
            "{}: robust {} plain {} ({})",
            c.name,
            a.quality_lower,
            plain.quality,
            plain.upper_bound
        );
        assert!(a.upper_bound >= plain.quality, "{}", c.name);
        // δ = 0: the worst case is the nominal Q itself (less the bound's rounding allowance).
        assert!(a.quality_lower <= a.nominal_quality, "{}", c.name);
        assert!(
            a.quality_lower >= a.nominal_quality * (1.0 - 1e-9),
            "{}",
            c.name
        );
        assert_eq!(a.quality_upper, a.nominal_quality, "{}", c.name);
    }
}
