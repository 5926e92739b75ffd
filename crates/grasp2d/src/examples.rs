//! The worked examples of both papers, with the values they print.
//!
//! The values are those of the papers as checked in `docs/conventions.md` ("The printed values").
//! The object of Figure 3 of paper 000 (also Figure 4 of paper 001) is lost from the
//! OCR text; it is rebuilt from the edge table (docs/conventions.md, "The papers' object").

use crate::geometry::polygon::{Point, Polygon};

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

/// The rebuilt vertices V1..V8 of the papers' object, clockwise (docs/conventions.md).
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
///
/// ```
/// let object = grasp2d::examples::paper_object();
/// assert_eq!(object.len(), 8);
/// assert!(object.area() > 0.0);
/// ```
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

/// The five examples of paper 000 with the values docs/conventions.md confirms.
///
/// ```
/// let examples = grasp2d::examples::fourth_finger_examples();
/// assert_eq!(examples.len(), 5);
/// assert!(examples.iter().all(|e| e.quality > 0.0 && e.quality <= e.q_f + 1e-3));
/// ```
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

/// One friction contact of paper 001's example (section 5), as printed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrictionContactRow {
    /// Direction θ_i of the normal force.
    pub theta: f64,
    /// Printed direction θ_{i,r} = θ_i − φ of the right primitive force.
    pub theta_r: f64,
    /// Printed direction θ_{i,l} = θ_i + φ of the left primitive force.
    pub theta_l: f64,
    /// Minimum torque of the unit normal force on the edge.
    pub tau_min: f64,
    /// Maximum torque of the unit normal force on the edge.
    pub tau_max: f64,
    /// Torque τ_{i,t} of the tangential force (paper convention, docs/conventions.md).
    pub tau_t: f64,
}

/// Friction coefficient of paper 001's example.
pub const REGIONS_MU: f64 = 0.3;

/// The three contacts of paper 001's example (section 5 table).
pub const REGIONS_CONTACTS: [FrictionContactRow; 3] = [
    FrictionContactRow {
        theta: 1.570,
        theta_r: 1.279,
        theta_l: 1.862,
        tau_min: -0.603,
        tau_max: 2.196,
        tau_t: 0.331,
    },
    FrictionContactRow {
        theta: 4.112,
        theta_r: 3.820,
        theta_l: 4.403,
        tau_min: -2.463,
        tau_max: -0.160,
        tau_t: 0.083,
    },
    FrictionContactRow {
        theta: 4.957,
        theta_r: 4.665,
        theta_l: 5.248,
        tau_min: 0.032,
        tau_max: 1.204,
        tau_t: 0.278,
    },
];

/// The edges of the rebuilt object ([`PAPER_VERTICES`]) the three contacts lie on: L78, L67, L23.
pub const REGIONS_EDGES: [usize; 3] = [6, 5, 1];

/// One row of paper 001's result table: a combination of primitive wrenches and its regions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RegionsRow {
    /// The combination's number in the paper's list.
    pub combination: u8,
    /// Its primitive wrenches, as labels (`"1r"` = ω_{1,r}).
    pub wrenches: [&'static str; 4],
    /// Printed L, the length of the shortest region.
    pub min_length: f64,
    /// Printed regions [τ⁻, τ⁺] of contacts 1–3 (only the shortest is fixed by max L).
    pub regions: [[f64; 2]; 3],
}

/// Paper 001's 12-row table, in the printed (ranked) order.
pub const REGIONS_TABLE: [RegionsRow; 12] = [
    RegionsRow {
        combination: 4,
        wrenches: ["1r", "1l", "2l", "3r"],
        min_length: 1.172,
        regions: [[-0.349, 0.856], [-2.463, -1.290], [0.032, 1.204]],
    },
    RegionsRow {
        combination: 5,
        wrenches: ["1r", "2r", "2l", "3r"],
        min_length: 0.978,
        regions: [[0.059, 1.038], [-2.463, -1.484], [0.226, 1.204]],
    },
    RegionsRow {
        combination: 1,
        wrenches: ["1r", "2r", "3r", "3l"],
        min_length: 0.636,
        regions: [[-0.198, 0.437], [-2.463, -1.826], [0.568, 1.204]],
    },
    RegionsRow {
        combination: 12,
        wrenches: ["1r", "1l", "2l", "3l"],
        min_length: 0.619,
        regions: [[0.925, 1.544], [-2.463, -1.843], [0.585, 1.204]],
    },
    RegionsRow {
        combination: 10,
        wrenches: ["1l", "2l", "3r", "3l"],
        min_length: 0.565,
        regions: [[-0.290, 0.274], [-2.463, -1.897], [0.639, 1.204]],
    },
    RegionsRow {
        combination: 6,
        wrenches: ["1r", "2r", "2l", "3l"],
        min_length: 0.486,
        regions: [[1.189, 1.675], [-2.463, -1.976], [0.718, 1.204]],
    },
    RegionsRow {
        combination: 9,
        wrenches: ["1l", "2r", "3r", "3l"],
        min_length: 0.405,
        regions: [[-0.457, -0.051], [-2.463, -2.057], [0.799, 1.204]],
    },
    RegionsRow {
        combination: 7,
        wrenches: ["1r", "1l", "3r", "3l"],
        min_length: 0.338,
        regions: [[-0.349, -0.010], [-2.463, -0.160], [0.032, 0.370]],
    },
    RegionsRow {
        combination: 11,
        wrenches: ["1r", "1l", "2r", "3l"],
        min_length: 0.322,
        regions: [[0.349, 0.671], [-2.463, -2.140], [0.882, 1.204]],
    },
    RegionsRow {
        combination: 3,
        wrenches: ["1r", "1l", "2r", "3r"],
        min_length: 0.293,
        regions: [[-0.603, -0.310], [-2.463, -2.169], [0.297, 0.590]],
    },
    RegionsRow {
        combination: 8,
        wrenches: ["1l", "2r", "2l", "3l"],
        min_length: 0.181,
        regions: [[0.217, 0.398], [-2.463, -2.281], [1.023, 1.204]],
    },
    RegionsRow {
        combination: 2,
        wrenches: ["1r", "2l", "3r", "3l"],
        min_length: 0.097,
        regions: [[1.961, 2.058], [-2.463, -2.365], [1.107, 1.204]],
    },
];

/// Eq. 30–31 of paper 001 (combination 4): δ and ε over the primitive torques, as
/// (label, coefficient) pairs.
pub const COMBINATION_4_DELTA_TORQUES: [(&str, f64); 3] =
    [("1r", -1.3670), ("1l", -1.0), ("3r", -2.2696)];
/// Eq. 31.
pub const COMBINATION_4_EPSILON_TORQUES: [(&str, f64); 3] =
    [("1r", -1.0682), ("2l", -1.0), ("3r", -0.0705)];
/// Eq. 32: δ in the normal torques, coefficients of τ_{1,n}, τ_{2,n}, τ_{3,n} and the constant.
pub const COMBINATION_4_DELTA: ([f64; 3], f64) = ([-2.3670, 0.0, -2.2696], -0.7536);
/// Eq. 33: ε in the normal torques.
pub const COMBINATION_4_EPSILON: ([f64; 3], f64) = ([-1.0682, -1.0, -0.0705], -0.2902);
