//! The plain data of the plane and of wrench space, and the machinery that both papers use.
//!
//! * [`polygon`] — the object: vertices, edges, inward normals, torques (paper 000 §2.1);
//! * [`wrench`] — points of wrench space (f_x, f_y, λτ) and the only 3-vector helpers;
//! * [`hull`] — the exact convex hull of wrenches (Quickhull with exact predicates);

pub mod hull;
pub mod polygon;

pub mod wrench;
