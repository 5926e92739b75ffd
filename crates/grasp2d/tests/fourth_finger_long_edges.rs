//! The fourth finger on long edges with small λ (issue 8): torque ranges up to 10⁷ and
//! λ in [10⁻⁶, 10]. The answer's Q must reach the best Q of an independent search — a
//! linear and an asinh-spaced grid of τ over the edge, refined by golden section around
//! the best grid point — with Q computed here from the tetrahedron, not by the library.

use grasp2d::fourth_finger::{solve, Problem};
use std::f64::consts::{PI, TAU};

#[path = "../src/test_rng.rs"]
mod rng;
use rng::Rng;

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(u: [f64; 3], v: [f64; 3]) -> [f64; 3] {
    [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ]
}

fn dot(u: [f64; 3], v: [f64; 3]) -> f64 {
    u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
}

/// Independent Q of four wrenches: for each face, the origin must lie strictly on the side
/// of the opposite vertex (else Q = 0); Q is the smallest distance to the face planes.
fn brute_quality(w: &[[f64; 3]; 4]) -> f64 {
    // Two distinct forces (two pairs of fingers on two edges) cannot positively span the
    // plane: the set is flat, though rounding can tilt its faces by 10⁻¹⁷.
    let mut forces: Vec<[u64; 2]> = w.iter().map(|x| [x[0].to_bits(), x[1].to_bits()]).collect();
    forces.sort_unstable();
    forces.dedup();
    if forces.len() < 3 {
        return 0.0;
    }
    let mut q = f64::INFINITY;
    for skip in 0..4 {
        let p: Vec<[f64; 3]> = (0..4).filter(|&i| i != skip).map(|i| w[i]).collect();
        let n = cross(sub(p[1], p[0]), sub(p[2], p[0]));
        let nn = dot(n, n).sqrt();
        if nn == 0.0 {
            return 0.0;
        }
        // Plane n·x = c; the origin gives n·0 − c = −c, the opposite vertex n·w − c.
        let c = dot(n, p[0]);
        let vertex = dot(n, w[skip]) - c;
        let origin = -c;
        if origin == 0.0 || vertex.signum() != origin.signum() {
            return 0.0;
        }
        q = q.min(origin.abs() / nn);
    }
    q
}

fn wrenches(p: &Problem, tau4: f64) -> [[f64; 3]; 4] {
    let w = |a: f64, t: f64| [a.cos(), a.sin(), p.lambda * t];
    [
        w(p.fingers[0].alpha, p.fingers[0].tau),
        w(p.fingers[1].alpha, p.fingers[1].tau),
        w(p.fingers[2].alpha, p.fingers[2].tau),
        w(p.alpha4, tau4),
    ]
}

/// The best Q found on the edge: 1001 linear and 1001 asinh-spaced grid points (dense near
/// the fingers' torques, geometric towards far ends), then golden section on the bracket
/// of the best grid point. Returns (τ, Q).
fn dense_search(p: &Problem) -> (f64, f64) {
    let [lo, hi] = p.tau_range;
    let q = |t: f64| brute_quality(&wrenches(p, t));
    let n = 1000;
    let mut grid: Vec<f64> = (0..=n)
        .map(|i| lo + (hi - lo) * i as f64 / n as f64)
        .collect();
    // asinh spacing about the centre of the fingers' torques, with a unit of about their
    // spread, so both the neighbourhood of the fingers and the far end get points.
    let taus = p.fingers.map(|f| f.tau);
    let centre = taus.iter().sum::<f64>() / 3.0;
    let spread = taus
        .iter()
        .fold(0.0f64, |m, t| m.max((t - centre).abs()))
        .max(1e-3);
    let (a, b) = (
        ((lo - centre) / spread).asinh(),
        ((hi - centre) / spread).asinh(),
    );
    grid.extend((0..=n).map(|i| {
        let u = a + (b - a) * i as f64 / n as f64;
        (centre + spread * u.sinh()).clamp(lo, hi)
    }));
    grid.sort_by(f64::total_cmp);
    grid.dedup();
    let (mut best_i, mut best_q) = (0, f64::NEG_INFINITY);
    for (i, &t) in grid.iter().enumerate() {
        let v = q(t);
        if v > best_q {
            best_i = i;
            best_q = v;
        }
    }
    if best_q <= 0.0 {
        return (grid[best_i], 0.0);
    }
    // Golden section on the two grid intervals beside the best point (Q is unimodal
    // inside R_fc4, and R_fc4 ∩ R4 contains the best point).
    let (mut x0, mut x3) = (
        grid[best_i.saturating_sub(1)],
        grid[(best_i + 1).min(grid.len() - 1)],
    );
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let (mut x1, mut x2) = (x3 - g * (x3 - x0), x0 + g * (x3 - x0));
    let (mut q1, mut q2) = (q(x1), q(x2));
    for _ in 0..200 {
        if q1 >= q2 {
            x3 = x2;
            x2 = x1;
            q2 = q1;
            x1 = x3 - g * (x3 - x0);
            q1 = q(x1);
        } else {
            x0 = x1;
            x1 = x2;
            q1 = q2;
            x2 = x0 + g * (x3 - x0);
            q2 = q(x2);
        }
        if x3 - x0 <= 1e-15 * (1.0 + x0.abs().max(x3.abs())) {
            break;
        }
    }
    let mut best = (grid[best_i], best_q);
    for (t, v) in [(x1, q1), (x2, q2)] {
        if v > best.1 {
            best = (t, v);
        }
    }
    best
}

