//! Issue 23, pose: dense sampling of object poses, written here, never finds a Q below the
//! proved `quality_lower` of `robust::pose_worst`, for fingers (frictionless and with
//! friction, some inside a hole) and for parallel jaws; and `quality_upper` is this file's Q
//! of the reported worst pose.
//!
//! The oracle is this file's own: each ring's inward normals from its shoelace sign, the
//! centre of mass from the region's moments, the finger's start on its approach line (2 × the
//! extent back, or half the free distance), the first entry into the material of the moved
//! line, the jaws' extreme crossings of the exterior with the facing rule, the opening limit,
//! wrenches (p − c) × f with cone edges rotated by ∓atan μ, and Q from every supporting plane of
//! every triple of wrenches.

#[path = "../src/test_rng.rs"]
mod test_rng;

use grasp2d::gripper::{JawPose, ParallelJaw};
use grasp2d::regions::friction::Convention;
use grasp2d::robust::grasp::Grasp;
use grasp2d::robust::pose_worst::{worst_pose, Hand, PoseProblem, PoseWorst};
use grasp2d::robust::worst::Limits;
use grasp2d::Polygon;
use test_rng::Rng;

type P = [f64; 2];
type W = [f64; 3];

fn cross2(a: P, b: P) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}
fn dot2(a: P, b: P) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}
fn sub2(a: P, b: P) -> P {
    [a[0] - b[0], a[1] - b[1]]
}

/// Q by brute force over the supporting planes of every triple (0 unless strictly inside).
fn brute_q(w: &[W]) -> f64 {
    let c3 = |a: W, b: W| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let d3 = |a: W, b: W| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let s3 = |a: W, b: W| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let n = w.len();
    let (mut q, mut any) = (f64::INFINITY, false);
    for a in 0..n {
        for b in a + 1..n {
            for c in b + 1..n {
                let nrm = c3(s3(w[b], w[a]), s3(w[c], w[a]));
                let len = d3(nrm, nrm).sqrt();
                if len < 1e-9 {
                    continue;
                }
                let (mut mn, mut mx) = (0.0f64, 0.0f64);
                for x in w {
                    let v = d3(nrm, s3(*x, w[a])) / len;
                    mn = mn.min(v);
                    mx = mx.max(v);
                }
                if mx <= 1e-12 && mn >= -1e-12 {
                    return 0.0; // a flat hull: the origin is never strictly inside
                }
                let sign = if mx <= 1e-12 {
                    1.0
                } else if mn >= -1e-12 {
                    -1.0
                } else {
                    continue;
                };
                any = true;
                q = q.min(sign * d3(nrm, w[a]) / len);
            }
        }
    }
    if !any || q <= 0.0 {
        0.0
    } else {
        q
    }
}

/// The test's own view of the object: segments with inward normals, ring 0 the exterior.
struct Object {
    segs: Vec<(P, P, P, usize)>,
    c: P,
    extent: f64,
}

fn signed_area(r: &[P]) -> f64 {
    (0..r.len())
        .map(|i| cross2(r[i], r[(i + 1) % r.len()]))
        .sum::<f64>()
        / 2.0
}

fn object(ext: &[P], holes: &[Vec<P>]) -> Object {
    let mut segs = Vec::new();
    let (mut m, mut mx, mut my) = (0.0, 0.0, 0.0);
    for (k, r) in std::iter::once(ext)
        .chain(holes.iter().map(Vec::as_slice))
        .enumerate()
    {
        let a = signed_area(r);
        let left = if k == 0 { a > 0.0 } else { a < 0.0 };
        for i in 0..r.len() {
            let (p, q) = (r[i], r[(i + 1) % r.len()]);
            let d = sub2(q, p);
            let l = dot2(d, d).sqrt();
            let n = if left {
                [-d[1] / l, d[0] / l]
            } else {
                [d[1] / l, -d[0] / l]
            };
            segs.push((p, q, n, k));
            // Region moments, signed so that holes subtract.
            let sgn = if k == 0 { a.signum() } else { -a.signum() };
            let w = cross2(p, q) * sgn;
            m += w;
            mx += w * (p[0] + q[0]);
            my += w * (p[1] + q[1]);
        }
    }
    let (mut lo, mut hi) = ([f64::MAX; 2], [f64::MIN; 2]);
    for v in ext {
        for a in 0..2 {
            lo[a] = lo[a].min(v[a]);
            hi[a] = hi[a].max(v[a]);
        }
    }
    Object {
        segs,
        c: [mx / (3.0 * m), my / (3.0 * m)],
        extent: (hi[0] - lo[0]).max(hi[1] - lo[1]),
    }
}

