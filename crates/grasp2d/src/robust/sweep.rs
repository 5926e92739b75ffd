//! Where a finger (or a jaw) can touch the object when the object's pose ranges over a box
//! (issue 23, `docs/robust.md`, "Pose: the proof"): a conservative enclosure of the contact
//! as a list of [`Piece`]s of edges.
//!
//! Q is taken in the object's frame, so a pose error of the object is the inverse motion of
//! the approach line: over a box of poses the line's origin stays in a disc and its direction
//! in an interval of angles about those of the box's centre pose. For every line of that
//! family and every point X, the line's own offset cross(d, X − o) and coordinate ⟨d, X − o⟩
//! differ from the centre line's by at most ρ(X) = r + hθ·|X − o_c| (r the disc's radius, hθ
//! the angle's half-width: a rotation by a moves a vector v by at most |v|·|a|). An edge piece
//! can hold the contact only where the centre line's offset is within ρ of 0, the coordinate
//! beyond −ρ (a finger's contact is at s > 0) and below S + ρ, S an upper bound on the
//! contact's coordinate for every line of the family: the crossing of an edge that every line
//! of the family crosses transversally inside it (and enters, for a finger). With ρ bounded by
//! its largest value on the edge, each condition is an interval of t. No such edge: a line of
//! the family may miss the object, and the enclosure is refused (`None`).

use crate::error::Result;
use crate::geometry::point::{cross, norm, sub, Point};
use crate::geometry::polygon::Polygon;
use crate::gripper::jaw::JawPose;
use crate::robust::arc::Piece;
use crate::robust::grasp::Contact;
use crate::robust::pose::{approach_lines, Pose};

fn dot(a: Point, b: Point) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

/// A family of lines in the object's frame: origin within `r` of `o`, direction within `h`
/// radians of `d` (unit); a finger's contact is at coordinate s > `s_min` of its line (the
/// finger's start: `o` is best taken near the contact, the finger then starts at s_min < 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Band {
    /// The centre line's origin.
    pub o: Point,
    /// The centre line's unit direction.
    pub d: Point,
    /// Radius of the origins' disc.
    pub r: f64,
    /// Half-width of the directions' angles (radians, ≥ 0).
    pub h: f64,
    /// Where a finger starts along its line (−∞ for a jaw's whole line).
    pub s_min: f64,
}

/// How a contact is taken on the band's lines.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Touch {
    /// A finger: the first entry into the material at s > 0, on any ring (an edge whose
    /// inward normal points along the line).
    Finger,
    /// A jaw: the first crossing of the exterior ring along the whole line, on an edge
    /// facing the jaw (`gripper::jaw`).
    Jaw,
}

/// The band of the line through `o` along `d` (world frame = the nominal object's frame; a
/// finger starting at s_min) when the object's pose [dx, dy, dθ] (rotation dθ about `c`, then
/// translation) ranges over the box `centre` ± `half`.
///
/// ```
/// use grasp2d::robust::sweep::band;
/// let line = ([0.5, -1.0], [0.0, 1.0], -1.0);
/// // No pose error: the band is the line itself.
/// let b = band(line, [0.5, 0.5], [0.0; 3], [0.0; 3], 0.0);
/// assert_eq!((b.o, b.d, b.r, b.h), ([0.5, -1.0], [0.0, 1.0], 0.0, 0.0));
/// // A translation error of ±(0.03, 0.04) widens the origins' disc to 0.05.
/// let b = band(line, [0.5, 0.5], [0.0; 3], [0.03, 0.04, 0.0], 0.0);
/// assert!((b.r - 0.05).abs() < 1e-15 && b.h == 0.0);
/// ```
pub fn band(
    (o, d, s_min): (Point, Point, f64),
    c: Point,
    centre: [f64; 3],
    half: [f64; 3],
    eps: f64,
) -> Band {
    let (s, co) = (-centre[2]).sin_cos();
    let rot = |v: Point| [co * v[0] - s * v[1], s * v[0] + co * v[1]];
    let v = sub(o, [c[0] + centre[0], c[1] + centre[1]]);
    let rel = rot(v);
    Band {
        o: [rel[0] + c[0], rel[1] + c[1]],
        d: rot(d),
        // |R(−θ)(o − c − t) − R(−θc)(o − c − tc)| ≤ |t − tc| + |o − c − tc|·|θ − θc|.
        r: half[0].hypot(half[1]) + norm(v) * half[2] + eps,
        h: half[2],
        s_min,
    }
}

