//! The synthesis problem and its answer, as data: the rules (fingers, μ, λ, margin,
//! tolerance, top k, time limit), validated once (the checks of the fields every search's
//! rules share written here), and everything the search reports.

use crate::error::{finite, non_negative, Error, Result};
use crate::geometry::fingertip::Fingertip;
use crate::geometry::obstacles::Obstacles;
use crate::geometry::polygon::Point;
use crate::geometry::wrench::{check_lambda, Wrench};

/// Most fingers a synthesis places.
pub const MAX_FINGERS: usize = 4;

/// The rules of a synthesis: how many fingers, their friction, objective Q.
#[derive(Debug, Clone, PartialEq)]
pub struct Rules {
    /// Number of fingers, 2 to 4 (4 by default).
    pub fingers: usize,
    /// Coulomb friction μ ≥ 0 (0: frictionless, the default). With μ > 0 each contact is its
    /// two primitive wrenches in the physical convention
    /// ([`crate::geometry::contact::Convention::Exact`]).
    pub mu: f64,
    /// Metric factor λ of section 2.1 (1 in the papers).
    pub lambda: f64,
    /// Every contact keeps this distance from its edge's ends (τ units = length).
    pub margin: f64,
    /// Relative optimality gap to certify, in (0, 1).
    pub tolerance: f64,
    /// How many grasps on distinct edge sets to report (≥ 1).
    pub top: usize,
    /// Search on after the best grasp is certified until every one of the `top` is (each
    /// within the tolerance of its edge set's optimum and of every edge set left out), or a
    /// limit stops it; false: stop once the best is certified (docs/synthesis.md, "Top k").
    pub certify_top: bool,
    /// Stop after this many seconds (finite, > 0), with the honest bound reached so far.
    pub time_limit: Option<f64>,
    /// Search only the reachable parts of the edges ([`crate::geometry::reach`]: a finger
    /// coming along the inward normal meets the object first there). Each reachable
    /// interval of an edge is searched as an edge of its own, the `margin` kept from its
    /// ends too (docs/synthesis.md, "Reachable contacts").
    pub reachable_only: bool,
    /// The fingertip: a point (the default) or a disc, which reaches fewer contacts
    /// ([`crate::geometry::fingertip`]): it decides the pieces searched with `reachable_only`
    /// and every contact's `reachable` flag. Contacts keep their edge's normal (a disc rolling
    /// over a convex vertex is not modelled yet).
    pub fingertip: Fingertip,
    /// What the fingers' approach must not meet besides the object (none by default): with
    /// `reachable_only`, contacts whose approach meets one are not searched, and every
    /// contact's `reachable` flag accounts for them ([`crate::geometry::fingertip`]).
    pub obstacles: Obstacles,
}

impl Default for Rules {
    fn default() -> Self {
        Rules {
            fingers: 4,
            mu: 0.0,
            lambda: 1.0,
            margin: 0.0,
            tolerance: 1e-3,
            top: 1,
            certify_top: false,
            time_limit: None,
            reachable_only: false,
            fingertip: Fingertip::point(),
            obstacles: Obstacles::none(),
        }
    }
}

impl Rules {
    /// Check every field; errors name it (`fingers`, `mu`, `lambda`, `margin`, `tolerance`,
    /// `top`, `time_limit`).
    ///
    /// ```
    /// use grasp2d::synthesis::Rules;
    /// assert!(Rules::default().validate().is_ok());
    /// assert!(Rules { tolerance: 1.0, ..Rules::default() }.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<()> {
        check_fingers(self.fingers)?;
        crate::geometry::contact::half_angle(self.mu)?;
        check_lambda(self.lambda)?;
        non_negative("margin", self.margin)?;
        check_tolerance(self.tolerance)?;
        check_top(self.top)?;
        check_time_limit(self.time_limit)
    }
}

// The checks of the fields that the searches' rules share ([`Rules`], the regions objective's
// rules, the jaw searches'), written once so that a field is refused the same way everywhere.

