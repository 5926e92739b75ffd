//! Finite pads: a flat jaw pad of width w, centred on the closing line and square to it,
//! touches the object at its extreme points within the pad's span (`check` at a pose only).
//!
//! Jaw 1's pad covers the strip {p : |⟨p, u⊥⟩ − offset| ≤ w/2} and moves along +u; it first
//! meets the object at the least s = ⟨p, u⟩ over the object's part in the strip. A linear
//! function's least value over a polygon cut by a strip is reached at a vertex of the cut: an
//! exterior vertex inside the strip, or a crossing of an exterior edge with one of the strip's
//! two lines (holes lie inside the exterior and never hold it). Every such candidate within
//! 10⁻¹² of the extent of that least s touches the pad:
//!
//! * a **vertex** inside the strip touches the flat pad face: its contact normal is the pad's
//!   normal, ±u (not an edge's);
//! * a **crossing** with a strip line is the pad's corner on an edge: the edge's normal;
//! * **a line contact** — an edge square to u within the strip, flat on the flat pad — gives
//!   two candidates at one s, the ends of the contact segment, and is modelled as those two
//!   point contacts, each with the edge's normal (the usual model of a planar line contact
//!   with friction: its wrench cone is the sum of its end points' cones).
//!
//! Each contact has Coulomb friction μ, two primitive wrenches in the physical convention
//! (forces at θ ∓ φ, torque (p − c) × f), Q of them all. `min_mu` is Nguyen's exact value for
//! one point contact per jaw; with a line contact it is found by bisection on the exact
//! decision (Q > 0 by [`crate::metrics::quality::quality`], as `check` decides) over φ = atan μ ∈ (0, π/2): force closure is
//! monotone in μ (the cones grow), 64 halvings of φ, the upper end reported.

use crate::error::{finite, Result};
use crate::geometry::contact::half_angle;
use crate::geometry::polygon::{torque, Point, Polygon};
use crate::geometry::wrench::{wrench, Wrench};
use crate::gripper::jaw::{JawGrasp, JawPose, ParallelJaw, TOUCH_TOLERANCE};
use crate::gripper::min_mu::{inward_normal, min_mu};
use crate::metrics::quality::quality;
use crate::synthesis::Contact;

/// Where a pad touches: the point, its contact normal's angle, and the exterior edge and t
/// it lies on (a vertex as t = 0 of the edge starting there).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PadContact {
    /// The contact point.
    pub point: Point,
    /// Direction of the contact's inward normal.
    pub normal: f64,
    /// The edge it lies on.
    pub edge: usize,
    /// Its parameter on that edge.
    pub t: f64,
    /// s = ⟨point, u⟩.
    pub s: f64,
}

fn dot(a: Point, b: Point) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

/// Every candidate of the object's part in the strip (module docs), as contacts with their
/// normal for jaw 1 (pad normal +u) — jaw 2's vertex contacts take −u.
fn candidates(poly: &Polygon, pose: &JawPose, half: f64) -> Vec<(PadContact, bool)> {
    let (u, w) = pose.axes();
    let ring = poly.ring(0);
    let n = ring.len();
    let mut out = Vec::new();
    for k in 0..n {
        let (a, b) = (ring[k], ring[(k + 1) % n]);
        let e = poly.edge(k);
        let nrm = inward_normal(&e);
        let alpha = nrm[1].atan2(nrm[0]);
        let ha = dot(a, w) - pose.offset;
        if ha.abs() <= half {
            // A vertex inside the strip (flagged: its normal is the pad's).
            out.push((
                PadContact {
                    point: a,
                    normal: alpha,
                    edge: k,
                    t: 0.0,
                    s: dot(a, u),
                },
                true,
            ));
        }
        let hb = dot(b, w) - pose.offset;
        for line in [-half, half] {
            let (da, db) = (ha - line, hb - line);
            if (da < 0.0) != (db < 0.0) {
                let t = (da / (da - db)).clamp(0.0, 1.0);
                let p = e.point_at(t);
                out.push((
                    PadContact {
                        point: p,
                        normal: alpha,
                        edge: k,
                        t,
                        s: dot(p, u),
                    },
                    false,
                ));
            }
        }
    }
    out
}