/// First entry (s > s_min) of o + s·d into the material: (s, segment, point).
fn first_entry(ob: &Object, o: P, d: P, s_min: f64) -> Option<(f64, usize, P)> {
    let mut best: Option<(f64, usize, P)> = None;
    for (i, &(a, b, n, _)) in ob.segs.iter().enumerate() {
        if dot2(n, d) <= 0.0 {
            continue;
        }
        let ab = sub2(b, a);
        let den = cross2(d, ab);
        if den == 0.0 {
            continue;
        }
        let ao = sub2(a, o);
        let s = cross2(ao, ab) / den;
        let u = cross2(ao, d) / den;
        if s > s_min && (0.0..=1.0).contains(&u) && best.is_none_or(|x| s < x.0) {
            best = Some((s, i, [a[0] + u * ab[0], a[1] + u * ab[1]]));
        }
    }
    best
}

fn wrench_set(ob: &Object, contacts: &[(P, P)], mu: f64) -> Vec<W> {
    let phi = mu.atan();
    let mut w = Vec::new();
    for &(p, n) in contacts {
        let a = n[1].atan2(n[0]);
        let angles: Vec<f64> = if mu == 0.0 {
            vec![a]
        } else {
            vec![a - phi, a + phi]
        };
        for t in angles {
            let f = [t.cos(), t.sin()];
            w.push([f[0], f[1], cross2(sub2(p, ob.c), f)]);
        }
    }
    w
}

/// World → object frame under pose [dx, dy, dθ] (rotation about c, then translation).
fn to_object(ob: &Object, pose: [f64; 3], x: P) -> P {
    let (s, co) = (-pose[2]).sin_cos();
    let v = sub2(x, [ob.c[0] + pose[0], ob.c[1] + pose[1]]);
    [
        co * v[0] - s * v[1] + ob.c[0],
        s * v[0] + co * v[1] + ob.c[1],
    ]
}
fn turn(pose: [f64; 3], d: P) -> P {
    let (s, co) = (-pose[2]).sin_cos();
    [co * d[0] - s * d[1], s * d[0] + co * d[1]]
}

/// The fingers' Q at a pose (0 when one misses).
fn finger_q(ob: &Object, nominal: &[(usize, f64)], pose: [f64; 3], mu: f64) -> f64 {
    let far = 2.0 * ob.extent;
    let mut cs = Vec::new();
    for &(e, t) in nominal {
        let (a, b, n, _) = ob.segs[e];
        let p = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
        let free = first_entry(ob, p, [-n[0], -n[1]], 1e-12 * far).map_or(f64::INFINITY, |h| h.0);
        let dd = if free > far { far } else { 0.5 * free };
        let o = [p[0] - dd * n[0], p[1] - dd * n[1]];
        match first_entry(ob, to_object(ob, pose, o), turn(pose, n), 0.0) {
            None => return 0.0,
            Some((_, i, x)) => cs.push((x, ob.segs[i].2)),
        }
    }
    brute_q(&wrench_set(ob, &cs, mu))
}

/// The jaws' Q at a pose: extreme crossings of the exterior, facing normals, opening limit.
fn jaw_q(ob: &Object, jaw: (f64, f64), max_opening: f64, pose: [f64; 3], mu: f64) -> f64 {
    let (sa, ca) = jaw.0.sin_cos();
    let (u0, w0) = ([ca, sa], [-sa, ca]);
    let p0 = to_object(ob, pose, [jaw.1 * w0[0], jaw.1 * w0[1]]);
    let u = turn(pose, u0);
    let w = [-u[1], u[0]];
    let off = dot2(p0, w);
    let mut xs: Vec<(f64, P, P)> = Vec::new();
    for &(a, b, n, k) in &ob.segs {
        if k != 0 {
            continue;
        }
        let (ha, hb) = (dot2(a, w) - off, dot2(b, w) - off);
        if (ha <= 0.0) != (hb <= 0.0) || ha == 0.0 || hb == 0.0 {
            if ha == hb {
                continue;
            }
            let t = (ha / (ha - hb)).clamp(0.0, 1.0);
            let x = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
            xs.push((dot2(x, u), x, n));
        }
    }
    if xs.is_empty() {
        return 0.0;
    }
    let lo = xs.iter().map(|x| x.0).fold(f64::INFINITY, f64::min);
    let hi = xs.iter().map(|x| x.0).fold(f64::NEG_INFINITY, f64::max);
    if hi - lo > max_opening {
        return 0.0;
    }
    let tol = 1e-9 * ob.extent;
    let side = |s: f64, sign: f64| -> Vec<(P, P)> {
        xs.iter()
            .filter(|x| (x.0 - s).abs() <= tol && sign * dot2(x.2, u) > 0.0)
            .map(|x| (x.1, x.2))
            .collect()
    };
    let (j1, j2) = (side(lo, 1.0), side(hi, -1.0));
    let mut q = 0.0f64;
    for &a in &j1 {
        for &b in &j2 {
            q = q.max(brute_q(&wrench_set(ob, &[a, b], mu)));
        }
    }
    q
}