/// `fingers`: 2, 3 or 4.
pub(crate) fn check_fingers(fingers: usize) -> Result<()> {
    if (2..=MAX_FINGERS).contains(&fingers) {
        Ok(())
    } else {
        Err(Error::invalid(
            "fingers",
            format!("must be 2, 3 or 4, got {fingers}"),
        ))
    }
}

/// `tolerance`: a relative gap, strictly between 0 and 1.
pub(crate) fn check_tolerance(tolerance: f64) -> Result<()> {
    finite("tolerance", tolerance)?;
    if tolerance > 0.0 && tolerance < 1.0 {
        Ok(())
    } else {
        Err(Error::invalid(
            "tolerance",
            format!("must lie strictly between 0 and 1 (a relative gap), got {tolerance}"),
        ))
    }
}

/// `top`: at least one grasp.
pub(crate) fn check_top(top: usize) -> Result<()> {
    if top == 0 {
        return Err(Error::invalid("top", "must be at least 1, got 0"));
    }
    Ok(())
}

/// `time_limit`: none, or finite seconds above 0.
pub(crate) fn check_time_limit(time_limit: Option<f64>) -> Result<()> {
    if let Some(t) = time_limit {
        finite("time_limit", t)?;
        if t <= 0.0 {
            return Err(Error::invalid(
                "time_limit",
                format!("must be positive (seconds), got {t}"),
            ));
        }
    }
    Ok(())
}

/// One contact of a synthesized grasp.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    /// Index of the edge (from vertex `edge` to vertex `edge + 1`).
    pub edge: usize,
    /// Parameter along the edge, 0 at its start vertex, 1 at its end vertex.
    pub t: f64,
    /// Torque of the unit inward normal force there (physical units, not λτ): τ_n.
    pub tau: f64,
    /// The contact point.
    pub point: Point,
    /// A finger along the inward normal reaches it: its outward ray meets no other edge
    /// ([`crate::geometry::reach::reachable`]).
    pub reachable: bool,
}

/// A grasp: its contacts, their wrenches (f_x, f_y, λτ) and their Q.
#[derive(Debug, Clone, PartialEq)]
pub struct Grasp {
    /// Q of these wrenches, by [`crate::metrics::quality::quality`] (bit for bit
    /// [`crate::metrics::quality::tetrahedron_quality`] for four).
    pub quality: f64,
    /// No grasp on this grasp's edge set has a larger Q (the set's own bound when the
    /// search ended: its incumbent and its boxes left; docs/synthesis.md, "Top k").
    pub upper_bound: f64,
    /// Certified within the tolerance: Q ≥ (1 − tolerance) × the answer's upper bound, so
    /// this set's optimum is within the tolerance of Q and no edge set left out of `grasps`
    /// beats Q by more than the tolerance. For the first grasp, the answer's `certified`.
    pub certified: bool,
    /// The contacts (`fingers` of them), edges in non-decreasing order (by the searched
    /// piece with `reachable_only`).
    pub contacts: Vec<Contact>,
    /// Their wrenches: one per contact without friction; with friction two per contact, the
    /// right then the left primitive (θ − φ, θ + φ), contact by contact.
    pub wrenches: Vec<Wrench>,
}

/// One point of the search's history: the best Q found and the upper bound, at a time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TracePoint {
    /// Seconds since the search started.
    pub seconds: f64,
    /// The incumbent's Q.
    pub lower: f64,
    /// The upper bound at that moment (the largest bound left in the queue).
    pub upper: f64,
}