/// A random problem: generic directions (sometimes two fingers on one edge or the fourth
/// on a known edge), fingers' torques in [−2, 2], an edge from near the fingers out to a
/// log-uniform length up to 10⁷ on one or both sides, λ log-uniform in [10⁻⁶, 10].
fn random_problem(rng: &mut Rng) -> Problem {
    let mut a = [0.0; 4].map(|_| rng.range(0.0, TAU));
    match (rng.next() * 10.0) as u32 {
        0 => a[2] = a[0],
        1 => a[3] = a[1],
        2 => a[1] = (a[0] + PI).rem_euclid(TAU),
        _ => {}
    }
    let t = [0.0; 3].map(|_| rng.range(-2.0, 2.0));
    let start = rng.range(-3.0, 2.0);
    let long = rng.log_range(1e-1, 1e7);
    let range = match (rng.next() * 4.0) as u32 {
        0 => [start - long, start + rng.log_range(1e-2, 3.0)],
        1 => [start - long, start + rng.log_range(1e-1, 1e7)],
        _ => [start, start + long],
    };
    let mut p = Problem::new([(a[0], t[0]), (a[1], t[1]), (a[2], t[2])], a[3], range);
    p.lambda = rng.log_range(1e-6, 10.0);
    p
}

/// Relative tolerance of the comparison with the search (the search's own Q at the
/// golden-section point is exact to rounding; the solver's optimum is a crossing).
const REL: f64 = 1e-7;

/// Run `n` random problems from `seed`; returns (feasible cases, failure messages).
fn check_many(seed: u64, n: usize) -> (usize, Vec<String>) {
    let mut rng = Rng(seed);
    let mut feasible = 0;
    let mut failures = Vec::new();
    for _ in 0..n {
        let p = random_problem(&mut rng);
        let s = match solve(&p) {
            Ok(s) => s,
            Err(e) => {
                failures.push(format!("{p:?}: error {e}"));
                continue;
            }
        };
        let (t_best, q_best) = dense_search(&p);
        let q_answer = match s.tau_opt {
            Some(t) => {
                feasible += 1;
                let [lo, hi] = p.tau_range;
                if !(lo..=hi).contains(&t) {
                    failures.push(format!("{p:?}: τ_opt {t} off the edge"));
                    continue;
                }
                let q = brute_quality(&wrenches(&p, t));
                if (q - s.quality).abs() > 1e-9 * (q + 1e-300).max(s.quality) + 1e-15 {
                    failures.push(format!("{p:?}: reported Q {} vs {q}", s.quality));
                }
                q
            }
            None => 0.0,
        };
        if q_answer < q_best * (1.0 - REL) && !(s.uncertain && q_best < 1e-12) {
            failures.push(format!(
                "{p:?}: answer τ {:?} Q {q_answer:e} < search τ {t_best} Q {q_best:e} ({})",
                s.tau_opt, s.method
            ));
        }
    }
    (feasible, failures)
}

fn assert_none_fail(seed: u64, n: usize) {
    let (feasible, failures) = check_many(seed, n);
    assert!(
        failures.is_empty(),
        "{} of {n} problems ({feasible} feasible) fail, e.g.\n{}",
        failures.len(),
        failures[..failures.len().min(5)].join("\n")
    );
    assert!(feasible > n / 10, "only {feasible} feasible of {n}");
}

#[test]
fn long_edges_small_lambda_reach_the_search_optimum_seed_1() {
    assert_none_fail(0x9e37_79b9_7f4a_7c15, 2500);
}

#[test]
fn long_edges_small_lambda_reach_the_search_optimum_seed_2() {
    assert_none_fail(0xd1b5_4a32_d192_ed03, 2500);
}