/// The contacts of both pads: (jaw 1's, jaw 2's), `None` when the strip misses the object.
///
/// # Errors
/// A non-finite angle, offset or width.
///
/// ```
/// use grasp2d::gripper::{pads::pad_touches, JawPose};
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let pose = JawPose::through([0.0, 0.5], [1.0, 0.5]).unwrap();
/// // Pads 0.2 wide on flat sides: line contacts, their two ends each.
/// let [a, b] = pad_touches(&square, &pose, 0.2)?.unwrap();
/// assert!(!a.is_empty() && !b.is_empty());
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn pad_touches(
    poly: &Polygon,
    pose: &JawPose,
    width: f64,
) -> Result<Option<[Vec<PadContact>; 2]>> {
    finite("jaw.angle", pose.angle)?;
    finite("jaw.offset", pose.offset)?;
    finite("gripper.pad_width", width)?;
    let (u, _) = pose.axes();
    let alpha_u = u[1].atan2(u[0]);
    let all = candidates(poly, pose, 0.5 * width);
    if all.is_empty() {
        return Ok(None);
    }
    let tol = TOUCH_TOLERANCE * poly.extent();
    let lo = all.iter().map(|c| c.0.s).fold(f64::INFINITY, f64::min);
    let hi = all.iter().map(|c| c.0.s).fold(f64::NEG_INFINITY, f64::max);
    let pick = |s: f64, pad_normal: f64| {
        let mut v: Vec<PadContact> = Vec::new();
        for &(c, vertex) in &all {
            if (c.s - s).abs() > tol {
                continue;
            }
            let c = if vertex {
                PadContact {
                    normal: pad_normal,
                    ..c
                }
            } else {
                c
            };
            // One contact per point (a vertex and the crossings through it coincide).
            if !v.iter().any(|q| {
                (q.point[0] - c.point[0]).abs() <= tol && (q.point[1] - c.point[1]).abs() <= tol
            }) {
                v.push(c);
            }
        }
        // A line contact: keep its two ends (the extremes along the pad).
        if v.len() > 2 {
            let (_, w) = pose.axes();
            v.sort_by(|a, b| dot(a.point, w).total_cmp(&dot(b.point, w)));
            let last = v[v.len() - 1];
            v = vec![v[0], last];
        }
        v
    };
    Ok(Some([
        pick(lo, alpha_u),
        pick(hi, alpha_u + std::f64::consts::PI),
    ]))
}

/// The primitive wrenches of contacts (point, normal angle) with friction φ.
fn wrenches_of(contacts: &[PadContact], c: Point, phi: f64, lambda: f64) -> Vec<Wrench> {
    let mut w = Vec::with_capacity(2 * contacts.len());
    for k in contacts {
        for s in [-1.0, 1.0] {
            let a = k.normal + s * phi;
            w.push(wrench(a, torque(k.point, c, a), lambda));
        }
    }
    w
}

