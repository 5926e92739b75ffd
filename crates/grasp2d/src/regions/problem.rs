//! The data of paper 001's region problems (section 3.4): each contact's normal-torque range
//! and the primitive wrenches, validated once; the answer types; and the internal unit the
//! solvers work in.
//!
//! **Scale invariance.** Force closure does not depend on the unit of length: multiplying every
//! torque (every τ_n range and τ_t) by s > 0 multiplies δ and ε by s and leaves the force-closure
//! set, scaled, the same. The LPs, their tolerances and the cofactor check of a box's centre do
//! not share that invariance (microlp's tolerances are absolute, and a unit force next to a
//! torque of 10⁶ makes a wrench nearly parallel to the torque axis). So every solver first divides
//! every torque by an internal unit (`Scaled`), the power of ten nearest to the problem's
//! characteristic length (the largest |τ| of any edge end or τ_t), solves there (every |τ| below
//! 3.2), and multiplies the regions and L back; an end of a region at its edge's end is returned
//! as that end exactly. A power of ten, not the length itself: a change of unit by 10^k (mm, m,
//! km) gives the same internal problem up to rounding, and a problem already of size ~1 (unit 1,
//! like the paper's) is solved exactly as before. Any other factor s gives an internal problem
//! scaled by s/10^k ∈ [0.32, 3.2], whose answer agrees to the solver's tolerances (~10⁻⁹ of the
//! size in L).

use crate::error::{finite, Error, Result};
use crate::geometry::contact::{self, Convention, Primitive};
use crate::regions::box_exact::{Quadbox, MAX_INVOLVED};
use crate::regions::decomposition::{self, Grasp, PerContact};

/// Largest number of contacts accepted by [`RegionProblem::new`] (also at most
/// [`decomposition::MAX_PRIMITIVES`] primitive wrenches).
pub const MAX_CONTACTS: usize = 64;

// Every accepted contact has a static label (`GraspRegions::labels`).
const _: () = assert!(MAX_CONTACTS <= contact::STATIC_LABELS);

/// Largest number of non-redundant grasps [`crate::regions::solve`] enumerates and solves
/// (issue 8, item 4). They are counted before solving
/// ([`decomposition::decompose_at_most`]): their number grows as N⁴ (64 friction contacts
/// can give millions), each costs two small LPs and its answer lists every contact. Near the
/// limit a problem takes 5–7 s on two cores, about 120 MB, and answers with 20–35 MB of
/// JSON (docs/robustness.md, "Largest inputs"); the paper's example has 12 grasps.
pub const MAX_GRASPS: usize = 10_000;

/// A region problem: each contact's normal-torque range (its edge) and the primitive wrenches.
#[derive(Debug, Clone, PartialEq)]
pub struct RegionProblem {
    pub(crate) ranges: Vec<[f64; 2]>,
    pub(crate) primitives: Vec<Primitive>,
}

impl RegionProblem {
    /// Validate and build. `ranges[c] = [τ_min, τ_max]` of contact c (finite, τ_min ≤ τ_max);
    /// every primitive must name a contact in range. Errors name `contacts[c].tau_min` etc.
    ///
    /// ```
    /// use grasp2d::geometry::contact::Primitive;
    /// use grasp2d::regions::RegionProblem;
    /// let p = RegionProblem::new(vec![[-1.0, 1.0]], vec![Primitive::frictionless(0, 0.0)])?;
    /// assert_eq!(p.ranges(), &[[-1.0, 1.0]]);
    /// assert!(RegionProblem::new(vec![], vec![]).is_err());
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn new(ranges: Vec<[f64; 2]>, primitives: Vec<Primitive>) -> Result<Self> {
        if ranges.is_empty() {
            return Err(Error::invalid("contacts", "is empty"));
        }
        if ranges.len() > MAX_CONTACTS {
            return Err(Error::invalid(
                "contacts",
                format!(
                    "has {} contacts, above the limit of {MAX_CONTACTS}",
                    ranges.len()
                ),
            ));
        }
        for (c, r) in ranges.iter().enumerate() {
            finite(format!("contacts[{c}].tau_min"), r[0])?;
            finite(format!("contacts[{c}].tau_max"), r[1])?;
            if r[0] > r[1] {
                return Err(Error::invalid(
                    format!("contacts[{c}].tau_min"),
                    format!(
                        "is {} but tau_max is {} (tau_min must not exceed tau_max)",
                        r[0], r[1]
                    ),
                ));
            }
        }
        decomposition::validate_primitives(&primitives, ranges.len())?;
        Ok(RegionProblem { ranges, primitives })
    }

