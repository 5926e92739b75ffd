//! A parallel-jaw gripper and where its jaws touch the object.
//!
//! **The pose.** A jaw pose is `(angle, offset)`: the jaws close along u = (cos angle,
//! sin angle), on the **closing line** {p : ⟨p, u⊥⟩ = offset}, u⊥ = (−sin angle, cos angle),
//! in the polygon's coordinates. Points of the line are p(s) = offset·u⊥ + s·u. Jaw 1 comes
//! from s = −∞ moving along +u, jaw 2 from s = +∞ along −u; (angle + π, −offset) is the same
//! line with the jaws swapped.
//!
//! **The contacts.** With point pads (`pad_width` 0) each jaw touches the object where it
//! first meets it: at the extreme crossings s₁ = min s, s₂ = max s of the closing line with
//! the boundary. Every ring counts, but a hole lies inside the exterior, so the extreme
//! crossings are always on the exterior: a hole does not stop the jaws. The opening is
//! s₂ − s₁ = |p₂ − p₁|. At a crossing through a vertex the contact normal is not unique (any
//! direction of the vertex's normal cone); grasp2d takes either adjacent edge's normal, as
//! the finger synthesis does (a contact at t = 0 or 1), and keeps the pair with the larger
//! Q (then the smaller μ*). Each contact has Coulomb friction μ, its two primitive wrenches in
//! the physical convention ([`crate::geometry::contact::Convention::Exact`]), and the grasp's
//! Q is the hull's Q of the four ([`crate::metrics::quality::quality`]).
//!
//! A line missing the object, or an object wider than `max_opening` (narrower than
//! `min_opening`) along it, is an answer with quality 0 and the reason, never an error.

use crate::error::{finite, Error, Result};
use crate::geometry::contact::{edge_primitives, half_angle, Convention};
use crate::geometry::point::{cross, sub};
use crate::geometry::polygon::{Edge, Point, Polygon};
use crate::geometry::wrench::{check_lambda, Wrench};
use crate::gripper::min_mu::{inward_normal, min_mu_on_edges};
use crate::gripper::obstacles::Obstacles;
use crate::metrics::quality::quality;
use crate::synthesis::Contact;

/// Crossings within this fraction of the polygon's extent of the extreme one touch the jaw
/// too (a vertex crossed by the line belongs to both its edges).
pub const TOUCH_TOLERANCE: f64 = 1e-12;

/// A parallel-jaw gripper with point pads.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParallelJaw {
    /// The widest opening (length units); `f64::INFINITY`: no limit.
    pub max_opening: f64,
    /// The narrowest opening (0 by default).
    pub min_opening: f64,
    /// The pads' width across the closing line: 0 (the default) for point pads; a finite
    /// pad is evaluated by `check` at a pose ([`crate::gripper::pads`]).
    pub pad_width: f64,
}

impl ParallelJaw {
    /// A gripper opening up to `max_opening`.
    ///
    /// ```
    /// let g = grasp2d::gripper::ParallelJaw::new(0.08);
    /// assert!(g.validate().is_ok() && g.refuses(0.05).is_none() && g.refuses(0.1).is_some());
    /// ```
    pub fn new(max_opening: f64) -> Self {
        ParallelJaw {
            max_opening,
            min_opening: 0.0,
            pad_width: 0.0,
        }
    }