fn star(rng: &mut Rng, n: usize) -> Vec<P> {
    (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * (i as f64 + rng.range(0.0, 0.5)) / n as f64;
            let r = rng.range(0.7, 1.4);
            [r * a.cos(), r * a.sin()]
        })
        .collect()
}

/// Poses to try: the box's corners, a 5 × 5 × 5 grid and uniform samples.
fn dense(rng: &mut Rng, half: [f64; 3], n: usize) -> Vec<[f64; 3]> {
    let mut out = Vec::new();
    let g = [-1.0, -0.5, 0.0, 0.5, 1.0];
    for a in g {
        for b in g {
            for c in g {
                out.push([a * half[0], b * half[1], c * half[2]]);
            }
        }
    }
    for _ in 0..n {
        out.push([
            rng.range(-half[0], half[0]),
            rng.range(-half[1], half[1]),
            rng.range(-half[2], half[2]),
        ]);
    }
    out
}

fn limits() -> Limits {
    Limits {
        tolerance: 1e-2,
        max_boxes: 400,
        time_limit: None,
    }
}

fn check_dense(
    rng: &mut Rng,
    w: &PoseWorst,
    half: [f64; 3],
    mu: [f64; 2],
    q_at: &dyn Fn([f64; 3], f64) -> f64,
    what: &str,
) {
    assert!(w.quality_lower <= w.quality_upper, "{what}: {w:?}");
    // quality_upper is the Q of the worst pose found.
    let again = q_at(w.pose, w.mu);
    assert!(
        (again - w.quality_upper).abs() <= 1e-9,
        "{what}: worst pose {:?} has Q {again}, reported {}",
        w.pose,
        w.quality_upper
    );
    for p in dense(rng, half, 150) {
        for m in [mu[0], mu[1], rng.range(mu[0], mu[1])] {
            let q = q_at(p, m);
            assert!(
                q >= w.quality_lower - 1e-9,
                "{what}: pose {p:?} mu {m} has Q {q} below the proved {}",
                w.quality_lower
            );
        }
    }
}

/// Small boxes inside the pose box, each bound against its own dense samples (the bound of a
/// small box is nearly tight, so a wrong enclosure shows); returns how many bounds were
/// within 2 % of the least sample.
fn check_boxes(
    rng: &mut Rng,
    pb: &PoseProblem,
    half: [f64; 3],
    mu: [f64; 2],
    q_at: &dyn Fn([f64; 3], f64) -> f64,
    what: &str,
) -> usize {
    let mut tight = 0;
    for _ in 0..25 {
        let f = rng.range(0.01, 0.3);
        let h = [f * half[0], f * half[1], f * half[2]];
        let c = [
            rng.range(-half[0] + h[0], half[0] - h[0]),
            rng.range(-half[1] + h[1], half[1] - h[1]),
            rng.range(-half[2] + h[2], half[2] - h[2]),
        ];
        let m0 = rng.range(mu[0], mu[1]);
        let m = [m0, m0 + f * (mu[1] - m0)];
        let b = pb.bound(c, h, m).unwrap();
        let mut least = f64::INFINITY;
        for p in dense(rng, h, 20) {
            let p = [c[0] + p[0], c[1] + p[1], c[2] + p[2]];
            for mm in [m[0], m[1]] {
                let q = q_at(p, mm);
                least = least.min(q);
                assert!(
                    q >= b - 1e-9,
                    "{what}: box {c:?} ± {h:?}, mu {m:?}: pose {p:?} has Q {q} below its bound {b}"
                );
            }
        }
        tight += usize::from(b > 0.0 && b >= 0.98 * least);
    }
    tight
}

