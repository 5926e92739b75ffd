//! The fourth-finger problem and its answer, as data (paper 000, section 3): three known
//! frictionless fingers (α, τ), the fourth finger's edge (α₄ and its torque range R₄), λ and
//! the margin of section 3.3; and everything the procedure computes. The solver is
//! [`crate::fourth_finger::procedure`].

use crate::error::{finite, finite_lazy, non_negative, ordered, Error, Result};
use crate::fourth_finger::fc_range::RangeType;
use crate::geometry::polygon::Edge;
use crate::geometry::wrench::check_lambda;
pub use crate::tolerances::UNCERTAIN;

/// A frictionless finger given at wrench level: force direction α and torque τ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Finger {
    /// Direction of the (inward normal) contact force.
    pub alpha: f64,
    /// Torque of the unit force about the centre of mass.
    pub tau: f64,
}

/// Three known fingers and the edge of the fourth, at wrench level (the papers' tables).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Problem {
    /// Fingers 1–3.
    pub fingers: [Finger; 3],
    /// Force direction α4 of the fourth finger (the inward normal of its edge).
    pub alpha4: f64,
    /// Torque range R4 = [τ_min, τ_max] of the fourth edge (finite, τ_min < τ_max).
    pub tau_range: [f64; 2],
    /// Metric factor λ of section 2.1 (1 in the papers).
    pub lambda: f64,
    /// Safety distance kept from the edge's vertices (section 3.3, note), in τ units (= length).
    pub margin: f64,
}

/// An internal bound C_ij (Definition 1): distance from the origin to the segment f_i f_j of P_f.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InternalBound {
    /// The two fingers, 1-based as in the paper (4 = the fourth finger).
    pub fingers: (usize, usize),
    /// The distance.
    pub value: f64,
}

/// A candidate optimum of Proposition 3 with its quality.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Candidate {
    /// τ4 of the candidate, before the section 3.3 clamp to R4 (may lie off the edge).
    pub tau: f64,
    /// Q at that τ4 (the nominal value, ignoring the edge's ends).
    pub quality: f64,
    /// Which equation produced it, e.g. `"D1=D3 (eq. 21)"`.
    pub source: &'static str,
}

/// Everything paper 000 computes for one problem.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// Whether some τ4 in R4 gives force closure.
    pub feasible: bool,
    /// The optimal τ4 (None when infeasible).
    pub tau_opt: Option<f64>,
    /// Ferrari–Canny quality at the optimum (0 when infeasible).
    pub quality: f64,
    /// Case 1–4 of Proposition 3 (0 when R_fc4 is empty).
    pub case: u8,
    /// Two of the four forces parallel (P_f a triangle, one face distance constant).
    pub degenerate: bool,
    /// R_fc4 as an open interval `[lo, hi]` with infinite ends (None when empty).
    pub fc_range: Option<[f64; 2]>,
    /// Type of R_fc4.
    pub fc_range_type: RangeType,
    /// Q_f (eq. 12).
    pub q_f: f64,
    /// The two internal bounds of P_f.
    pub internal_bounds: Vec<InternalBound>,
    /// D1, D2, D3 at the optimum (face through ω4 and the two fingers other than ρ).
    pub face_distances: Option<[f64; 3]>,
    /// The candidates evaluated: at most four from Proposition 3, plus the section 3.3 edge
    /// end and the tie-break position where they apply; every crossing and maximum when
    /// `method` is not [`METHOD_PAPER`].
    pub candidates: Vec<Candidate>,
    /// How the optimum was found: [`METHOD_PAPER`], [`METHOD_DEGENERATE`] or [`METHOD_FALLBACK`].
    pub method: &'static str,
    /// Floating point decides the force-closure answer: Q at the optimum, the gap between R4
    /// and R_fc4, or det[ω₁ ω₂ ω₃] is within [`UNCERTAIN`] (relative) of zero, so a
    /// perturbation of the input at rounding level could flip `feasible`.
    pub uncertain: bool,
}