/// |the angle between `a` and `b`| in [0, π].
fn angle_between(a: Point, b: Point) -> f64 {
    cross(a, b).atan2(dot(a, b)).abs()
}

/// The interval of t ∈ [lo, hi] where the affine f(t) = f0 + t(f1 − f0) lies in [a, b].
fn affine_within(f0: f64, f1: f64, a: f64, b: f64, lo: f64, hi: f64) -> Option<(f64, f64)> {
    let df = f1 - f0;
    let (mut l, mut h) = (lo, hi);
    if df == 0.0 {
        return (f0 >= a && f0 <= b).then_some((l, h));
    }
    let (ta, tb) = ((a - f0) / df, (b - f0) / df);
    let (t0, t1) = if ta <= tb { (ta, tb) } else { (tb, ta) };
    l = l.max(t0);
    h = h.min(t1);
    (l <= h).then_some((l, h))
}

/// The pieces of edges that may hold the contact of some line of `band` (module docs), or
/// `None` when a line of the band may miss the object (no edge is crossed by all of them).
///
/// ```
/// use grasp2d::robust::sweep::{enclosure, Band, Touch};
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// // A finger coming up at x = 0.5, its line's origin and start below the square.
/// let b = Band { o: [0.5, -0.5], d: [0.0, 1.0], r: 0.01, h: 0.0, s_min: -0.4 };
/// let pieces = enclosure(&square, &b, Touch::Finger).expect("every line enters the bottom");
/// // Only the bottom edge, around the middle.
/// assert!(pieces.iter().all(|p| p.edge == 0 && p.t0 <= 0.5 && 0.5 <= p.t1));
/// // Lines that may pass beside the square enclose nothing.
/// assert!(enclosure(&square, &Band { o: [1.0, -0.5], ..b }, Touch::Finger).is_none());
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn enclosure(poly: &Polygon, band: &Band, touch: Touch) -> Option<Vec<Piece>> {
    let edges: Vec<usize> = match touch {
        Touch::Finger => (0..poly.len()).collect(),
        Touch::Jaw => poly.ring_edges(0).collect(),
    };
    let rho = |x: Point| band.r + band.h * norm(sub(x, band.o));
    let off = |x: Point| cross(band.d, sub(x, band.o));
    let along = |x: Point| dot(band.d, sub(x, band.o));
    let angle_slack = 1e-9;
    // S: an upper bound on the contact's coordinate along every line of the band.
    let mut s_max = f64::INFINITY;
    for &i in &edges {
        let e = poly.edge(i);
        let inward = [e.alpha.cos(), e.alpha.sin()];
        if touch == Touch::Finger
            && angle_between(inward, band.d) + band.h >= std::f64::consts::FRAC_PI_2 - angle_slack
        {
            continue; // some line may not enter through it
        }
        let (a, b) = (e.start, e.end);
        let (ha, hb) = (off(a), off(b));
        let (ra, rb) = (rho(a), rho(b));
        let crossed = (ha - ra > 0.0 && hb + rb < 0.0) || (ha + ra < 0.0 && hb - rb > 0.0);
        if !crossed {
            continue;
        }
        if touch == Touch::Finger && (along(a) - ra).min(along(b) - rb) <= band.s_min {
            continue; // the crossing may be behind the finger
        }
        s_max = s_max.min((along(a) + ra).max(along(b) + rb));
    }
    if !s_max.is_finite() {
        return None;
    }
    let mut out = Vec::new();
    for &i in &edges {
        let e = poly.edge(i);
        let inward = [e.alpha.cos(), e.alpha.sin()];
        if angle_between(inward, band.d) > std::f64::consts::FRAC_PI_2 + band.h + angle_slack {
            continue; // no line of the band enters (or faces) it
        }
        let (a, b) = (e.start, e.end);
        let rm = rho(a).max(rho(b));
        let Some((t0, t1)) = affine_within(off(a), off(b), -rm, rm, 0.0, 1.0) else {
            continue;
        };
        let lower = if touch == Touch::Finger {
            band.s_min - rm
        } else {
            f64::NEG_INFINITY
        };
        let Some((t0, t1)) = affine_within(along(a), along(b), lower, s_max + rm, t0, t1) else {
            continue;
        };
        out.push(Piece {
            edge: i,
            t0: t0.clamp(0.0, 1.0),
            t1: t1.clamp(0.0, 1.0),
        });
    }
    Some(out)
}