    /// Check the fields; errors name `gripper.max_opening` or `gripper.min_opening`.
    ///
    /// ```
    /// use grasp2d::gripper::ParallelJaw;
    /// assert!(ParallelJaw::new(-1.0).validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<()> {
        if self.max_opening.is_nan() || self.max_opening <= 0.0 {
            return Err(Error::invalid(
                "gripper.max_opening",
                format!("must be positive, got {}", self.max_opening),
            ));
        }
        finite("gripper.min_opening", self.min_opening)?;
        crate::error::non_negative("gripper.pad_width", self.pad_width)?;
        if self.min_opening < 0.0 || self.min_opening > self.max_opening {
            return Err(Error::invalid(
                "gripper.min_opening",
                format!(
                    "must lie in [0, max_opening = {}], got {}",
                    self.max_opening, self.min_opening
                ),
            ));
        }
        Ok(())
    }

    /// Why an opening is outside the gripper's range, if it is.
    ///
    /// ```
    /// use grasp2d::gripper::ParallelJaw;
    /// assert!(ParallelJaw::new(1.0).refuses(1.5).unwrap().contains("max_opening"));
    /// ```
    pub fn refuses(&self, opening: f64) -> Option<String> {
        if opening > self.max_opening {
            Some(format!(
                "the object is {opening} wide along the closing line, wider than max_opening {}",
                self.max_opening
            ))
        } else if opening < self.min_opening {
            Some(format!(
                "the object is {opening} wide along the closing line, narrower than min_opening {}",
                self.min_opening
            ))
        } else {
            None
        }
    }
}

/// A jaw pose: the closing direction's angle and the closing line's offset (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JawPose {
    /// Angle of the closing direction u (radians).
    pub angle: f64,
    /// ⟨p, u⊥⟩ of every point p of the closing line.
    pub offset: f64,
}

impl JawPose {
    /// u and u⊥.
    ///
    /// ```
    /// use grasp2d::gripper::JawPose;
    /// let (u, v) = JawPose::through([0.0, 0.0], [0.0, 2.0]).unwrap().axes();
    /// assert!((u[0] * v[0] + u[1] * v[1]).abs() < 1e-15); // u and u⊥
    /// ```
    pub fn axes(&self) -> (Point, Point) {
        let (s, c) = self.angle.sin_cos();
        ([c, s], [-s, c])
    }

    /// The pose whose closing line runs from `p1` (jaw 1) to `p2` (jaw 2); `None` when they
    /// coincide.
    ///
    /// ```
    /// use grasp2d::gripper::JawPose;
    /// let pose = JawPose::through([0.0, 0.5], [1.0, 0.5]).unwrap();
    /// assert!(pose.angle.abs() < 1e-15);
    /// assert!(JawPose::through([1.0, 1.0], [1.0, 1.0]).is_none());
    /// ```
    pub fn through(p1: Point, p2: Point) -> Option<Self> {
        let d = sub(p2, p1);
        if d == [0.0, 0.0] {
            return None;
        }
        let angle = d[1].atan2(d[0]);
        let pose = JawPose { angle, offset: 0.0 };
        let (_, w) = pose.axes();
        Some(JawPose {
            angle,
            offset: 0.5 * (dot(p1, w) + dot(p2, w)),
        })
    }
}

fn dot(a: Point, b: Point) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

/// Where one jaw touches: the line coordinate s and the (edge, t) it may be on.
#[derive(Debug, Clone, PartialEq)]
pub struct Touch {
    /// s of the contact along the closing line.
    pub s: f64,
    /// The point.
    pub point: Point,
    /// Every exterior edge through it, with the contact's parameter t.
    pub edges: Vec<(usize, f64)>,
}