    /// Frictionless contacts given as (θ, [τ_min, τ_max]).
    ///
    /// ```
    /// use grasp2d::regions::RegionProblem;
    /// let p = RegionProblem::frictionless(&[(0.0, [-1.0, 1.0]), (2.0, [0.0, 1.0])])?;
    /// assert_eq!((p.ranges().len(), p.primitives().len()), (2, 2));
    /// assert!(RegionProblem::frictionless(&[(0.0, [1.0, -1.0])]).is_err());
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn frictionless(contacts: &[(f64, [f64; 2])]) -> Result<Self> {
        let prims = contacts
            .iter()
            .enumerate()
            .map(|(c, &(th, _))| Primitive::frictionless(c, th))
            .collect();
        Self::new(contacts.iter().map(|c| c.1).collect(), prims)
    }

    /// Friction contacts given at wrench level as (θ, [τ_min, τ_max], τ_t) with μ > 0, in the
    /// chosen convention ([`Convention::Paper`] reproduces the paper's table).
    ///
    /// ```
    /// use grasp2d::geometry::contact::Convention;
    /// use grasp2d::regions::RegionProblem;
    /// let p = RegionProblem::with_friction(&[(1.57, [-1.0, 1.0], 0.3)], 0.3, Convention::Paper)?;
    /// assert_eq!(p.primitives().len(), 2); // right and left
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn with_friction(
        contacts: &[(f64, [f64; 2], f64)],
        mu: f64,
        convention: Convention,
    ) -> Result<Self> {
        let mut prims = Vec::with_capacity(2 * contacts.len());
        for (c, &(th, _, tt)) in contacts.iter().enumerate() {
            prims.extend(
                contact::primitives(c, th, tt, mu, convention)
                    .map_err(|e| e.within(format!("contacts[{c}]")))?,
            );
        }
        Self::new(contacts.iter().map(|c| c.1).collect(), prims)
    }

    /// The contacts' normal-torque ranges.
    ///
    /// ```
    /// let p = grasp2d::regions::RegionProblem::frictionless(&[(0.0, [-1.0, 1.0])])?;
    /// assert_eq!(p.ranges(), &[[-1.0, 1.0]]);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn ranges(&self) -> &[[f64; 2]] {
        &self.ranges
    }

    /// The primitive wrenches.
    ///
    /// ```
    /// let p = grasp2d::regions::RegionProblem::frictionless(&[(0.5, [-1.0, 1.0])])?;
    /// assert_eq!(p.primitives()[0].theta, 0.5);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn primitives(&self) -> &[Primitive] {
        &self.primitives
    }

    /// The problem with every contact of positive range kept `margin` from both ends of its
    /// range (a clearance from the edge's vertices, in τ units = length; issue 10). A contact
    /// given a single point (τ_min = τ_max) is kept. An error naming `margin` when a range is
    /// no longer than 2·margin.
    ///
    /// ```
    /// use grasp2d::regions::RegionProblem;
    /// let p = RegionProblem::frictionless(&[(0.0, [-1.0, 1.0])])?.with_margin(0.25)?;
    /// assert_eq!(p.ranges()[0], [-0.75, 0.75]);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn with_margin(mut self, margin: f64) -> Result<Self> {
        crate::error::non_negative("margin", margin)?;
        self.ranges = shrink(&self.ranges, margin)?;
        Ok(self)
    }

    pub(crate) fn length(&self, c: usize) -> f64 {
        self.ranges[c][1] - self.ranges[c][0]
    }

    /// The unit of length of the internal computations (module docs, "Scale invariance"): the
    /// power of ten nearest (in ratio) to the characteristic length, the largest |τ| of any
    /// edge end or primitive offset τ_t; 1 when every one is 0.
    pub(crate) fn unit(&self) -> f64 {
        let m = self
            .ranges
            .iter()
            .flatten()
            .chain(self.primitives.iter().map(|p| &p.offset))
            .fold(0.0_f64, |m, x| m.max(x.abs()));
        if !(m > 0.0 && m.is_finite()) {
            return 1.0;
        }
        // |log10 m| ≤ 324, so the cast is exact; 10^k is exact for |k| ≤ 22.
        let u = 10f64.powi(m.log10().round() as i32);
        if u.is_normal() {
            u
        } else {
            m
        }
    }

    /// The same problem with every torque divided by `unit` (force directions and the factors a
    /// of τ = a·τ_n + b are dimensionless and stay).
    pub(crate) fn in_unit(&self, unit: f64) -> RegionProblem {
        RegionProblem {
            ranges: self
                .ranges
                .iter()
                .map(|r| [r[0] / unit, r[1] / unit])
                .collect(),
            primitives: self
                .primitives
                .iter()
                .map(|p| Primitive {
                    offset: p.offset / unit,
                    ..*p
                })
                .collect(),
        }
    }

    /// Largest |τ| of any edge end, for tolerances (plus 1: only used on problems in the
    /// internal unit, where it lies in [1, 4.2]).
    pub(crate) fn scale(&self) -> f64 {
        1.0 + self
            .ranges
            .iter()
            .flatten()
            .fold(0.0_f64, |m, x| m.max(x.abs()))
    }
}

