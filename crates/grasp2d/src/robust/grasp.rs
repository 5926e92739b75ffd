//! A grasp of a polygon given by its contacts (edge, t), its friction and λ, and its quality:
//! the wrenches exactly as `grasp2d check` builds them ([`crate::geometry::contact::edge_primitives`]
//! at the contact's normal torque, then [`crate::metrics::exact_small::verdict`]), so a Q this
//! module reports is the Q `check` gives the same contacts, bit for bit.

use crate::error::{Error, Result};
use crate::geometry::contact::{edge_primitives, Convention};
use crate::geometry::polygon::Polygon;
use crate::geometry::wrench::Wrench;
use crate::metrics::exact_small::verdict;

/// A contact: edge index and parameter t ∈ [0, 1] along it.
pub type Contact = (usize, f64);

/// The nominal grasp whose robustness is asked.
#[derive(Debug, Clone, PartialEq)]
pub struct Grasp {
    /// The contacts.
    pub contacts: Vec<Contact>,
    /// The nominal Coulomb friction (0: frictionless).
    pub mu: f64,
    /// The metric factor λ of the torques.
    pub lambda: f64,
    /// The friction torque convention (`exact` is the physical one).
    pub convention: Convention,
}

impl Grasp {
    /// Check the contacts against `poly`, μ ≥ 0 and λ > 0, all finite.
    ///
    /// # Errors
    /// [`Error::InvalidInput`] naming `contacts[i].edge`, `contacts[i].t`, `mu` or `lambda`.
    ///
    /// ```
    /// use grasp2d::robust::grasp::Grasp;
    /// use grasp2d::geometry::contact::Convention;
    /// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
    /// let g = Grasp { contacts: vec![(3, 0.5), (9, 0.5)], mu: 0.5, lambda: 1.0, convention: Convention::Exact };
    /// assert!(g.validate(&square).is_err()); // no edge 9
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn validate(&self, poly: &Polygon) -> Result<()> {
        if self.contacts.is_empty() {
            return Err(Error::invalid("contacts", "is empty"));
        }
        for (i, &(e, t)) in self.contacts.iter().enumerate() {
            poly.edge_checked(e as i64, &format!("contacts[{i}].edge"))?;
            poly.edge(e).check_t(t, &format!("contacts[{i}].t"))?;
        }
        crate::geometry::contact::half_angle(self.mu)?;
        if !(self.lambda.is_finite() && self.lambda > 0.0) {
            return Err(Error::invalid(
                "lambda",
                format!("must be positive and finite, got {}", self.lambda),
            ));
        }
        Ok(())
    }
}

/// The primitive wrenches of contacts `contacts` on `poly` with friction μ, as `check` builds
/// them (one per frictionless contact, the friction cone's two edges otherwise).
///
/// # Errors
/// μ negative or not finite.
///
/// ```
/// use grasp2d::geometry::contact::Convention;
/// use grasp2d::robust::grasp::wrenches;
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// // Two friction contacts: two primitive wrenches each.
/// assert_eq!(wrenches(&square, &[(3, 0.5), (1, 0.5)], 0.5, 1.0, Convention::Exact)?.len(), 4);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn wrenches(
    poly: &Polygon,
    contacts: &[Contact],
    mu: f64,
    lambda: f64,
    convention: Convention,
) -> Result<Vec<Wrench>> {
    let c = poly.center_of_mass();
    let mut out = Vec::with_capacity(2 * contacts.len());
    for (i, &(e, t)) in contacts.iter().enumerate() {
        let edge = poly.edge(e);
        let tau_n = edge.tau_at(t);
        for p in edge_primitives(i, &edge, c, mu, convention)? {
            out.push(p.wrench(tau_n, lambda));
        }
    }
    Ok(out)
}

/// The Ferrari–Canny Q of contacts `contacts` with friction μ ([`wrenches`], then the verdict
/// `check` takes).
///
/// # Errors
/// As [`wrenches`] and [`verdict`].
///
/// ```
/// use grasp2d::geometry::contact::Convention;
/// use grasp2d::robust::grasp::{quality, wrenches};
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let c = [(3, 0.5), (1, 0.5)];
/// let w = wrenches(&square, &c, 0.5, 1.0, Convention::Exact)?;
/// let q = quality(&square, &c, 0.5, 1.0, Convention::Exact)?;
/// assert!(q > 0.0 && (q - grasp2d::metrics::quality::quality(&w)?).abs() < 1e-9);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn quality(
    poly: &Polygon,
    contacts: &[Contact],
    mu: f64,
    lambda: f64,
    convention: Convention,
) -> Result<f64> {
    Ok(verdict(&wrenches(poly, contacts, mu, lambda, convention)?)?.quality)
}
