//! The verdict on a grasp given by its contact wrenches: force closure, the Ferrari–Canny
//! quality Q (paper 000, eq. 1–2) and whether the decision is fragile.
//!
//! Force closure is decided exactly by [`crate::metrics::exact::decide`] (the origin strictly
//! inside the convex hull of the wrenches, exact predicates, no tolerance, no LP; for 4 to 32
//! wrenches on the fast path of [`crate::metrics::exact_small::verdict`], same answers, the
//! same one `check_batch` takes, so both give the same Q to the last bit), so
//! `force_closure` is true exactly when `quality > 0`. `uncertain` has one meaning: the origin
//! is within [`crate::tolerances::DECISION_PERTURBATION`] (10⁻¹²) of the largest wrench norm
//! from the boundary of the hull, so a relative perturbation of the wrenches that small could
//! change the decision.
//!
//! Two informative fields do not take part in the decision: the LP margin t* of
//! [`crate::metrics::closure::closure_lp`] (`None` when the origin is not in the wrenches'
//! affine hull, or when the LP solver fails — a failure never becomes an error here) and the
//! numerical rank ([`crate::metrics::closure::rank`], tolerance [`crate::tolerances::RANK`]).

use crate::error::Result;
use crate::geometry::wrench::Wrench;
use crate::metrics::closure::{closure_lp, rank};
use crate::metrics::exact_small::verdict;

/// What [`check`] finds about a set of contact wrenches.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Check {
    /// The origin is strictly inside the convex hull of the wrenches (exact).
    pub force_closure: bool,
    /// The Ferrari–Canny quality Q (0 when not force-closure; positive exactly when it is).
    pub quality: f64,
    /// The LP margin t* = max min_i β_i over Σβ_i ω_i = 0, Σβ_i = 1; `None` when the LP is
    /// infeasible (the origin is not in the affine hull) or its solver fails. Informative only.
    pub margin: Option<f64>,
    /// The decision would change under a relative perturbation of 10⁻¹² (module docs).
    pub uncertain: bool,
    /// The numerical rank of the wrenches (informative).
    pub rank: usize,
}

/// Force closure, Q and uncertainty of the grasp whose contact wrenches are `wrenches`
/// (`(f_x, f_y, λτ)`, λ already applied).
///
/// ```
/// use grasp2d::geometry::wrench::wrench;
/// use grasp2d::metrics::check::check;
///
/// // Four fingers on a square, torques that close it.
/// let w: Vec<_> = [(0.0, 0.2), (1.5708, 0.2), (3.1416, 0.2), (4.7124, -0.6)]
///     .iter()
///     .map(|&(alpha, tau)| wrench(alpha, tau, 1.0))
///     .collect();
/// let c = check(&w)?;
/// assert!(c.force_closure && c.quality > 0.0 && !c.uncertain);
/// # Ok::<(), grasp2d::Error>(())
/// ```
///
/// # Errors
/// An empty set, more than [`crate::metrics::closure::MAX_WRENCHES`] wrenches or a
/// non-finite component give [`crate::Error::InvalidInput`] naming the wrench. No input gives
/// [`crate::Error::Solver`].
pub fn check(wrenches: &[Wrench]) -> Result<Check> {
    let d = verdict(wrenches)?;
    let margin = match closure_lp(wrenches) {
        Ok(lp) if lp.margin.is_finite() => Some(lp.margin),
        _ => None,
    };
    Ok(Check {
        force_closure: d.force_closure,
        quality: d.quality,
        margin,
        uncertain: d.uncertain,
        rank: rank(wrenches),
    })
}

/// A metric [`metrics`] can report beside the decision (`docs/metrics.md`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Metric {
    /// The Ferrari–Canny Q (Σ f_i ≤ 1): [`Check::quality`].
    L1,
    /// Q∞ (each |f_i| ≤ 1): [`crate::metrics::linf`].
    Linf,
    /// The volume of P1: [`crate::metrics::volume`].
    Volume,
    /// σ_min of the grasp matrix: [`crate::metrics::singular`].
    MinSingular,
    /// σ_min / σ_max: [`crate::metrics::singular`].
    Isotropy,
    /// The largest multiple of a task wrench resisted: [`crate::metrics::task`].
    Task,
}

impl Metric {
    /// Every metric, in the order of the docs.
    pub const ALL: [Metric; 6] = [
        Metric::L1,
        Metric::Linf,
        Metric::Volume,
        Metric::MinSingular,
        Metric::Isotropy,
        Metric::Task,
    ];

    /// The name in documents and in Python.
    ///
    /// ```
    /// use grasp2d::metrics::check::Metric;
    /// assert_eq!(Metric::from_name(Metric::Volume.name(), "metrics[0]")?, Metric::Volume);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Metric::L1 => "l1",
            Metric::Linf => "linf",
            Metric::Volume => "volume",
            Metric::MinSingular => "min_singular",
            Metric::Isotropy => "isotropy",
            Metric::Task => "task",
        }
    }

    /// The metric of a name; the error names `field` and lists the names.
    ///
    /// ```
    /// use grasp2d::metrics::check::Metric;
    /// assert!(Metric::from_name("l1", "metrics[0]").is_ok());
    /// assert!(Metric::from_name("l7", "metrics[0]").is_err());
    /// ```
    pub fn from_name(name: &str, field: &str) -> Result<Metric> {
        Metric::ALL
            .into_iter()
            .find(|m| m.name() == name)
            .ok_or_else(|| {
                let names: Vec<_> = Metric::ALL.iter().map(|m| m.name()).collect();
                crate::Error::invalid(
                    field,
                    format!("unknown metric {name:?}; expected one of {names:?}"),
                )
            })
    }
}

/// The selected metrics of a grasp given by each contact's primitive wrenches (one per
/// frictionless contact, the cone's edges with friction; a raw wrench is its own contact),
/// in the order asked. `task` is the task wrench of [`Metric::Task`].
///
/// # Errors
/// The metrics' own ([`crate::metrics::exact::validate`]'s, Q∞'s size limit), and
/// [`Metric::Task`] without a task wrench (field `task_wrench`).
///
/// ```
/// use grasp2d::metrics::check::{metrics, Metric};
/// let contacts: Vec<Vec<[f64; 3]>> =
///     [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]].map(|w| vec![w]).to_vec();
/// let m = metrics(&contacts, &[Metric::L1], None)?;
/// assert!((m[0].1 - 3f64.sqrt().recip()).abs() < 1e-9);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn metrics(
    contacts: &[Vec<Wrench>],
    selected: &[Metric],
    task: Option<Wrench>,
) -> Result<Vec<(Metric, f64)>> {
    let all: Vec<Wrench> = contacts.iter().flatten().copied().collect();
    let mut out = Vec::with_capacity(selected.len());
    for &m in selected {
        let v = match m {
            Metric::L1 => verdict(&all)?.quality,
            Metric::Linf => crate::metrics::linf::linf_quality(contacts)?,
            Metric::Volume => crate::metrics::volume::volume(&all)?,
            Metric::MinSingular => crate::metrics::singular::min_singular(&all)?,
            Metric::Isotropy => crate::metrics::singular::isotropy(&all)?,
            Metric::Task => {
                let t = task.ok_or_else(|| {
                    crate::Error::invalid("task_wrench", "is required by the metric \"task\"")
                })?;
                crate::metrics::task::task_resistance(&all, t)?
            }
        };
        out.push((m, v));
    }
    Ok(out)
}