/// The extreme crossings of the closing line with the boundary (jaw 1 at min s, jaw 2 at
/// max s), or `None` when the line misses the object.
///
/// # Errors
/// A non-finite angle or offset names `jaw.angle` / `jaw.offset`.
///
/// ```
/// use grasp2d::gripper::{jaw::touches, JawPose};
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let pose = JawPose::through([0.0, 0.3], [1.0, 0.3]).unwrap();
/// let [a, b] = touches(&square, &pose)?.unwrap();
/// assert!((b.s - a.s - 1.0).abs() < 1e-12); // the opening: the square's width
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn touches(poly: &Polygon, pose: &JawPose) -> Result<Option<[Touch; 2]>> {
    finite("jaw.angle", pose.angle)?;
    finite("jaw.offset", pose.offset)?;
    let (u, w) = pose.axes();
    // (s, edge, t) of every crossing of an exterior edge, both ends of one along the line.
    let mut crossings: Vec<(f64, usize, f64)> = Vec::new();
    for i in poly.ring_edges(0) {
        let (a, b) = poly.segment(i);
        let (ha, hb) = (dot(a, w) - pose.offset, dot(b, w) - pose.offset);
        let (sa, sb) = (dot(a, u), dot(b, u));
        if ha == 0.0 && hb == 0.0 {
            crossings.push((sa, i, 0.0));
            crossings.push((sb, i, 1.0));
        } else if ha == 0.0 {
            crossings.push((sa, i, 0.0));
        } else if hb == 0.0 {
            crossings.push((sb, i, 1.0));
        } else if (ha < 0.0) != (hb < 0.0) {
            let t = (ha / (ha - hb)).clamp(0.0, 1.0);
            crossings.push((sa + t * (sb - sa), i, t));
        }
    }
    if crossings.is_empty() {
        return Ok(None);
    }
    let tol = TOUCH_TOLERANCE * poly.extent();
    let lo = crossings.iter().map(|c| c.0).fold(f64::INFINITY, f64::min);
    let hi = crossings
        .iter()
        .map(|c| c.0)
        .fold(f64::NEG_INFINITY, f64::max);
    let touch = |s: f64| {
        let edges: Vec<(usize, f64)> = crossings
            .iter()
            .filter(|c| (c.0 - s).abs() <= tol)
            .map(|c| (c.1, c.2))
            .collect();
        Touch {
            s,
            point: [pose.offset * w[0] + s * u[0], pose.offset * w[1] + s * u[1]],
            edges,
        }
    };
    Ok(Some([touch(lo), touch(hi)]))
}

/// The Q and the four primitive wrenches (right, left of contact 1, then of contact 2) of
/// two friction contacts (t₁ on e₁, t₂ on e₂), physical convention; Q = 0 when μ = 0.
///
/// ```
/// use grasp2d::gripper::jaw::pair_quality;
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let (e3, e1) = (square.edge(3), square.edge(1));
/// let (q, w) = pair_quality(&square, (&e3, 0.5), (&e1, 0.5), 0.5, 1.0)?;
/// assert!(q > 0.0 && w.len() == 4);
/// assert_eq!(pair_quality(&square, (&e3, 0.5), (&e1, 0.5), 0.0, 1.0)?.0, 0.0);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn pair_quality(
    poly: &Polygon,
    (e1, t1): (&Edge, f64),
    (e2, t2): (&Edge, f64),
    mu: f64,
    lambda: f64,
) -> Result<(f64, Vec<Wrench>)> {
    let c = poly.center_of_mass();
    let mut w = Vec::with_capacity(4);
    for (i, (e, t)) in [(e1, t1), (e2, t2)].into_iter().enumerate() {
        for p in edge_primitives(i, e, c, mu, Convention::Exact)? {
            w.push(p.wrench(e.tau_at(t), lambda));
        }
    }
    let q = if w.len() == 4 { quality(&w)? } else { 0.0 };
    Ok((q, w))
}

/// One pair of contacts a jaw pose may make: (Q, μ* or ∞, edge 1, t 1, edge 2, t 2, wrenches,
/// μ*).
type Candidate = (f64, f64, usize, f64, usize, f64, Vec<Wrench>, Option<f64>);

/// A jaw grasp: the pose, the two contacts, the opening and the grasp's quality.
#[derive(Debug, Clone, PartialEq)]
pub struct JawGrasp {
    /// The pose.
    pub pose: JawPose,
    /// Jaw 1's contact then jaw 2's (empty when the line misses the object).
    pub contacts: Vec<Contact>,
    /// s₂ − s₁, the distance between the jaws (`None` when the line misses).
    pub opening: Option<f64>,
    /// The four primitive wrenches (f_x, f_y, λτ) at the contacts.
    pub wrenches: Vec<Wrench>,
    /// Q of the contacts, 0 when the gripper cannot take this pose (`reason`).
    pub quality: f64,
    /// The contacts' own Q, whatever the gripper's range.
    pub contact_quality: f64,
    /// The exact least friction of the two contacts ([`crate::gripper::min_mu()`]): the
    /// grasp is force closure for every μ above it and not at it; `None`: no μ.
    pub min_mu: Option<f64>,
    /// Why `quality` is 0, when it is.
    pub reason: Option<String>,
}

