//! Object pose uncertainty after Dex-Net's model (issue 23, item 4): the object is displaced
//! relative to fingers that keep their approach lines: the model, and its sampled estimate
//! ([`sample`]); the proved bound is [`crate::robust::pose_worst`].
//!
//! Each finger approaches along its nominal contact's inward normal n: its line is p₀ + s·n,
//! p₀ the nominal contact point, and it starts in free space in front of the contact, at
//! p₀ − D·n with D = 2 × the polygon's extent, or half the free distance in front of the
//! contact when the boundary is nearer (a finger inside a hole, or before a concave pocket's
//! far wall). The object moves rigidly: rotated by dθ about its centre of mass c, then
//! translated by (dx, dy). The finger's contact on the moved object is the first point
//! (s > 0) where its line **enters the material** (crosses an edge whose inward normal points
//! along the line); its contact force is that edge's normal, with the friction cone about it
//! (the finger does not turn with the object), and Q is taken in the object's frame, as Dex-Net
//! does. A finger whose line meets no such edge misses: the grasp fails (Q = 0).
//!
//! The contacts move discontinuously when a line leaves an edge and lands on another, beyond
//! what the arc-length set of [`crate::robust::worst`] covers; [`crate::robust::sweep`]
//! encloses them over a box of poses instead. [`sample`] reports the least Q over the box's
//! centre, its eight corners and uniform samples, an estimate that a denser search can only
//! lower.

use crate::error::{Error, Result};
use crate::geometry::point::{cross, sub, Point};
use crate::geometry::polygon::Polygon;
use crate::robust::grasp::{quality, Contact, Grasp};
use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution as _, Uniform};

fn dot(a: Point, b: Point) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

/// A rigid displacement of the object: `[dx, dy, dθ]` (θ about the centre of mass, radians).
pub type Pose = [f64; 3];

/// The first entry into the material of the line o + s·d (s > `s_min`) on `poly` (object
/// frame): (s, edge, t).
fn first_entry(poly: &Polygon, o: Point, d: Point, s_min: f64) -> Option<(f64, usize, f64)> {
    let mut best: Option<(f64, usize, f64)> = None;
    for i in 0..poly.len() {
        let e = poly.edge(i);
        let inward = [e.alpha.cos(), e.alpha.sin()];
        if dot(inward, d) <= 0.0 {
            continue; // leaving or grazing, not entering
        }
        let ab = sub(e.end, e.start);
        let den = cross(d, ab);
        if den == 0.0 {
            continue;
        }
        let ao = sub(e.start, o);
        let s = cross(ao, ab) / den;
        let u = cross(ao, d) / den;
        if s > s_min && (0.0..=1.0).contains(&u) && best.is_none_or(|b| s < b.0) {
            best = Some((s, i, u));
        }
    }
    best
}

/// The approach lines of contacts `nominal`: (start point, direction), world frame = the
/// nominal object's frame.
pub(crate) fn approach_lines(poly: &Polygon, nominal: &[Contact]) -> Vec<(Point, Point)> {
    let far = 2.0 * poly.extent();
    nominal
        .iter()
        .map(|&(e, t)| {
            let edge = poly.edge(e);
            let n = [edge.alpha.cos(), edge.alpha.sin()];
            let p = edge.point_at(t);
            // Free distance in front: the first entry of the reversed line from p.
            let back = [-n[0], -n[1]];
            // Along −n the material is entered where an edge's inward normal is along −n.
            let free = first_entry(poly, p, back, 1e-12 * far).map_or(f64::INFINITY, |h| h.0);
            let d = if free > far { far } else { 0.5 * free };
            ([p[0] - d * n[0], p[1] - d * n[1]], n)
        })
        .collect()
}

/// The contacts of the fingers of `nominal` on the object displaced by `pose` (module docs),
/// in the object's frame; `None` when a finger misses.
///
/// # Errors
/// A pose component not finite.
///
/// ```
/// use grasp2d::robust::pose::posed_contacts;
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// // No displacement: the fingers land where they were.
/// let c = posed_contacts(&square, &[(3, 0.5), (1, 0.5)], [0.0, 0.0, 0.0])?.unwrap();
/// assert!((c[0].1 - 0.5).abs() < 1e-12 && (c[1].1 - 0.5).abs() < 1e-12);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn posed_contacts(
    poly: &Polygon,
    nominal: &[Contact],
    pose: Pose,
) -> Result<Option<Vec<Contact>>> {
    if !pose.iter().all(|x| x.is_finite()) {
        return Err(Error::invalid(
            "pose",
            format!("must be finite, got {pose:?}"),
        ));
    }
    let lines = approach_lines(poly, nominal);
    Ok(contacts_on_lines(poly, &lines, pose))
}

