//! The worked examples of both papers, with the values they print.
//!
//! Copied from `shared/papers/NOTES.md` so the project builds and tests without it.
//! The object of Figure 3 of paper 000 (also Figure 4 of paper 001) is lost from the
//! OCR text; NOTES.md rebuilds it from the edge table (centre of mass at the origin).

use crate::polygon::{Point, Polygon};

/// One row of the edge table of paper 000 (section 4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EdgeRow {
    /// Edge label, e.g. `"L12"`.
    pub label: &'static str,
    /// Printed force direction α.
    pub alpha: f64,
    /// Printed minimum torque.
    pub tau_min: f64,
    /// Printed maximum torque.
    pub tau_max: f64,
}

/// The rebuilt vertices V1..V8 of the papers' object, clockwise (NOTES.md).
pub const PAPER_VERTICES: [Point; 8] = [
    [-1.403, -0.352],
    [-1.402, 0.647],
    [-0.276, 0.975],
    [0.296, 2.247],
    [0.797, 1.447],
    [0.295, 0.148],
    [2.195, -1.154],
    [-0.604, -1.151],
];

/// The edge table of paper 000, edge `i` from V(i+1) to V(i+2).
///
/// The paper truncates its printed values: L78's α "1.570" is π/2 (the edge is
/// horizontal), and only the exact value reproduces the degenerate example's
/// τ4opt = 0.088 (1.570 gives 0.0894). The other α are kept as printed (L81's 0.785
/// rather than π/4 reproduces the case-2 example's D₁ = 0.093; π/4 gives 0.094).
pub const PAPER_EDGES: [EdgeRow; 8] = [
    EdgeRow {
        label: "L12",
        alpha: 0.0,
        tau_min: -0.647,
        tau_max: 0.352,
    },
    EdgeRow {
        label: "L23",
        alpha: 4.957,
        tau_min: 0.032,
        tau_max: 1.204,
    },
    EdgeRow {
        label: "L34",
        alpha: 5.916,
        tau_min: -2.204,
        tau_max: -0.811,
    },
    EdgeRow {
        label: "L45",
        alpha: 3.700,
        tau_min: 0.805,
        tau_max: 1.749,
    },
    EdgeRow {
        label: "L56",
        alpha: 2.774,
        tau_min: 0.244,
        tau_max: 1.637,
    },
    EdgeRow {
        label: "L67",
        alpha: 4.112,
        tau_min: -2.463,
        tau_max: -0.160,
    },
    EdgeRow {
        label: "L78",
        alpha: std::f64::consts::FRAC_PI_2,
        tau_min: -0.603,
        tau_max: 2.196,
    },
    EdgeRow {
        label: "L81",
        alpha: 0.785,
        tau_min: -0.743,
        tau_max: 0.387,
    },
];

/// The built-in example object: the octagon of the papers, centre of mass at the origin.
pub fn paper_object() -> Polygon {
    Polygon::new(PAPER_VERTICES.to_vec(), Some([0.0, 0.0]))
        .expect("the built-in object is a valid simple polygon")
}

/// One worked example of paper 000 (section 4) with its printed results.
#[derive(Debug, Clone, PartialEq)]
pub struct FourthFingerExample {
    /// Name used in tables and reports.
    pub name: &'static str,
    /// Edge indices (into [`PAPER_EDGES`]) of fingers 1–3.
    pub finger_edges: [usize; 3],
    /// The known torques τ1..τ3.
    pub tau: [f64; 3],
    /// Edge index of the fourth finger.
    pub fourth_edge: usize,
    /// Printed case of Proposition 3.
    pub case: u8,
    /// Whether the paper treats it as the degenerate case.
    pub degenerate: bool,
    /// Printed R_fc4, `None` for an infinite end.
    pub fc_range: [Option<f64>; 2],
    /// Printed optimum τ4.
    pub tau_opt: f64,
    /// Printed quality Q at the optimum.
    pub quality: f64,
    /// Printed Q_f (for the degenerate example, the printed C_max).
    pub q_f: f64,
    /// Printed internal bound (label, value).
    pub internal_bound: (&'static str, f64),
}

/// The five examples of paper 000 with the values NOTES.md confirms.
pub fn fourth_finger_examples() -> Vec<FourthFingerExample> {
    vec![
        FourthFingerExample {
            name: "case 1",
            finger_edges: [0, 1, 4],
            tau: [-0.2, 0.5, 1.0],
            fourth_edge: 5,
            case: 1,
            degenerate: false,
            fc_range: [None, Some(-1.756)],
            tau_opt: -2.463,
            quality: 0.038,
            q_f: 0.183,
            internal_bound: ("C23", 0.461),
        },
        FourthFingerExample {
            name: "case 2",
            finger_edges: [0, 3, 5],
            tau: [-0.1, 1.0, -2.0],
            fourth_edge: 7,
            case: 2,
            degenerate: false,
            fc_range: [Some(-1.291), Some(0.662)],
            tau_opt: -0.743,
            quality: 0.0935,
            q_f: 0.113,
            internal_bound: ("C12", 0.276),
        },
        FourthFingerExample {
            name: "case 3",
            finger_edges: [0, 4, 6],
            tau: [0.2, 1.0, 0.4],
            fourth_edge: 5,
            case: 3,
            degenerate: false,
            fc_range: [Some(-2.840), Some(-0.443)],
            tau_opt: -0.938,
            quality: 0.167,
            q_f: 0.466,
            internal_bound: ("C12", 0.183),
        },
        FourthFingerExample {
            name: "case 4",
            finger_edges: [2, 3, 7],
            tau: [-1.0, 1.0, -0.3],
            fourth_edge: 6,
            case: 4,
            degenerate: false,
            fc_range: [None, Some(-0.106)],
            tau_opt: -0.603,
            quality: 0.0995,
            q_f: 0.446,
            internal_bound: ("C23", 0.113),
        },
        FourthFingerExample {
            name: "degenerate case 2",
            finger_edges: [6, 5, 6],
            tau: [-0.4, -1.0, 1.0],
            fourth_edge: 1,
            case: 2,
            degenerate: true,
            fc_range: [Some(-0.895), Some(0.959)],
            tau_opt: 0.088,
            quality: 0.122,
            q_f: 0.122,
            internal_bound: ("C14", 0.122),
        },
    ]
}
