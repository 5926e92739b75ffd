//! The contact model: a contact with or without friction as primitive wrenches (paper 001,
//! eq. 2–7 and section 3.3, eq. 21–22). Every paper's code builds its contacts here (the
//! regions, the synthesis, the robust worst case, the grippers), and so do the front ends.
//!
//! A contact with Coulomb friction μ can push along any direction of its friction cone, of half
//! angle φ = atan μ about the inward normal θ; every such force is a positive combination of the
//! two *primitive* forces along the cone's edges (eq. 2–3): the right one at θ − φ (eq. 4) and
//! the left one at θ + φ (eq. 5). For force closure a friction contact is therefore two
//! frictionless "contacts" whose torques are tied to one normal torque τ_n, and every torque in
//! this crate is written τ = a·τ_n + b ([`Primitive`]): affine in τ_n, which is the arc
//! coordinate of the contact point along its edge (docs/conventions.md, "Conventions").
//!
//! Two conventions are offered, and every entry point says which one it uses:
//!
//! * [`Convention::Paper`], the wrench-level convention of paper 001's example (eq. 6–7):
//!   τ_r = τ_n + τ_t, τ_l = τ_n − τ_t, with τ_n the torque of the *unit normal* force and τ_t a
//!   constant per edge, sin φ times the signed distance from the centre of mass to the edge's
//!   line. It reproduces the 12-row table and is the default for input given as (θ, τ range,
//!   τ_t).
//! * [`Convention::Exact`]: the torque of a *unit force along the cone edge*. Since
//!   u(θ ∓ φ) = cos φ·u(θ) ∓ sin φ·u(θ + π/2), its torque is τ_{r,l} = cos φ·τ_n ± τ_t with the
//!   same τ_t. The paper's convention thus scales τ_n by 1/cos φ relative to the physical
//!   primitive wrench: about 4.4 % at μ = 0.3 (cos φ = 0.958). It is the default for input given
//!   as a polygon and μ.
//!
//! Both conventions give the same primitive force directions; they differ only in how the τ_n of
//! a region maps to the torques of the two primitive wrenches.

use crate::error::{finite, Error, Result};
use crate::geometry::polygon::{Edge, Point};
use crate::geometry::wrench::Wrench;
use std::f64::consts::FRAC_PI_2;

/// Which torque convention a friction contact uses (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Convention {
    /// τ_{r,l} = τ_n ± τ_t (eq. 6–7, the paper's example).
    Paper,
    /// τ_{r,l} = cos φ·τ_n ± τ_t (unit force along each cone edge).
    Exact,
}

impl Convention {
    /// Parse `"paper"` / `"exact"`; the error names `field`.
    ///
    /// ```
    /// use grasp2d::geometry::contact::Convention;
    /// assert_eq!(Convention::parse("exact", "convention")?, Convention::Exact);
    /// assert!(Convention::parse("physical", "convention").is_err());
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn parse(s: &str, field: &str) -> Result<Self> {
        match s {
            "paper" => Ok(Convention::Paper),
            "exact" => Ok(Convention::Exact),
            other => Err(Error::invalid(
                field,
                format!("unknown convention {other:?}; expected \"paper\" or \"exact\""),
            )),
        }
    }

    /// The name used in documents.
    ///
    /// ```
    /// use grasp2d::geometry::contact::Convention;
    /// assert_eq!(Convention::parse(Convention::Paper.name(), "c"), Ok(Convention::Paper));
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Convention::Paper => "paper",
            Convention::Exact => "exact",
        }
    }
}

/// Which primitive force of a contact.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Side {
    /// A frictionless contact: the force along the normal θ.
    Normal,
    /// The right edge of the friction cone, θ − φ (eq. 4), torque τ_n + τ_t (eq. 6).
    Right,
    /// The left edge, θ + φ (eq. 5), torque τ_n − τ_t (eq. 7).
    Left,
}

impl Side {
    /// `""`, `"r"` or `"l"`, the suffix of the paper's labels ω_{i,r}, ω_{i,l}.
    ///
    /// ```
    /// assert_eq!(grasp2d::geometry::contact::Side::Left.suffix(), "l");
    /// ```
    pub fn suffix(self) -> &'static str {
        match self {
            Side::Normal => "",
            Side::Right => "r",
            Side::Left => "l",
        }
    }
}