/// Proposition 3 with the efficient procedure of section 3.4.
pub const METHOD_PAPER: &str = "proposition 3";
/// Two parallel forces: every crossing and maximum of the non-constant faces.
pub const METHOD_DEGENERATE: &str = "degenerate: all crossings and maxima";
/// A step of section 3.4 was impossible (e.g. D_j and D_k do not cross inside R_fc4, which
/// happens with antiparallel forces): every crossing and maximum.
pub const METHOD_FALLBACK: &str = "fallback: all crossings and maxima";

impl Problem {
    /// A problem with λ = 1 and no margin, as in the paper's examples.
    ///
    /// ```
    /// let p = grasp2d::fourth_finger::Problem::new([(0.0, 0.2), (2.774, 1.0), (1.5708, 0.4)], 4.112, [-2.463, -0.160]);
    /// assert_eq!((p.lambda, p.margin), (1.0, 0.0));
    /// ```
    pub fn new(fingers: [(f64, f64); 3], alpha4: f64, tau_range: [f64; 2]) -> Self {
        Problem {
            fingers: fingers.map(|(alpha, tau)| Finger { alpha, tau }),
            alpha4,
            tau_range,
            lambda: 1.0,
            margin: 0.0,
        }
    }

    /// Check every field; errors name it (`fingers[1].alpha`, `fourth.tau_min`, …).
    ///
    /// ```
    /// use grasp2d::fourth_finger::Problem;
    /// assert!(Problem::new([(0.0, 0.2), (2.774, 1.0), (1.5708, 0.4)], 4.112, [-2.4, -0.1]).validate().is_ok());
    /// assert!(Problem::new([(0.0, 0.2), (2.774, 1.0), (1.5708, 0.4)], 4.112, [1.0, -1.0]).validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<()> {
        for (i, f) in self.fingers.iter().enumerate() {
            finite_lazy(|| format!("fingers[{i}].alpha"), f.alpha)?;
            finite_lazy(|| format!("fingers[{i}].tau"), f.tau)?;
        }
        finite("fourth.alpha", self.alpha4)?;
        let [lo, hi] = self.tau_range;
        finite("fourth.tau_min", lo)?;
        finite("fourth.tau_max", hi)?;
        ordered("fourth", [lo, hi])?;
        if lo == hi {
            return Err(Error::invalid(
                "fourth",
                "zero-length edge: tau_min equals tau_max",
            ));
        }
        check_lambda(self.lambda)?;
        non_negative("margin", self.margin)?;
        if 2.0 * self.margin >= hi - lo {
            return Err(Error::invalid(
                "margin",
                format!(
                    "{} leaves no room on an edge of length {}",
                    self.margin,
                    hi - lo
                ),
            ));
        }
        Ok(())
    }
}

impl Finger {
    /// The finger at parameter `t` ∈ [0, 1] of `edge`: the edge's inward normal and the
    /// torque there.
    ///
    /// ```
    /// use grasp2d::fourth_finger::Finger;
    /// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
    /// let f = Finger::on_edge(&square.edge(0), 0.5);
    /// assert!(f.tau.abs() < 1e-15 && (f.alpha - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn on_edge(edge: &Edge, t: f64) -> Finger {
        Finger {
            alpha: edge.alpha,
            tau: edge.tau_at(t),
        }
    }
}

impl Problem {
    /// The problem of three fingers already placed and a fourth on `edge`: α₄ its inward
    /// normal and R₄ its torque range; λ = 1, no margin.
    ///
    /// ```
    /// use grasp2d::fourth_finger::{solve, Finger, Problem};
    /// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
    /// let fingers = [0, 1, 2].map(|e| Finger::on_edge(&square.edge(e), 0.2));
    /// let best = solve(&Problem::on_edge(fingers, &square.edge(3)))?;
    /// assert!(best.quality > 0.0); // the three turn the square one way, the fourth the other
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn on_edge(fingers: [Finger; 3], edge: &Edge) -> Problem {
        Problem {
            fingers,
            alpha4: edge.alpha,
            tau_range: edge.tau_range(),
            lambda: 1.0,
            margin: 0.0,
        }
    }
}
