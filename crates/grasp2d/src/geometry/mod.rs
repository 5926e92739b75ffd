//! The plain data of the plane and of wrench space, and the machinery that both papers use.
//!
//! * `columns` — a few wrenches by coordinate, for vectorised passes over them;
//! * [`holes`] — holes of a polygon: the checks, the region's area and centre of mass;
//! * [`point`] — points and vectors of the plane;
//! * [`polygon`] — the object: vertices, edges, inward normals, torques (paper 000 §2.1);
//! * [`edge`] — one edge: its normal, its torques, t ↔ point ↔ τ;
//! * [`contact`] — a contact with or without friction as primitive wrenches (paper 001, eq. 2–7),
//!   the two torque conventions;
//! * [`wrench`] — points of wrench space (f_x, f_y, λτ) and the only 3-vector helpers;
//! * [`hull`] — the exact convex hull of wrenches (Quickhull with exact predicates);
//! * [`small_hull`] — the same for at most 32 wrenches: stack arrays, filtered predicates;
//! * `nearest_facet` — the small hull's facet nearest the origin, without the rest (EPA);
//! * [`simplicity`] — is a vertex list a simple polygon, in O(n log n);
//! * `sweep` — do rings meet, and how do they nest: a Shamos–Hoey sweep, O(n log n);
//! * [`segment`] — distances between points and segments;
//! * [`roots`] — real roots of polynomials up to degree 4, none lost to scale;
//! * [`outline`] — cleaning an outline (closing repeats, collinear edges, simplification);
//! * [`reach`] — which contacts a finger can reach from outside (non-convex outlines);
//! * [`fingertip`] — the same for a round fingertip, a disc that cannot enter narrow slots;
//! * [`obstacles`] — the scene around the object that fingers and jaws must not meet;
//! * [`ring`] — a bare ring's signed area, and where a point lies (inside, on, outside), exactly;
//! * [`units`] — the metric factor λ, fixed or 1/r_max (the unit of length drops out);

pub(crate) mod columns;
pub mod contact;
pub mod edge;
pub mod fingertip;
pub mod holes;
pub mod hull;
pub(crate) mod nearest_facet;
pub mod obstacles;
pub mod outline;
pub mod point;
pub mod polygon;
pub mod reach;
pub mod ring;
pub mod roots;
pub mod segment;
pub mod simplicity;
pub mod small_hull;
pub(crate) mod sweep;
pub mod units;
pub mod wrench;