/// Contacts whose labels exist as static text ([`Primitive::static_label`]): indices 0–98, the
/// labels `"1"` to `"99l"` (every contact paper 001's region problems accept, asserted there).
pub const STATIC_LABELS: usize = 99;

/// The text of every static label: `LABEL_TEXT[c][s]` holds the digits of c + 1 and the suffix
/// of side s (`""`, `"r"`, `"l"`) and its length, built at compile time.
static LABEL_TEXT: [[([u8; 3], usize); 3]; STATIC_LABELS] = label_text();

const fn label_text() -> [[([u8; 3], usize); 3]; STATIC_LABELS] {
    let suffixes = [0u8, b'r', b'l'];
    let mut table = [[([0u8; 3], 0usize); 3]; STATIC_LABELS];
    let mut c = 0;
    while c < STATIC_LABELS {
        let n = c + 1;
        let mut digits = [0u8; 3];
        let mut len = 0;
        if n >= 10 {
            digits[0] = b'0' + (n / 10) as u8;
            len = 1;
        }
        digits[len] = b'0' + (n % 10) as u8;
        len += 1;
        let mut s = 0;
        while s < 3 {
            let mut text = digits;
            let mut l = len;
            if s > 0 {
                text[l] = suffixes[s];
                l += 1;
            }
            table[c][s] = (text, l);
            s += 1;
        }
        c += 1;
    }
    table
}

/// A primitive wrench whose torque is affine in its contact's normal torque:
/// ω = (cos θ, sin θ, λ(a·τ_n + b)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Primitive {
    /// Index of the contact it belongs to.
    pub contact: usize,
    /// Which primitive force.
    pub side: Side,
    /// Direction of the primitive force.
    pub theta: f64,
    /// a of τ = a·τ_n + b (1 frictionless or [`Convention::Paper`], cos φ for [`Convention::Exact`]).
    pub scale: f64,
    /// b of τ = a·τ_n + b (0 frictionless, ±τ_t with friction).
    pub offset: f64,
}

impl Primitive {
    /// A frictionless contact: direction θ, torque τ_n.
    ///
    /// ```
    /// let p = grasp2d::geometry::contact::Primitive::frictionless(2, 0.5);
    /// assert_eq!((p.torque(0.3), p.label()), (0.3, "3".to_string()));
    /// ```
    pub fn frictionless(contact: usize, theta: f64) -> Self {
        Primitive {
            contact,
            side: Side::Normal,
            theta,
            scale: 1.0,
            offset: 0.0,
        }
    }

    /// The torque for normal torque `tau_n`.
    ///
    /// ```
    /// use grasp2d::geometry::contact::{primitives, Convention};
    /// // Paper 001, eq. 6–7: τ_r = τ_n + τ_t and τ_l = τ_n − τ_t.
    /// let [r, l] = primitives(0, 1.5708, 0.331, 0.3, Convention::Paper)?;
    /// assert_eq!((r.torque(1.0), l.torque(1.0)), (1.331, 1.0 - 0.331));
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn torque(&self, tau_n: f64) -> f64 {
        self.scale * tau_n + self.offset
    }

    /// The wrench for normal torque `tau_n` and metric factor λ.
    ///
    /// ```
    /// use grasp2d::geometry::contact::Primitive;
    /// let w = Primitive::frictionless(0, 0.0).wrench(0.5, 2.0);
    /// assert_eq!(w, [1.0, 0.0, 1.0]);
    /// ```
    pub fn wrench(&self, tau_n: f64, lambda: f64) -> Wrench {
        crate::geometry::wrench::wrench(self.theta, self.torque(tau_n), lambda)
    }

    /// The paper's label: 1-based contact index plus `r`/`l` (e.g. `"2l"`).
    ///
    /// ```
    /// use grasp2d::geometry::contact::{primitives, Convention};
    /// let [r, l] = primitives(1, 0.0, 0.1, 0.3, Convention::Exact)?;
    /// assert_eq!((r.label(), l.label()), ("2r".to_string(), "2l".to_string()));
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn label(&self) -> String {
        format!("{}{}", self.contact + 1, self.side.suffix())
    }