pub(crate) fn contacts_on_lines(
    poly: &Polygon,
    lines: &[(Point, Point)],
    pose: Pose,
) -> Option<Vec<Contact>> {
    let c = poly.center_of_mass();
    let (s, co) = (-pose[2]).sin_cos();
    let rot = |v: Point| [co * v[0] - s * v[1], s * v[0] + co * v[1]];
    let mut out = Vec::with_capacity(lines.len());
    for &(o, n) in lines {
        // World → object frame: x_obj = R(−dθ)(x − c − d) + c.
        let rel = rot(sub(o, [c[0] + pose[0], c[1] + pose[1]]));
        let o_obj = [rel[0] + c[0], rel[1] + c[1]];
        let n_obj = rot(n);
        let (_, e, t) = first_entry(poly, o_obj, n_obj, 0.0)?;
        out.push((e, t));
    }
    Some(out)
}

/// What [`sample`] found.
#[derive(Debug, Clone, PartialEq)]
pub struct PoseEstimate {
    /// Poses evaluated (the centre, the eight corners, then uniform samples).
    pub samples: usize,
    /// The least Q found (an estimate of the worst case: no proof).
    pub min_quality: f64,
    /// The mean Q over the samples.
    pub mean_quality: f64,
    /// The pose, contacts and μ of the least Q.
    pub worst_pose: Pose,
    /// Its contacts (`None` when a finger missed).
    pub worst_contacts: Option<Vec<Contact>>,
    /// Its μ.
    pub worst_mu: f64,
    /// Samples where some finger missed the object.
    pub misses: usize,
}

