//! The optimal fourth finger (paper 000, section 3: Proposition 3, sections 3.3 and 3.4).
//!
//! (API fixed; the solver body is being written.)

use crate::error::{Error, Result};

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
    /// Torque range R4 = [τ_min, τ_max] of the fourth edge (ends may be infinite: nominal range).
    pub tau_range: [f64; 2],
    /// Metric factor λ of section 2.1 (1 in the papers).
    pub lambda: f64,
    /// Safety distance kept from the edge's vertices (section 3.3, note), in τ units (= length).
    pub margin: f64,
}

/// Type of the force-closure range R_fc4 (section 3.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RangeType {
    /// One finite end: (−∞, a) or (a, ∞).
    Infinite,
    /// Two finite ends: (a, b).
    Limited,
    /// No τ4 gives force closure.
    Empty,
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
    /// τ4 of the candidate (after the section 3.3 clamp to R4 ∩ R_fc4).
    pub tau: f64,
    /// Q at that τ4.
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
    /// The candidates evaluated (at most four).
    pub candidates: Vec<Candidate>,
}

/// Solve one problem.
pub fn solve(problem: &Problem) -> Result<Solution> {
    let _ = problem;
    Err(Error::Solver("the fourth-finger solver is being written".into()))
}