#[test]
fn dense_poses_never_beat_the_proved_bound_for_fingers() {
    let mut rng = Rng::new(2323);
    let (mut cases, mut positive, mut holes_used, mut tight) = (0, 0, 0, 0);
    for case in 0..90 {
        let ext = star(&mut rng, 5 + case % 5);
        let with_hole = case % 3 == 0;
        let holes = if with_hole {
            let s = 0.25;
            vec![vec![[-s, -s], [-s, s], [s, s], [s, -s]]]
        } else {
            Vec::new()
        };
        let poly = Polygon::with_holes(ext.clone(), holes.clone(), None).unwrap();
        let ob = object(&ext, &holes);
        let frictionless = case % 4 == 1;
        let mu = if frictionless {
            0.0
        } else {
            rng.range(0.2, 0.8)
        };
        let k = if frictionless { 4 } else { 3 };
        // A force-closure nominal grasp, a finger in the hole when there is one.
        let mut found = None;
        for _ in 0..200 {
            let contacts: Vec<(usize, f64)> = (0..k)
                .map(|i| {
                    let e = if with_hole && i == 0 {
                        ext.len() + rng.below(4)
                    } else {
                        rng.below(ext.len())
                    };
                    let t = if case % 2 == 0 && i == 1 {
                        [0.01, 0.99][rng.below(2)]
                    } else {
                        rng.range(0.15, 0.85)
                    };
                    (e, t)
                })
                .collect();
            if finger_q(&ob, &contacts, [0.0; 3], mu) > 1e-3 {
                found = Some(contacts);
                break;
            }
        }
        let Some(contacts) = found else { continue };
        holes_used += usize::from(with_hole);
        let half = [
            rng.range(0.0, 0.05),
            rng.range(0.0, 0.05),
            rng.range(0.0, 0.05),
        ];
        let mu_iv = if !frictionless && case % 2 == 0 {
            Some([mu - 0.1, mu + 0.1])
        } else {
            None
        };
        let g = Grasp {
            contacts: contacts.clone(),
            mu,
            lambda: 1.0,
            convention: Convention::Exact,
        };
        let w = worst_pose(
            &poly,
            &Hand::Fingers,
            &g,
            half,
            mu_iv,
            &limits(),
            20,
            case as u64,
        )
        .unwrap();
        let q_at = |p: [f64; 3], m: f64| finger_q(&ob, &contacts, p, m);
        check_dense(
            &mut rng,
            &w,
            half,
            mu_iv.unwrap_or([mu, mu]),
            &q_at,
            &format!("case {case}"),
        );
        let pb = PoseProblem::new(&poly, &Hand::Fingers, &g).unwrap();
        tight += check_boxes(
            &mut rng,
            &pb,
            half,
            mu_iv.unwrap_or([mu, mu]),
            &q_at,
            &format!("case {case}"),
        );
        cases += 1;
        positive += usize::from(w.quality_lower > 0.0);
    }
    assert!(
        cases >= 60 && positive >= 30 && holes_used >= 15 && tight >= 150,
        "{cases} {positive} {holes_used} {tight}"
    );
}

#[test]
fn dense_poses_never_beat_the_proved_bound_for_jaws() {
    let mut rng = Rng::new(77);
    let (mut cases, mut positive, mut tight) = (0, 0, 0);
    for case in 0..100 {
        let ext = star(&mut rng, 5 + case % 4);
        let poly = Polygon::new(ext.clone(), None).unwrap();
        let ob = object(&ext, &[]);
        let mu = rng.range(0.3, 0.9);
        let angle = rng.range(0.0, std::f64::consts::TAU);
        let offset = rng.range(-0.5, 0.5);
        let max_opening = if case % 5 == 0 { 2.0 } else { 10.0 };
        if jaw_q(&ob, (angle, offset), max_opening, [0.0; 3], mu) <= 1e-3 {
            continue;
        }
        let half = [
            rng.range(0.0, 0.05),
            rng.range(0.0, 0.05),
            rng.range(0.0, 0.05),
        ];
        let hand = Hand::Jaw {
            gripper: ParallelJaw::new(max_opening),
            pose: JawPose { angle, offset },
        };
        let g = Grasp {
            contacts: Vec::new(),
            mu,
            lambda: 1.0,
            convention: Convention::Exact,
        };
        let mu_iv = (case % 2 == 0).then_some([mu - 0.2, mu]);
        let w = worst_pose(&poly, &hand, &g, half, mu_iv, &limits(), 20, case as u64).unwrap();
        let q_at = |p: [f64; 3], m: f64| jaw_q(&ob, (angle, offset), max_opening, p, m);
        check_dense(
            &mut rng,
            &w,
            half,
            mu_iv.unwrap_or([mu, mu]),
            &q_at,
            &format!("jaw case {case}"),
        );
        let pb = PoseProblem::new(&poly, &hand, &g).unwrap();
        tight += check_boxes(
            &mut rng,
            &pb,
            half,
            mu_iv.unwrap_or([mu, mu]),
            &q_at,
            &format!("jaw case {case}"),
        );
        cases += 1;
        positive += usize::from(w.quality_lower > 0.0);
    }
    assert!(
        cases >= 35 && positive >= 20 && tight >= 100,
        "{cases} {positive} {tight}"
    );
}