/// Which convex branch of eq. 23 a box lies in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Branch {
    /// δ ≥ 0 and ε ≤ 0 at every vertex (S_h⁺ ∩ S_i⁻ of eq. 20).
    DeltaPositive,
    /// δ ≤ 0 and ε ≥ 0 at every vertex (S_h⁻ ∩ S_i⁺).
    DeltaNegative,
}

/// The regions of one non-redundant grasp.
#[derive(Debug, Clone, PartialEq)]
pub struct GraspRegions {
    /// The grasp and its δ/ε.
    pub grasp: Grasp,
    /// Labels of its four primitive wrenches (1-based contact index, `r`/`l` with friction), as
    /// [`Grasp::labels`] gives them; static text ([`Primitive::static_label`]), no allocation.
    pub labels: [&'static str; 4],
    /// The contacts it involves, ascending (at most four: always inline).
    pub contacts: PerContact<usize>,
    /// L: the shortest region over the involved contacts of positive edge length.
    pub min_length: f64,
    /// One region [τ⁻, τ⁺] per contact (whole edge for contacts not involved); inline for up to
    /// [`decomposition::INLINE_CONTACTS`] contacts.
    pub regions: PerContact<[f64; 2]>,
    /// The branch of eq. 23 the box lies in.
    pub branch: Branch,
}

/// All regions of a problem: every non-redundant grasp with a force-closure box, best first.
#[derive(Debug, Clone, PartialEq)]
pub struct Regions {
    /// The grasp with the largest L (`None` if no grasp admits force closure).
    pub best: Option<GraspRegions>,
    /// Every grasp that admits force closure, by L descending (ties keep decomposition order).
    pub grasps: Vec<GraspRegions>,
    /// Why `best` is `None`.
    pub reason: Option<String>,
    /// Non-redundant grasps left out because the LP solver failed on them (with and without
    /// presolve): an answer, never an error. 0 on every problem of the tests.
    pub unsolved: usize,
}

/// `ranges` with each positive range shrunk by `margin` at both ends ([`RegionProblem::with_margin`]).
///
/// ```
/// use grasp2d::regions::problem::shrink;
/// assert_eq!(shrink(&[[0.0, 1.0]], 0.25)?, vec![[0.25, 0.75]]);
/// assert!(shrink(&[[0.0, 1.0]], 0.75).is_err()); // no room left
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn shrink(ranges: &[[f64; 2]], margin: f64) -> Result<Vec<[f64; 2]>> {
    ranges
        .iter()
        .enumerate()
        .map(|(c, &[lo, hi])| {
            if hi == lo || margin == 0.0 {
                Ok([lo, hi])
            } else if hi - lo <= 2.0 * margin {
                Err(Error::invalid(
                    "margin",
                    format!(
                        "{margin} leaves no room on contact {} (its range is {} long)",
                        c + 1,
                        hi - lo
                    ),
                ))
            } else {
                Ok([lo + margin, hi - margin])
            }
        })
        .collect()
}

/// A problem in its internal unit: the original, the unit, the problem in that unit.
pub(crate) struct Scaled<'a> {
    pub(crate) original: &'a RegionProblem,
    pub(crate) unit: f64,
    pub(crate) problem: RegionProblem,
}

impl<'a> Scaled<'a> {
    pub(crate) fn new(original: &'a RegionProblem) -> Self {
        let unit = original.unit();
        Scaled {
            original,
            unit,
            problem: original.in_unit(unit),
        }
    }