/// How much work the search did.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Stats {
    /// Edge multisets of size `fingers` over the edges with room for a contact.
    pub edge_sets: usize,
    /// Edge sets never opened: their bound from the force directions alone (Q_f, 0 when the
    /// directions do not positively span the plane) was below the certified threshold.
    pub pruned_by_bound: usize,
    /// Edge sets whose torque boxes were searched.
    pub solved: usize,
    /// Edge sets neither opened nor pruned because the time limit stopped the search.
    pub unexplored: usize,
    /// Torque boxes evaluated (a bound each, and a fourth-finger solve unless the bound falls
    /// to the incumbent or the box is a half along the fourth torque: docs/synthesis.md).
    pub boxes: usize,
    /// Nodes of the hierarchy of arcs split (docs/synthesis.md, "The search over arcs"):
    /// tuples of arcs of the boundary, each bounded before any of its edge sets is formed.
    pub nodes: usize,
    /// Of `pruned_by_bound`, the edge sets on which the torque balance rules out force
    /// closure for every placement (docs/synthesis.md, "The torque
    /// balance").
    pub unbalanced: usize,
    /// Wall-clock seconds of the search.
    pub seconds: f64,
}

/// The answer of [`crate::synthesis::synthesize`].
#[derive(Debug, Clone, PartialEq)]
pub struct Synthesis {
    /// Q of the best grasp found (0 when there is none).
    pub quality: f64,
    /// No grasp of the polygon under the rules has a larger Q.
    pub upper_bound: f64,
    /// (upper_bound − quality) / upper_bound, 0 when upper_bound is 0.
    pub gap: f64,
    /// gap ≤ tolerance.
    pub certified: bool,
    /// The best grasp (None when quality is 0).
    pub best: Option<Grasp>,
    /// The `top` best grasps found on distinct edge sets, best first (the first is `best`).
    pub grasps: Vec<Grasp>,
    /// Work done.
    pub stats: Stats,
    /// The time limit stopped the search before the gap closed.
    pub timed_out: bool,
    /// The search stopped at [`crate::synthesis::search::MAX_BOXES`] boxes before the gap
    /// closed (a tolerance too tight for the polygon).
    pub box_limit_reached: bool,
    /// Why the quality is 0, when it is.
    pub reason: Option<String>,
    /// The bounds against time (at most [`crate::synthesis::queue::MAX_TRACE`] points, the
    /// last one the final answer).
    pub trace: Vec<TracePoint>,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::synthesis::RegionRules;

    /// The field an error names.
    fn field(r: Result<()>) -> Option<String> {
        match r {
            Err(Error::InvalidInput { field, .. }) => Some(field),
            _ => None,
        }
    }

    /// The fields both searches share are refused the same way, by name and by reason.
    #[test]
    fn shared_fields_are_refused_alike() {
        assert_eq!(Rules::default().validate(), Ok(()));
        assert_eq!(RegionRules::default().validate(), Ok(()));
        type Case = (fn(&mut Rules), fn(&mut RegionRules), &'static str);
        let cases: [Case; 8] = [
            (|r| r.fingers = 1, |r| r.fingers = 1, "fingers"),
            (|r| r.fingers = 5, |r| r.fingers = 5, "fingers"),
            (|r| r.mu = -0.1, |r| r.mu = -0.1, "mu"),
            (|r| r.margin = f64::NAN, |r| r.margin = f64::NAN, "margin"),
            (|r| r.top = 0, |r| r.top = 0, "top"),
            (
                |r| r.time_limit = Some(0.0),
                |r| r.time_limit = Some(0.0),
                "time_limit",
            ),
            (
                |r| r.time_limit = Some(f64::INFINITY),
                |r| r.time_limit = Some(f64::INFINITY),
                "time_limit",
            ),
            (
                |r| r.time_limit = Some(-1.0),
                |r| r.time_limit = Some(-1.0),
                "time_limit",
            ),
        ];
        for (set, set_regions, name) in cases {
            let mut a = Rules::default();
            set(&mut a);
            let mut b = RegionRules::default();
            set_regions(&mut b);
            let (ea, eb) = (a.validate(), b.validate());
            assert_eq!(field(ea.clone()).as_deref(), Some(name));
            assert_eq!(ea, eb, "{name}");
        }
        for t in [0.0, 1.0, -0.5, f64::NAN] {
            let r = Rules {
                tolerance: t,
                ..Rules::default()
            };
            assert_eq!(field(r.validate()).as_deref(), Some("tolerance"), "{t}");
        }
    }
}