/// The jaw pose, in the object's frame, of the nominal `pose` when the object is displaced by
/// `p` (rotation `p[2]` about `c`, then translation).
///
/// ```
/// use grasp2d::gripper::JawPose;
/// use grasp2d::robust::sweep::moved_jaw;
/// let pose = JawPose { angle: 0.0, offset: 0.3 };
/// // The object moved up by 0.1 under a horizontal closing line: the line is 0.1 lower on it.
/// let m = moved_jaw(&pose, [0.5, 0.5], [0.0, 0.1, 0.0]);
/// assert!(m.angle == 0.0 && (m.offset - 0.2).abs() < 1e-15);
/// ```
pub fn moved_jaw(pose: &JawPose, c: Point, p: Pose) -> JawPose {
    let (_, w) = pose.axes();
    let p0 = [pose.offset * w[0], pose.offset * w[1]];
    let (s, co) = (-p[2]).sin_cos();
    let v = sub(p0, [c[0] + p[0], c[1] + p[1]]);
    let q = [co * v[0] - s * v[1] + c[0], s * v[0] + co * v[1] + c[1]];
    let angle = pose.angle - p[2];
    let moved = JawPose { angle, offset: 0.0 };
    let (_, w2) = moved.axes();
    JawPose {
        angle,
        offset: q[0] * w2[0] + q[1] * w2[1],
    }
}

/// The two jaws as lines (a point near the jaw's nominal contact, direction, −∞): jaw 1 along
/// +u, jaw 2 along −u.
pub(crate) fn jaw_lines(poly: &Polygon, pose: &JawPose) -> Result<Vec<Line>> {
    let (u, w) = pose.axes();
    let c = poly.center_of_mass();
    let foot = {
        let s = c[0] * u[0] + c[1] * u[1];
        [pose.offset * w[0] + s * u[0], pose.offset * w[1] + s * u[1]]
    };
    let (p1, p2) = match crate::gripper::jaw::touches(poly, pose)? {
        Some([a, b]) => (a.point, b.point),
        None => (foot, foot),
    };
    let inf = f64::NEG_INFINITY;
    Ok(vec![(p1, u, inf), (p2, [-u[0], -u[1]], inf)])
}

/// A line: a point on it, its direction, where a finger starts (−∞ for a jaw).
pub(crate) type Line = (Point, Point, f64);

/// The fingers' lines, through their nominal contacts, each finger starting where
/// [`approach_lines`] puts it.
pub(crate) fn finger_lines(poly: &Polygon, contacts: &[Contact]) -> Vec<Line> {
    approach_lines(poly, contacts)
        .into_iter()
        .zip(contacts)
        .map(|((o, d), &(e, t))| {
            let p = poly.edge(e).point_at(t);
            (p, d, -norm(sub(p, o)))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_narrow_band_encloses_one_piece_around_the_nominal_contact() {
        let sq = Polygon::new(vec![[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]], None).unwrap();
        let c = sq.center_of_mass();
        // The finger of edge 0 at x = 0.6 comes up from y = −4.
        let b = band(
            ([0.6, -4.0], [0.0, 1.0], 0.0),
            c,
            [0.0; 3],
            [0.01, 0.01, 0.0],
            0.0,
        );
        let e = enclosure(&sq, &b, Touch::Finger).unwrap();
        assert_eq!(e.len(), 1);
        assert_eq!(e[0].edge, 0);
        let r = 0.01f64.hypot(0.01);
        assert!((e[0].t0 - (0.6 - r) / 2.0).abs() < 1e-12, "{e:?}");
        assert!((e[0].t1 - (0.6 + r) / 2.0).abs() < 1e-12, "{e:?}");
        // Near the corner some line of the band passes left of the square: a miss is possible.
        let b = band(
            ([0.005, -4.0], [0.0, 1.0], 0.0),
            c,
            [0.0; 3],
            [0.01, 0.0, 0.01],
            0.0,
        );
        assert!(enclosure(&sq, &b, Touch::Finger).is_none());
        // The jaw through y = 0.5: the left edge (3) holds jaw 1.
        let b = band(
            ([-4.0, 0.5], [1.0, 0.0], f64::NEG_INFINITY),
            c,
            [0.0; 3],
            [0.0, 0.05, 0.01],
            0.0,
        );
        let e = enclosure(&sq, &b, Touch::Jaw).unwrap();
        assert_eq!(e.iter().map(|p| p.edge).collect::<Vec<_>>(), vec![3]);
    }
}