/// The jaw grasp of `gripper` at `pose` on `poly`, friction `mu`, metric factor `lambda`.
///
/// ```
/// use grasp2d::gripper::{jaw_grasp, JawPose, ParallelJaw};
/// use grasp2d::Polygon;
/// let square = Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// // Close along x through y = 0.5: the contacts (0, 0.5) and (1, 0.5), opening 1.
/// let g = jaw_grasp(&square, &ParallelJaw::new(2.0), &JawPose { angle: 0.0, offset: 0.5 }, 0.5, 1.0)?;
/// assert_eq!(g.opening, Some(1.0));
/// assert_eq!(g.min_mu, Some(0.0));
/// assert!(g.quality > 0.0);
/// # Ok::<(), grasp2d::Error>(())
/// ```
///
/// # Errors
/// Invalid gripper fields, μ, λ or pose, naming them.
///
/// ```
/// use grasp2d::gripper::{jaw_grasp, JawPose, ParallelJaw};
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let pose = JawPose::through([0.0, 0.3], [1.0, 0.3]).unwrap();
/// let g = jaw_grasp(&square, &ParallelJaw::new(2.0), &pose, 0.5, 1.0)?;
/// assert!(g.quality > 0.0 && (g.opening.unwrap() - 1.0).abs() < 1e-12);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn jaw_grasp(
    poly: &Polygon,
    gripper: &ParallelJaw,
    pose: &JawPose,
    mu: f64,
    lambda: f64,
) -> Result<JawGrasp> {
    jaw_grasp_among(poly, gripper, pose, mu, lambda, &Obstacles::none())
}