/// The reproducer of issue 8: the crossing D1 = D2 at τ ≈ −1.4793 was lost, and the
/// answer was D1 = D3 at τ ≈ −1.0552 with Q 37 times smaller.
#[test]
fn issue_8_reproducer() {
    let mut p = Problem::new(
        [
            (0.35402018086828835, 0.6400679429196248),
            (4.83687228683177, -0.012960326427576607),
            (1.1502922238016635, 1.369715182727235),
        ],
        3.8455817771871463,
        [-2.149422441184432, 11571.68568759007],
    );
    p.lambda = 7.68535928851767e-05;
    let s = solve(&p).unwrap();
    let t = s.tau_opt.unwrap();
    assert!((t - (-1.47928)).abs() < 1e-4, "τ_opt {t}");
    assert!((s.quality - 1.607e-5).abs() < 1e-8, "Q {}", s.quality);
    assert!(!s.uncertain);
    let (_, q_best) = dense_search(&p);
    assert!(
        s.quality >= q_best * (1.0 - REL),
        "{} < {q_best}",
        s.quality
    );
    // The same answer as with the edge cut at τ = 0 (the far end does not matter).
    p.tau_range[1] = 0.0;
    let short = solve(&p).unwrap();
    assert!((short.tau_opt.unwrap() - t).abs() < 1e-9 * (1.0 + t.abs()));
    assert!((short.quality - s.quality).abs() < 1e-12);
}

/// A unit-sized triangle whose centre of mass is 10² … 10⁷ away, λ = 1/r_max as polygon
/// documents default to, three fingers at random points of random edges (two on one edge
/// half of the time, the degenerate procedure) and the fourth on a random edge: the wrenches'
/// torques are large next to their differences (issue 20, item 0).
fn far_problem(rng: &mut Rng) -> Problem {
    use grasp2d::fourth_finger::Finger;
    use grasp2d::Polygon;
    loop {
        let v: Vec<[f64; 2]> = (0..3)
            .map(|_| [rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)])
            .collect();
        let d = rng.log_range(1e2, 1e7);
        let a = rng.range(0.0, TAU);
        let Ok(poly) = Polygon::new(v, Some([d * a.cos(), d * a.sin()])) else {
            continue;
        };
        let e0 = (rng.next() * 3.0) as usize % 3;
        let edges = if rng.next() < 0.5 {
            [e0, (e0 + 1) % 3, e0]
        } else {
            [e0, (e0 + 1) % 3, (e0 + 2) % 3]
        };
        let fingers: [Finger; 3] = edges.map(|e| Finger::on_edge(&poly.edge(e), rng.next()));
        let mut p = Problem::on_edge(fingers, &poly.edge((rng.next() * 3.0) as usize % 3));
        let r_max = poly
            .vertices()
            .iter()
            .map(|q| {
                let c = poly.center_of_mass();
                (q[0] - c[0]).hypot(q[1] - c[1])
            })
            .fold(0.0, f64::max);
        p.lambda = 1.0 / r_max;
        return p;
    }
}

/// The issue's reproducer: a triangle 10⁶ from its centre of mass, two fingers on edge 0
/// (the degenerate procedure). The crossing D1 = D3 came from a quartic whose coefficients
/// had lost it: τ 2·10⁻⁹ off (relative), Q 1.8432·10⁻⁸ where 1.9033·10⁻⁸ exists. Now the
/// answer reaches the dense search, and so do 4000 problems of that shape.
#[test]
fn far_centre_of_mass_reaches_the_search_optimum() {
    use grasp2d::fourth_finger::Finger;
    use grasp2d::Polygon;
    let poly = Polygon::new(
        vec![[-0.786, 0.618], [-0.997, 0.072], [-0.125, -0.992]],
        Some([-443142.5, 736058.5]),
    )
    .unwrap();
    let fingers: [Finger; 3] =
        [(0, 0.0), (1, 0.5), (0, 0.5)].map(|(e, t)| Finger::on_edge(&poly.edge(e), t));
    let mut p = Problem::on_edge(fingers, &poly.edge(2));
    p.lambda = 1.1639253222840778e-06;
    let s = solve(&p).unwrap();
    let (_, q_best) = dense_search(&p);
    assert!(q_best > 1.9e-8, "{q_best}");
    assert!(
        s.quality >= q_best * (1.0 - REL),
        "{} < {q_best} ({})",
        s.quality,
        s.method
    );

    let mut rng = Rng(0x0fa2_ce27_e20f_a11e);
    let (mut feasible, mut failures) = (0, Vec::new());
    for _ in 0..4000 {
        let p = far_problem(&mut rng);
        let s = solve(&p).unwrap();
        let (t_best, q_best) = dense_search(&p);
        if s.tau_opt.is_some() {
            feasible += 1;
        }
        if s.quality < q_best * (1.0 - 1e-6) && !(s.uncertain && q_best < 1e-12) {
            failures.push(format!(
                "{p:?}: τ {:?} Q {:e} < search τ {t_best} Q {q_best:e} ({})",
                s.tau_opt, s.quality, s.method
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of 4000 fail, e.g.\n{}",
        failures.len(),
        failures[..failures.len().min(3)].join("\n")
    );
    assert!(feasible > 100, "only {feasible} feasible");
}