/// The jaw grasp of a gripper with finite pads at `pose` (module docs): contacts (2 to 4, jaw
/// 1's first), opening s₂ − s₁, Q, μ*, and the reason when Q is 0. The contacts' normals
/// are returned beside it (a vertex on a pad has the pad's).
///
/// # Errors
/// Invalid fields, naming them.
///
/// ```
/// use grasp2d::gripper::{pads::pad_grasp, JawPose, ParallelJaw};
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let pose = JawPose::through([0.0, 0.5], [1.0, 0.5]).unwrap();
/// let gripper = ParallelJaw { pad_width: 0.2, ..ParallelJaw::new(2.0) };
/// let (g, _) = pad_grasp(&square, &gripper, &pose, 0.3, 1.0)?;
/// assert!(g.quality > 0.0 && (g.opening.unwrap() - 1.0).abs() < 1e-12);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn pad_grasp(
    poly: &Polygon,
    gripper: &ParallelJaw,
    pose: &JawPose,
    mu: f64,
    lambda: f64,
) -> Result<(JawGrasp, Vec<f64>)> {
    gripper.validate()?;
    let phi = half_angle(mu)?;
    crate::geometry::wrench::check_lambda(lambda)?;
    let none = |reason: &str| JawGrasp {
        pose: *pose,
        contacts: Vec::new(),
        opening: None,
        wrenches: Vec::new(),
        quality: 0.0,
        contact_quality: 0.0,
        min_mu: None,
        reason: Some(reason.into()),
    };
    let Some([c1, c2]) = pad_touches(poly, pose, gripper.pad_width)? else {
        return Ok((none("the pads' span misses the object"), Vec::new()));
    };
    let opening = c2[0].s - c1[0].s;
    let all: Vec<PadContact> = c1.iter().chain(c2.iter()).copied().collect();
    let com = poly.center_of_mass();
    let w = wrenches_of(&all, com, phi, lambda);
    let q = if mu > 0.0 { quality(&w)? } else { 0.0 };
    let least = if c1.len() == 1 && c2.len() == 1 {
        let n = |a: f64| [a.cos(), a.sin()];
        min_mu(c1[0].point, n(c1[0].normal), c2[0].point, n(c2[0].normal))?
    } else {
        bisect_least_mu(&all, com)?
    };
    let mut reason = gripper.refuses(opening);
    if reason.is_none() && q == 0.0 {
        reason = Some(match least {
            _ if mu == 0.0 => "frictionless pads are not force closure here".to_string(),
            Some(m) => format!("not force closure at mu {mu}: the contacts need mu > {m}"),
            None => "not force closure for any friction".to_string(),
        });
    }
    let contacts = all
        .iter()
        .map(|k| Contact {
            edge: k.edge,
            t: k.t,
            tau: poly.edge(k.edge).tau_at(k.t),
            point: k.point,
            reachable: crate::geometry::reach::reachable(poly, k.edge, k.t),
        })
        .collect();
    let normals = all.iter().map(|k| k.normal).collect();
    Ok((
        JawGrasp {
            pose: *pose,
            contacts,
            opening: Some(opening),
            wrenches: w,
            quality: if reason.is_some() { 0.0 } else { q },
            contact_quality: q,
            min_mu: least,
            reason,
        },
        normals,
    ))
}

/// The least μ holding `contacts`, by bisection on the exact decision over φ (module docs);
/// `None` when even φ just below π/2 does not.
fn bisect_least_mu(contacts: &[PadContact], com: Point) -> Result<Option<f64>> {
    // Force closure exactly when Q > 0 (the hull's exact decision, as `check` decides).
    let closes =
        |phi: f64| -> Result<bool> { Ok(quality(&wrenches_of(contacts, com, phi, 1.0))? > 0.0) };
    let (mut lo, mut hi) = (0.0, std::f64::consts::FRAC_PI_2 * (1.0 - 1e-12));
    if !closes(hi)? {
        return Ok(None);
    }
    for _ in 0..64 {
        let mid = 0.5 * (lo + hi);
        if closes(mid)? {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok(Some(hi.tan()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bisection_finds_nguyens_value_for_two_contacts() {
        let mut rng = crate::test_rng::Rng::new(2209);
        let mut found = 0;
        for _ in 0..300 {
            let p = [
                [rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)],
                [rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)],
            ];
            let a = (p[1][1] - p[0][1]).atan2(p[1][0] - p[0][0]);
            let na = [
                a + rng.range(-1.4, 1.4),
                a + std::f64::consts::PI + rng.range(-1.4, 1.4),
            ];
            let contacts: Vec<PadContact> = (0..2)
                .map(|k| PadContact {
                    point: p[k],
                    normal: na[k],
                    edge: 0,
                    t: 0.0,
                    s: 0.0,
                })
                .collect();
            let com = [rng.range(-0.5, 0.5), rng.range(-0.5, 0.5)];
            let n = |x: f64| [x.cos(), x.sin()];
            let exact = min_mu(p[0], n(na[0]), p[1], n(na[1])).unwrap();
            let bis = bisect_least_mu(&contacts, com).unwrap();
            match (exact, bis) {
                (Some(e), Some(b)) => {
                    assert!((e - b).abs() <= 1e-9 * e.max(1e-3), "{e} vs {b}");
                    found += 1;
                }
                (None, None) => {}
                // Angles within 1e-12 of π/2 are beyond the bisection's reach.
                (e, b) => panic!("{e:?} vs {b:?}"),
            }
        }
        assert!(found > 80);
    }
}