/// The least and mean Q of grasp `g` over poses in the box [−dx, dx] × [−dy, dy] × [−dθ, dθ]
/// (`half`), μ uniform in `mu` (or the grasp's), `samples` uniform poses (seeded) after the
/// centre and the corners. Sampled, not certified.
///
/// # Errors
/// A half-width negative or not finite, a bad μ interval, `samples` above 10⁶.
///
/// ```
/// use grasp2d::geometry::contact::Convention;
/// use grasp2d::robust::{grasp::{quality, Grasp}, pose::sample};
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let g = Grasp { contacts: vec![(3, 0.5), (1, 0.5)], mu: 0.5, lambda: 1.0, convention: Convention::Exact };
/// let e = sample(&square, &g, [0.02, 0.02, 0.01], None, 50, 3)?;
/// // The centre pose is among those sampled: the worst is no better than the nominal grasp.
/// assert!(e.min_quality <= quality(&square, &g.contacts, 0.5, 1.0, Convention::Exact)? + 1e-12);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn sample(
    poly: &Polygon,
    g: &Grasp,
    half: Pose,
    mu: Option<[f64; 2]>,
    samples: usize,
    seed: u64,
) -> Result<PoseEstimate> {
    g.validate(poly)?;
    if !half.iter().all(|x| x.is_finite() && *x >= 0.0) {
        return Err(Error::invalid(
            "uncertainty.pose",
            format!("must be [dx, dy, dtheta], each finite and non-negative, got {half:?}"),
        ));
    }
    let [lo, hi] = mu.unwrap_or([g.mu, g.mu]);
    if !(lo >= 0.0 && lo <= hi && hi.is_finite()) {
        return Err(Error::invalid(
            "uncertainty.mu",
            "must be [lo, hi], 0 <= lo <= hi",
        ));
    }
    if samples > 1_000_000 {
        return Err(Error::invalid(
            "uncertainty.pose_samples",
            format!("must be at most 10^6, got {samples}"),
        ));
    }
    let lines = approach_lines(poly, &g.contacts);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let unit = Uniform::new_inclusive(-1.0, 1.0)
        .map_err(|_| Error::invalid("uncertainty.pose", "bad range"))?;
    let mut est = PoseEstimate {
        samples: 0,
        min_quality: f64::INFINITY,
        mean_quality: 0.0,
        worst_pose: [0.0; 3],
        worst_contacts: Some(g.contacts.clone()),
        worst_mu: lo,
        misses: 0,
    };
    let mut sum = 0.0;
    let fixed: Vec<(Pose, f64)> = std::iter::once(([0.0; 3], lo))
        .chain((0..8).map(|k| {
            let sgn = |b: usize| if k >> b & 1 == 1 { 1.0 } else { -1.0 };
            ([sgn(0) * half[0], sgn(1) * half[1], sgn(2) * half[2]], lo)
        }))
        .collect();
    let mut random = (0..samples).map(|_| {
        let p = [
            half[0] * unit.sample(&mut rng),
            half[1] * unit.sample(&mut rng),
            half[2] * unit.sample(&mut rng),
        ];
        let m = lo + (hi - lo) * 0.5 * (1.0 + unit.sample(&mut rng));
        (p, m)
    });
    let mut eval = |pose: Pose, m: f64| -> Result<()> {
        let cs = contacts_on_lines(poly, &lines, pose);
        let q = match &cs {
            Some(c) => quality(poly, c, m, g.lambda, g.convention)?,
            None => {
                est.misses += 1;
                0.0
            }
        };
        est.samples += 1;
        sum += q;
        if q < est.min_quality {
            est.min_quality = q;
            est.worst_pose = pose;
            est.worst_contacts = cs;
            est.worst_mu = m;
        }
        Ok(())
    };
    for (p, m) in fixed {
        eval(p, m)?;
    }
    for (p, m) in random.by_ref() {
        eval(p, m)?;
    }
    est.mean_quality = sum / est.samples as f64;
    Ok(est)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::contact::Convention;

    #[test]
    fn zero_pose_is_the_nominal_grasp_and_translation_slides_contacts() {
        let sq = Polygon::new(vec![[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]], None).unwrap();
        let nominal = vec![(0, 0.3), (1, 0.5), (2, 0.4), (3, 0.6)];
        let c = posed_contacts(&sq, &nominal, [0.0; 3]).unwrap().unwrap();
        for (a, b) in c.iter().zip(&nominal) {
            assert_eq!(a.0, b.0);
            assert!((a.1 - b.1).abs() < 1e-12);
        }
        // Moving the square by +0.1 in x: the bottom finger (fixed line x = 0.6) meets the
        // bottom edge at x − 0.1 = 0.5 in the object frame (t = 0.25); the right finger at
        // y = 0.5 still meets the right edge (t = 0.5).
        let c = posed_contacts(&sq, &nominal, [0.1, 0.0, 0.0])
            .unwrap()
            .unwrap();
        assert_eq!(c[0].0, 0);
        assert!((c[0].1 - 0.25).abs() < 1e-12, "{c:?}");
        assert!((c[1].1 - 0.5).abs() < 1e-12);
        // Far away: every finger misses.
        assert!(posed_contacts(&sq, &nominal, [10.0, 0.0, 0.0])
            .unwrap()
            .is_none());
        let g = Grasp {
            contacts: vec![(0, 0.3), (2, 0.4)],
            mu: 0.5,
            lambda: 1.0,
            convention: Convention::Exact,
        };
        let e = sample(&sq, &g, [0.05, 0.05, 0.05], None, 50, 1).unwrap();
        assert_eq!(e.samples, 59);
        let q0 = quality(&sq, &g.contacts, 0.5, 1.0, Convention::Exact).unwrap();
        assert!(e.min_quality <= q0);
        let w = e.worst_contacts.clone().unwrap();
        assert_eq!(
            quality(&sq, &w, e.worst_mu, 1.0, Convention::Exact).unwrap(),
            e.min_quality
        );
        assert_eq!(sample(&sq, &g, [0.05, 0.05, 0.05], None, 50, 1).unwrap(), e);
    }

    #[test]
    fn a_finger_in_a_hole_starts_inside_it() {
        let plate = Polygon::with_holes(
            vec![[-2.0, -2.0], [2.0, -2.0], [2.0, 2.0], [-2.0, 2.0]],
            vec![vec![[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]],
            None,
        )
        .unwrap();
        // The hole's bottom edge (4): the finger pushes −y, starting halfway across the hole.
        let c = posed_contacts(&plate, &[(4, 0.5)], [0.0, 0.05, 0.0])
            .unwrap()
            .unwrap();
        assert_eq!(c[0].0, 4);
        assert!((c[0].1 - 0.5).abs() < 1e-12);
    }
}