    /// [`Primitive::label`] as static text, without allocating: the same text for every contact
    /// index below [`STATIC_LABELS`], `None` above.
    ///
    /// ```
    /// use grasp2d::geometry::contact::Primitive;
    /// assert_eq!(Primitive::frictionless(11, 0.0).static_label(), Some("12"));
    /// assert_eq!(Primitive::frictionless(500, 0.0).static_label(), None);
    /// ```
    pub fn static_label(&self) -> Option<&'static str> {
        let side = match self.side {
            Side::Normal => 0,
            Side::Right => 1,
            Side::Left => 2,
        };
        let (text, len) = LABEL_TEXT.get(self.contact)?.get(side)?;
        std::str::from_utf8(text.get(..*len)?).ok()
    }
}

/// φ = atan μ, the half angle of the friction cone (eq. 4–5). μ must be finite and ≥ 0.
///
/// ```
/// use grasp2d::geometry::contact::half_angle;
/// assert!((half_angle(1.0)? - std::f64::consts::FRAC_PI_4).abs() < 1e-15);
/// assert!(half_angle(-0.1).is_err());
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn half_angle(mu: f64) -> Result<f64> {
    finite("mu", mu)?;
    if mu < 0.0 {
        return Err(Error::invalid(
            "mu",
            format!("must be non-negative, got {mu}"),
        ));
    }
    Ok(mu.atan())
}

/// The two primitive wrenches (right, left) of a friction contact given at wrench level:
/// normal direction θ, tangential torque τ_t, friction μ > 0 (eq. 4–7).
///
/// ```
/// use grasp2d::geometry::contact::{primitives, Convention};
/// // Paper 001's table: θ = 1.570, μ = 0.3 gives θ_r = 1.279 and θ_l = 1.862.
/// let [r, l] = primitives(0, 1.570, 0.331, 0.3, Convention::Paper)?;
/// assert!((r.theta - 1.279).abs() < 1e-3 && (l.theta - 1.862).abs() < 1e-3);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn primitives(
    contact: usize,
    theta: f64,
    tau_t: f64,
    mu: f64,
    convention: Convention,
) -> Result<[Primitive; 2]> {
    finite("theta", theta)?;
    finite("tau_t", tau_t)?;
    let phi = half_angle(mu)?;
    let scale = match convention {
        Convention::Paper => 1.0,
        Convention::Exact => phi.cos(),
    };
    Ok([
        Primitive {
            contact,
            side: Side::Right,
            theta: theta - phi,
            scale,
            offset: tau_t,
        },
        Primitive {
            contact,
            side: Side::Left,
            theta: theta + phi,
            scale,
            offset: -tau_t,
        },
    ])
}

/// τ_t of an edge: sin φ times the signed distance from the centre of mass to the edge's line,
/// signed so that the right primitive (θ − φ) gets +τ_t (eq. 6). It is
/// −sin φ·((p − c) × u(θ + π/2)) for any point p of the edge, u(θ + π/2) being the tangent.
///
/// ```
/// use grasp2d::geometry::contact::tangential_torque;
/// // An edge whose line passes through the centre of mass: no tangential torque.
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// assert!(tangential_torque(&square.edge(0), [0.5, 0.0], 0.3)?.abs() < 1e-15);
/// assert!(tangential_torque(&square.edge(0), [0.5, 0.5], 0.3)?.abs() > 0.1);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn tangential_torque(edge: &Edge, center: Point, mu: f64) -> Result<f64> {
    let phi = half_angle(mu)?;
    let a = edge.alpha + FRAC_PI_2;
    let (dx, dy) = (edge.start[0] - center[0], edge.start[1] - center[1]);
    Ok(-phi.sin() * (dx * a.sin() - dy * a.cos()))
}