    /// A grasp of the original problem with its δ, ε in the internal unit: they are linear in
    /// the primitive torques, so only the constants (from τ_t) change.
    pub(crate) fn grasp(&self, g: &Grasp) -> Grasp {
        let mut g = g.clone();
        g.delta.constant /= self.unit;
        g.epsilon.constant /= self.unit;
        g
    }

    /// An interval of contact c back in the original unit: an end at the edge's end is that end
    /// exactly, any other is multiplied by the unit and kept within the edge.
    pub(crate) fn interval(&self, c: usize, r: [f64; 2]) -> [f64; 2] {
        let (Some(&edge), Some(&scaled)) =
            (self.original.ranges.get(c), self.problem.ranges.get(c))
        else {
            return r;
        };
        let back = |v: f64| {
            if v == scaled[0] {
                edge[0]
            } else if v == scaled[1] {
                edge[1]
            } else {
                (v * self.unit).clamp(edge[0], edge[1])
            }
        };
        let (a, b) = (back(r[0]), back(r[1]));
        [a.min(b), a.max(b)]
    }

    /// The boxes of the involved `contacts` and L back in the original unit.
    pub(crate) fn boxes(
        &self,
        contacts: &[usize],
        l: f64,
        boxes: Vec<[f64; 2]>,
    ) -> (f64, Vec<[f64; 2]>) {
        let boxes = boxes
            .into_iter()
            .zip(contacts)
            .map(|(b, &c)| self.interval(c, b))
            .collect();
        (l * self.unit, boxes)
    }

    /// A box over the involved `contacts` (internal unit) back in the original unit, and its L:
    /// the shortest mapped region of positive edge length (0 if none), so that L is exactly
    /// one of the answer's regions.
    pub(crate) fn mapped(&self, contacts: &[usize], boxes: &Quadbox) -> (Quadbox, f64) {
        let mut out = [[0.0; 2]; MAX_INVOLVED];
        let mut min_length = f64::INFINITY;
        for ((slot, &c), &b) in out.iter_mut().zip(contacts).zip(boxes) {
            *slot = self.interval(c, b);
            if self.original.length(c) > 0.0 {
                min_length = min_length.min(slot[1] - slot[0]);
            }
        }
        (
            out,
            if min_length.is_finite() {
                min_length
            } else {
                0.0
            },
        )
    }

    /// One grasp's answer from its box over the involved `contacts` (internal unit): every
    /// other contact gets its whole edge ([`Scaled::mapped`]).
    pub(crate) fn grasp_regions(
        &self,
        grasp: Grasp,
        labels: [&'static str; 4],
        contacts: &[usize],
        boxes: &Quadbox,
        branch: Branch,
    ) -> GraspRegions {
        let (mapped, min_length) = self.mapped(contacts, boxes);
        self.answer(grasp, labels, contacts, &mapped, min_length, branch)
    }

    /// [`Scaled::grasp_regions`] from a box already mapped back and its L.
    pub(crate) fn answer(
        &self,
        grasp: Grasp,
        labels: [&'static str; 4],
        contacts: &[usize],
        mapped: &Quadbox,
        min_length: f64,
        branch: Branch,
    ) -> GraspRegions {
        let mut regions = PerContact::from_slice(&self.original.ranges);
        for (&c, &b) in contacts.iter().zip(mapped) {
            if let Some(slot) = regions.get_mut(c) {
                *slot = b;
            }
        }
        GraspRegions {
            grasp,
            labels,
            contacts: PerContact::from_slice(contacts),
            min_length,
            regions,
            branch,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn validation() {
        assert!(RegionProblem::frictionless(&[]).is_err());
        let e = RegionProblem::frictionless(&[(0.0, [1.0, 0.0])]).unwrap_err();
        assert!(e.to_string().starts_with("contacts[0].tau_min"));
        let e =
            RegionProblem::frictionless(&[(0.0, [0.0, 1.0]), (1.0, [f64::NAN, 1.0])]).unwrap_err();
        assert!(e.to_string().starts_with("contacts[1].tau_min"));
        let many: Vec<(f64, [f64; 2])> = (0..65).map(|i| (i as f64, [0.0, 1.0])).collect();
        assert!(RegionProblem::frictionless(&many).is_err());
        assert!(
            RegionProblem::with_friction(&[(0.0, [0.0, 1.0], 0.1)], -1.0, Convention::Paper)
                .is_err()
        );
    }
}