/// [`jaw_grasp`] among `obstacles`: a jaw whose approach meets one
/// ([`Obstacles::ray_meets`]) gives quality 0 and the reason.
///
/// # Errors
/// As [`jaw_grasp`].
///
/// ```
/// use grasp2d::gripper::{jaw_grasp, jaw_grasp_among, JawPose, Obstacles, ParallelJaw};
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let pose = JawPose::through([0.0, 0.3], [1.0, 0.3]).unwrap();
/// let g = ParallelJaw::new(2.0);
/// let free = jaw_grasp_among(&square, &g, &pose, 0.5, 1.0, &Obstacles::none())?;
/// assert_eq!(free, jaw_grasp(&square, &g, &pose, 0.5, 1.0)?);
/// // A wall in the way of the right jaw's approach: no grasp.
/// let wall = Obstacles::new(vec![vec![[1.5, -1.0], [1.5, 2.0]]])?;
/// assert_eq!(jaw_grasp_among(&square, &g, &pose, 0.5, 1.0, &wall)?.quality, 0.0);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn jaw_grasp_among(
    poly: &Polygon,
    gripper: &ParallelJaw,
    pose: &JawPose,
    mu: f64,
    lambda: f64,
    obstacles: &Obstacles,
) -> Result<JawGrasp> {
    gripper.validate()?;
    if gripper.pad_width != 0.0 {
        return Err(Error::invalid(
            "gripper.pad_width",
            "finite pads are evaluated by crate::gripper::pads::pad_grasp",
        ));
    }
    half_angle(mu)?;
    check_lambda(lambda)?;
    let Some([t1, t2]) = touches(poly, pose)? else {
        return Ok(JawGrasp {
            pose: *pose,
            contacts: Vec::new(),
            opening: None,
            wrenches: Vec::new(),
            quality: 0.0,
            contact_quality: 0.0,
            min_mu: None,
            reason: Some("the closing line misses the object".into()),
        });
    };
    let opening = t2.s - t1.s;
    // Jaws squeeze: a contact's normal must face its jaw (⟨n₁, u⟩ > 0, ⟨n₂, u⟩ < 0). Inside an
    // edge that holds at an extreme crossing; at a reflex vertex one adjacent edge may not.
    let (u, _) = pose.axes();
    let facing = |edges: &[(usize, f64)], sign: f64| {
        let ok: Vec<(usize, f64)> = edges
            .iter()
            .copied()
            .filter(|&(e, _)| sign * dot(inward_normal(&poly.edge(e)), u) > 0.0)
            .collect();
        if ok.is_empty() {
            (edges.to_vec(), false)
        } else {
            (ok, true)
        }
    };
    let (e1s, f1) = facing(&t1.edges, 1.0);
    let (e2s, f2) = facing(&t2.edges, -1.0);
    // The best pair of normals at vertices: larger Q, then smaller μ*.
    let mut best: Option<Candidate> = None;
    for &(i, ti) in &e1s {
        for &(j, tj) in &e2s {
            let (ei, ej) = (poly.edge(i), poly.edge(j));
            let (q, w) = pair_quality(poly, (&ei, ti), (&ej, tj), mu, lambda)?;
            let q = if f1 && f2 { q } else { 0.0 };
            let m = if opening > 0.0 {
                min_mu_on_edges(&ei, ti, &ej, tj)?
            } else {
                None
            };
            let key = m.unwrap_or(f64::INFINITY);
            let better = match &best {
                None => true,
                Some(b) => q > b.0 || (q == b.0 && key < b.1),
            };
            if better {
                best = Some((q, key, i, ti, j, tj, w, m));
            }
        }
    }
    let Some((q, _, i, ti, j, tj, wrenches, m)) = best else {
        return Err(Error::Solver("a jaw touched no edge".into()));
    };
    let contact = |e: usize, t: f64| {
        let edge = poly.edge(e);
        Contact {
            edge: e,
            t,
            tau: edge.tau_at(t),
            point: edge.point_at(t),
            reachable: crate::geometry::reach::reachable(poly, e, t),
        }
    };
    let mut reason = gripper.refuses(opening);
    if reason.is_none() && !obstacles.is_empty() {
        let scale = poly.extent();
        for (k, p, d) in [(1, t1.point, [-u[0], -u[1]]), (2, t2.point, u)] {
            if let Some(o) = obstacles.ray_meets(p, d, scale) {
                reason = Some(format!("jaw {k}'s approach meets obstacle {o}"));
                break;
            }
        }
    }
    if reason.is_none() && !(f1 && f2) {
        reason = Some("a contact normal does not face its jaw (the line grazes the object)".into());
    }
    if reason.is_none() && q == 0.0 {
        reason = Some(match m {
            _ if mu == 0.0 => "two frictionless contacts are never force closure".to_string(),
            Some(m) => format!("not force closure at mu {mu}: the contacts need mu > {m}"),
            None => "not force closure for any friction: a contact normal does not face the other contact".to_string(),
        });
    }
    Ok(JawGrasp {
        pose: *pose,
        contacts: vec![contact(i, ti), contact(j, tj)],
        opening: Some(opening),
        wrenches,
        quality: if reason.is_some() { 0.0 } else { q },
        contact_quality: q,
        min_mu: m,
        reason,
    })
}

/// Does the ray p + s·d (s > 0) cross the segment [a, b] transversally, at a clear distance
/// from p and from the segment's ends? Rounding errs towards "no".
pub(crate) fn ray_crosses(p: Point, d: Point, a: Point, b: Point, scale: f64) -> bool {
    let e = sub(b, a);
    let denom = cross(d, e);
    let nd = d[0].hypot(d[1]);
    let ne = e[0].hypot(e[1]);
    if denom.abs() <= 1e-9 * nd * ne {
        return false;
    }
    let ap = sub(a, p);
    let s = cross(ap, e) / denom;
    let lam = cross(ap, d) / denom;
    s * nd > 1e-9 * scale && lam > 1e-9 && lam < 1.0 - 1e-9
}