/// The primitive wrenches of a contact on a polygon edge: one frictionless wrench when μ = 0,
/// else (right, left) with τ_t from [`tangential_torque`], in the chosen convention
/// ([`Convention::Exact`] is the physical one).
///
/// ```
/// use grasp2d::geometry::contact::{edge_primitives, Convention};
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let c = square.center_of_mass();
/// assert_eq!(edge_primitives(0, &square.edge(0), c, 0.0, Convention::Exact)?.len(), 1);
/// assert_eq!(edge_primitives(0, &square.edge(0), c, 0.5, Convention::Exact)?.len(), 2);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn edge_primitives(
    contact: usize,
    edge: &Edge,
    center: Point,
    mu: f64,
    convention: Convention,
) -> Result<Vec<Primitive>> {
    half_angle(mu)?;
    if mu == 0.0 {
        return Ok(vec![Primitive::frictionless(contact, edge.alpha)]);
    }
    let tau_t = tangential_torque(edge, center, mu)?;
    Ok(primitives(contact, edge.alpha, tau_t, mu, convention)?.to_vec())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::examples::paper_object;
    use crate::geometry::polygon::torque;

    #[test]
    fn paper_table_tau_t_on_the_rebuilt_object() {
        // docs/conventions.md: τ_t = 0.331, 0.083, 0.278 for edges L78, L67, L23 at μ = 0.3.
        let poly = paper_object();
        // L23's rebuilt normal is 0.04 rad off the table's (docs/conventions.md), hence its wider tolerance.
        for (edge, want, tol) in [(6, 0.331, 2e-3), (5, 0.083, 2e-3), (1, 0.278, 0.015)] {
            let t = tangential_torque(&poly.edge(edge), poly.center_of_mass(), 0.3).unwrap();
            assert!((t - want).abs() < tol, "edge {edge}: {t} vs {want}");
        }
    }

    #[test]
    fn exact_convention_is_the_torque_of_the_cone_edge_force() {
        let poly = paper_object();
        let c = poly.center_of_mass();
        for e in poly.edges() {
            let mu = 0.3;
            let p = edge_primitives(0, &e, c, mu, Convention::Exact).unwrap();
            for &t in &[0.0, 0.4, 1.0] {
                let point = e.point_at(t);
                let tau_n = e.tau_at(t);
                for q in &p {
                    let direct = torque(point, c, q.theta);
                    assert!(
                        (q.torque(tau_n) - direct).abs() < 1e-12,
                        "edge {} {:?}",
                        e.index,
                        q.side
                    );
                }
            }
            // The paper's convention differs from it by (1 − cos φ)·τ_n.
            let paper = edge_primitives(0, &e, c, mu, Convention::Paper).unwrap();
            let tau_n = e.tau_at(0.5);
            let diff = paper[0].torque(tau_n) - p[0].torque(tau_n);
            assert!((diff - (1.0 - 0.3f64.atan().cos()) * tau_n).abs() < 1e-12);
        }
    }

    #[test]
    fn labels_directions_and_errors() {
        let [r, l] = primitives(0, 1.570, 0.331, 0.3, Convention::Paper).unwrap();
        assert_eq!(r.label(), "1r");
        assert_eq!(l.label(), "1l");
        for c in 0..STATIC_LABELS + 1 {
            for p in [Primitive::frictionless(c, 0.0), r, l] {
                let p = Primitive { contact: c, ..p };
                let want = (c < STATIC_LABELS).then(|| p.label());
                assert_eq!(p.static_label().map(str::to_string), want);
            }
        }
        // The table's θ_r = 1.279, θ_l = 1.862.
        assert!((r.theta - 1.279).abs() < 1e-3 && (l.theta - 1.862).abs() < 1e-3);
        assert_eq!(r.torque(1.0), 1.331);
        assert_eq!(l.torque(1.0), 1.0 - 0.331);
        assert!(half_angle(-0.1).is_err());
        assert!(half_angle(f64::NAN).is_err());
        assert!(primitives(0, f64::INFINITY, 0.0, 0.3, Convention::Paper).is_err());
        assert!(Convention::parse("nope", "convention").is_err());
        let e = paper_object().edge(0);
        assert_eq!(
            edge_primitives(3, &e, [0.0, 0.0], 0.0, Convention::Exact)
                .unwrap()
                .len(),
            1
        );
    }
}
