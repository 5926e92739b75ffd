//! Polygon-level batches (issue 11): n grasps on one polygon (with holes too, issue 10: edges
//! numbered exterior first, then hole by hole), contacts given as arrays of `(edge, t)` or of
//! points, λ and μ (for the fourth finger λ and the margin) per row. Each row is the
//! problem of the scalar `check` / `fourth_finger` document on the same polygon, built by the
//! core's own functions (`Polygon::edge_checked`, `Edge::check_t`, `Polygon::snap`,
//! `friction::edge_primitives` once per edge, `Problem::on_edge`) and solved in Rust with the GIL released
//! over the cores, in chunks with a check for Ctrl-C between them. A row whose contact,
//! λ or margin the core refuses gets status 2 and its reason; the other rows are answered.

use crate::batch::{shape_text, vec_with_capacity, Outputs, CHUNK};
use crate::errors::{invalid, to_py_err};
use grasp2d::error::ordered;
use grasp2d::fourth_finger::{self, Finger, Problem, Solution};
use grasp2d::geometry::contact::{edge_primitives, Convention, Primitive};
use grasp2d::geometry::polygon::{Edge, Polygon};
use grasp2d::geometry::wrench::{check_lambda, Wrench};
use grasp2d::metrics::exact_small::verdict;
use grasp2d::{Error, Result};
use numpy::{Element, PyArray1, PyArrayDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;

/// Most contacts per row of `check_polygon_batch` (as `check` documents).
const MAX_CONTACTS: usize = 1000;

/// A numpy array argument of the given shape (`None` in `shape`: any length, the rows),
/// copied flat in C order.
fn flat<T: Element + Copy>(
    py: Python<'_>,
    name: &str,
    array: &Bound<'_, PyAny>,
    shape: &[Option<usize>],
    kind: &str,
) -> PyResult<(Vec<T>, Vec<usize>)> {
    let want: Vec<String> = shape
        .iter()
        .enumerate()
        .map(|(i, d)| d.map_or(["n", "k"][i.min(1)].to_string(), |d| d.to_string()))
        .collect();
    let want = format!("({})", want.join(", "));
    let array = array.cast::<PyArrayDyn<T>>().map_err(|_| {
        invalid(
            py,
            name,
            format!("must be a {kind} numpy array of shape {want}"),
        )
    })?;
    let got = array.shape().to_vec();
    if got.len() != shape.len()
        || shape
            .iter()
            .zip(&got)
            .any(|(w, g)| w.is_some_and(|w| w != *g))
    {
        return Err(invalid(
            py,
            name,
            format!("must have shape {want}, got {}", shape_text(&got)),
        ));
    }
    let readonly = array
        .try_readonly()
        .map_err(|e| invalid(py, name, e.to_string()))?;
    let mut out = vec_with_capacity(name, got.iter().product())?;
    match (array.is_c_contiguous(), readonly.as_slice()) {
        (true, Ok(s)) => out.extend_from_slice(s),
        _ => out.extend(readonly.as_array().iter().copied()),
    }
    Ok((out, got))
}

/// How the contacts of the rows are given.
enum Contacts {
    /// Edge indices and parameters, n·k each.
    EdgeT(Vec<i64>, Vec<f64>),
    /// Points, n·k, snapped to the nearest edge within the tolerance.
    Points(Vec<[f64; 2]>, Option<f64>),
}

/// The validated arguments shared by both batches.
struct Rows {
    polygon: Polygon,
    /// The polygon's edges, built once (a row only indexes them).
    edges: Vec<Edge>,
    contacts: Contacts,
    /// Contacts per row.
    k: usize,
    n: usize,
}

impl Rows {
    /// Contact `j` of row `i` on its edge (the core's checks, fields named as the arrays).
    fn contact(&self, i: usize, j: usize) -> Result<(Edge, f64)> {
        let at = i * self.k + j;
        match &self.contacts {
            Contacts::EdgeT(edge, t) => {
                let e = match usize::try_from(edge[at])
                    .ok()
                    .and_then(|k| self.edges.get(k))
                {
                    Some(e) => *e,
                    // Out of range: the core's own error.
                    None => self
                        .polygon
                        .edge_checked(edge[at], &format!("edge[{i}, {j}]"))?,
                };
                let t = e.check_t(t[at], &format!("t[{i}, {j}]"))?;
                Ok((e, t))
            }
            Contacts::Points(p, tol) => {
                self.polygon.snap(p[at], *tol, &format!("points[{i}, {j}]"))
            }
        }
    }
}

/// Read the polygon (the exterior `vertices` and its `holes`) and the contact arrays (`edge`
/// and `t`, or `points`), `k` per row when given (3 fingers), else any.
#[allow(clippy::too_many_arguments)]
fn read_rows(
    py: Python<'_>,
    vertices: &Bound<'_, PyAny>,
    holes: Option<&Bound<'_, PyAny>>,
    center_of_mass: Option<[f64; 2]>,
    edge: Option<&Bound<'_, PyAny>>,
    t: Option<&Bound<'_, PyAny>>,
    points: Option<&Bound<'_, PyAny>>,
    snap_tolerance: Option<f64>,
    k: Option<usize>,
) -> PyResult<Rows> {
    let polygon = crate::geometry::read_polygon(py, vertices, holes, center_of_mass, "polygon")?;
    let (contacts, n, k) = match (edge, t, points) {
        (Some(edge), Some(t), None) => {
            let (edge, shape) = flat::<i64>(py, "edge", edge, &[None, k], "int64")?;
            let (t, t_shape) = flat::<f64>(py, "t", t, &[None, k], "float64")?;
            if t_shape != shape {
                return Err(invalid(
                    py,
                    "t",
                    format!(
                        "must have the shape of edge, {}, got {}",
                        shape_text(&shape),
                        shape_text(&t_shape)
                    ),
                ));
            }
            (Contacts::EdgeT(edge, t), shape[0], shape[1])
        }
        (None, None, Some(points)) => {
            let (p, shape) = flat::<f64>(py, "points", points, &[None, k, Some(2)], "float64")?;
            let p = p.chunks_exact(2).map(|c| [c[0], c[1]]).collect();
            if let Some(tol) = snap_tolerance {
                grasp2d::error::non_negative("snap_tolerance", tol)
                    .map_err(|e| to_py_err(py, e))?;
            }
            (Contacts::Points(p, snap_tolerance), shape[0], shape[1])
        }
        _ => {
            return Err(invalid(
                py,
                "points",
                "give either edge and t, or points (not both, not neither)",
            ))
        }
    };
    if k == 0 || k > MAX_CONTACTS {
        return Err(invalid(
            py,
            if matches!(contacts, Contacts::Points(..)) {
                "points"
            } else {
                "edge"
            },
            format!("must have 1 to {MAX_CONTACTS} contacts per row, got {k}"),
        ));
    }
    Ok(Rows {
        edges: polygon.edges(),
        polygon,
        contacts,
        k,
        n,
    })
}

/// A per-row float argument of shape (n,) (the Python layer broadcasts a scalar).
fn per_row(py: Python<'_>, name: &str, array: &Bound<'_, PyAny>, n: usize) -> PyResult<Vec<f64>> {
    Ok(flat::<f64>(py, name, array, &[Some(n)], "float64")?.0)
}

/// Status codes (as `fourth_finger_batch`'s).
const STATUS_OK: i8 = 0;
const STATUS_INVALID: i8 = 2;
const STATUS_SOLVER: i8 = 3;

fn status_of(e: &Error) -> i8 {
    match e {
        Error::Solver(_) => STATUS_SOLVER,
        _ => STATUS_INVALID,
    }
}

/// Each edge's primitive wrenches (they depend on the edge, μ and the convention, not on
/// where the contact is on it): built once per batch.
fn edge_primitive_table(
    rows: &Rows,
    mu: f64,
    convention: Convention,
) -> Result<Vec<Vec<Primitive>>> {
    let center = rows.polygon.center_of_mass();
    rows.edges
        .iter()
        .map(|e| edge_primitives(0, e, center, mu, convention))
        .collect()
}

/// Wrenches of a row kept on the stack up to this many (16 friction contacts).
const STACK_WRENCHES: usize = 32;

/// μ of `check_polygon_batch`: one for every row (the primitives of each edge built once), or
/// one per row (each row's primitives built from its own μ).
enum Friction {
    One(Vec<Vec<Primitive>>),
    PerRow(Vec<f64>, Convention),
}

/// The verdict of row `i` of `check_polygon_batch`.
fn check_row(rows: &Rows, friction: &Friction, i: usize, lambda: f64) -> Result<(bool, f64, bool)> {
    check_lambda(lambda).map_err(|e| Error::invalid(format!("lambda_[{i}]"), reason(e)))?;
    if let Friction::PerRow(mu, _) = friction {
        grasp2d::geometry::contact::half_angle(mu[i])
            .map_err(|e| Error::invalid(format!("mu[{i}]"), reason(e)))?;
    }
    let mut stack = [[0.0; 3]; STACK_WRENCHES];
    let mut heap: Vec<Wrench> = Vec::new();
    let mut len = 0;
    let mut own: Vec<Primitive>;
    for j in 0..rows.k {
        let (e, t) = rows.contact(i, j)?;
        let tau_n = e.tau_at(t);
        let prims = match friction {
            Friction::One(table) => &table[e.index],
            Friction::PerRow(mu, convention) => {
                own = edge_primitives(0, &e, rows.polygon.center_of_mass(), mu[i], *convention)?;
                &own
            }
        };
        for p in prims {
            let w = p.wrench(tau_n, lambda);
            if len < STACK_WRENCHES {
                stack[len] = w;
            } else {
                if heap.is_empty() {
                    heap.extend_from_slice(&stack);
                }
                heap.push(w);
            }
            len += 1;
        }
    }
    let w = if heap.is_empty() {
        &stack[..len]
    } else {
        &heap[..]
    };
    let v = verdict(w)?;
    Ok((v.force_closure, v.quality, v.uncertain))
}

fn reason(e: Error) -> String {
    match e {
        Error::InvalidInput { reason, .. } => reason,
        other => other.to_string(),
    }
}

/// n grasps on one polygon (with `holes`, a sequence of (m, 2) rings): `force_closure`,
/// `quality`, `uncertain` as `check` answers each, and `status` (int8: 0 answered, 2 a
/// contact, λ or μ refused) with `reason_rows` / `reasons`. `mu` is a number (checked once,
/// an error for the whole batch) or an (n,) float64 array (checked per row, `mu[i]`).
#[pyfunction]
#[pyo3(signature = (polygon, lambda_, edge = None, t = None, points = None, mu = None,
    center_of_mass = None, convention = "exact", snap_tolerance = None, holes = None))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn check_polygon_batch<'py>(
    py: Python<'py>,
    polygon: &Bound<'py, PyAny>,
    lambda_: &Bound<'py, PyAny>,
    edge: Option<&Bound<'py, PyAny>>,
    t: Option<&Bound<'py, PyAny>>,
    points: Option<&Bound<'py, PyAny>>,
    mu: Option<&Bound<'py, PyAny>>,
    center_of_mass: Option<[f64; 2]>,
    convention: &str,
    snap_tolerance: Option<f64>,
    holes: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let rows = read_rows(
        py,
        polygon,
        holes,
        center_of_mass,
        edge,
        t,
        points,
        snap_tolerance,
        None,
    )?;
    let n = rows.n;
    let lambda = per_row(py, "lambda_", lambda_, n)?;
    let convention = Convention::parse(convention, "convention").map_err(|e| to_py_err(py, e))?;
    let friction = match mu {
        None => Friction::One(
            edge_primitive_table(&rows, 0.0, convention).map_err(|e| to_py_err(py, e))?,
        ),
        Some(m) if m.cast::<PyArrayDyn<f64>>().is_ok() => {
            Friction::PerRow(per_row(py, "mu", m, n)?, convention)
        }
        Some(m) => {
            let mu: f64 = m.extract().map_err(|_| {
                invalid(
                    py,
                    "mu",
                    "must be a number or a float64 numpy array of shape (n,)",
                )
            })?;
            grasp2d::geometry::contact::half_angle(mu).map_err(|e| to_py_err(py, e))?;
            Friction::One(
                edge_primitive_table(&rows, mu, convention).map_err(|e| to_py_err(py, e))?,
            )
        }
    };
    let mut fc = vec_with_capacity::<bool>("force_closure", n)?;
    let mut q = vec_with_capacity::<f64>("quality", n)?;
    let mut unc = vec_with_capacity::<bool>("uncertain", n)?;
    let mut status = vec_with_capacity::<i8>("status", n)?;
    let mut reasons: Vec<(i64, String)> = Vec::new();
    for start in (0..n).step_by(CHUNK) {
        let (rows_ref, lambda_ref, friction_ref) = (&rows, &lambda, &friction);
        let answers: Vec<Result<(bool, f64, bool)>> = py.detach(move || {
            (start..(start + CHUNK).min(n))
                .into_par_iter()
                .map(|i| check_row(rows_ref, friction_ref, i, lambda_ref[i]))
                .collect()
        });
        for (i, a) in (start..).zip(answers) {
            match a {
                Ok((f, quality, u)) => {
                    fc.push(f);
                    q.push(quality);
                    unc.push(u);
                    status.push(STATUS_OK);
                }
                Err(e) => {
                    fc.push(false);
                    q.push(f64::NAN);
                    unc.push(false);
                    status.push(status_of(&e));
                    reasons.push((i as i64, e.to_string()));
                }
            }
        }
        py.check_signals()?;
    }
    let out = PyDict::new(py);
    out.set_item("force_closure", PyArray1::from_vec(py, fc))?;
    out.set_item("quality", PyArray1::from_vec(py, q))?;
    out.set_item("uncertain", PyArray1::from_vec(py, unc))?;
    out.set_item("status", PyArray1::from_vec(py, status))?;
    let (reason_rows, reasons): (Vec<i64>, Vec<String>) = reasons.into_iter().unzip();
    out.set_item("reason_rows", PyArray1::from_vec(py, reason_rows))?;
    out.set_item("reasons", reasons)?;
    Ok(out)
}

/// Row `i` of `fourth_finger_polygon_batch`: the problem and the fourth edge.
fn fourth_row(
    rows: &Rows,
    i: usize,
    fourth: i64,
    lambda: f64,
    margin: f64,
) -> Result<(Solution, Edge)> {
    let mut fingers = [Finger {
        alpha: 0.0,
        tau: 0.0,
    }; 3];
    for (j, f) in fingers.iter_mut().enumerate() {
        let (e, t) = rows.contact(i, j)?;
        *f = Finger::on_edge(&e, t);
    }
    let e4 = rows
        .polygon
        .edge_checked(fourth, &format!("fourth_edge[{i}]"))?;
    let mut p = Problem::on_edge(fingers, &e4);
    p.lambda = lambda;
    p.margin = margin;
    // The core names λ and the margin as the documents do; here they are the arrays' rows.
    let named = |e: Error, core: &str, arg: &str| match e {
        Error::InvalidInput { field, reason } if field == core => {
            Error::invalid(format!("{arg}[{i}]"), reason)
        }
        e => e,
    };
    ordered(format!("fourth_edge[{i}]"), p.tau_range)?;
    let s = fourth_finger::solve(&p)
        .map_err(|e| named(named(e, "lambda", "lambda_"), "margin", "margin"))?;
    Ok((s, e4))
}

/// n fourth-finger problems on one polygon (with `holes`, a sequence of (m, 2) rings): the
/// arrays of `fourth_finger_batch`, plus `t` (the optimum's parameter on the fourth edge, NaN
/// where infeasible) and `point` (n, 2).
#[pyfunction]
#[pyo3(signature = (polygon, fourth_edge, lambda_, margin, edge = None, t = None, points = None,
    center_of_mass = None, snap_tolerance = None, holes = None))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn fourth_finger_polygon_batch<'py>(
    py: Python<'py>,
    polygon: &Bound<'py, PyAny>,
    fourth_edge: &Bound<'py, PyAny>,
    lambda_: &Bound<'py, PyAny>,
    margin: &Bound<'py, PyAny>,
    edge: Option<&Bound<'py, PyAny>>,
    t: Option<&Bound<'py, PyAny>>,
    points: Option<&Bound<'py, PyAny>>,
    center_of_mass: Option<[f64; 2]>,
    snap_tolerance: Option<f64>,
    holes: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let rows = read_rows(
        py,
        polygon,
        holes,
        center_of_mass,
        edge,
        t,
        points,
        snap_tolerance,
        Some(3),
    )?;
    let n = rows.n;
    let (fourth, _) = flat::<i64>(py, "fourth_edge", fourth_edge, &[Some(n)], "int64")?;
    let lambda = per_row(py, "lambda_", lambda_, n)?;
    let margin = per_row(py, "margin", margin, n)?;
    let mut out = Outputs::new(n)?;
    let mut t_opt = vec_with_capacity::<f64>("t", n)?;
    let mut point = vec_with_capacity::<f64>("point", 2 * n)?;
    for start in (0..n).step_by(CHUNK) {
        let (rows_ref, f_ref, l_ref, m_ref) = (&rows, &fourth, &lambda, &margin);
        let answers: Vec<Result<(Solution, Edge)>> = py.detach(move || {
            (start..(start + CHUNK).min(n))
                .into_par_iter()
                .map(|i| fourth_row(rows_ref, i, f_ref[i], l_ref[i], m_ref[i]))
                .collect()
        });
        for (i, a) in (start..).zip(&answers) {
            match a {
                Ok((s, e4)) => {
                    out.push(s);
                    match s.tau_opt {
                        Some(tau) => {
                            t_opt.push(e4.t_at_tau(tau));
                            point.extend(e4.point_at_tau(tau));
                        }
                        None => {
                            t_opt.push(f64::NAN);
                            point.extend([f64::NAN; 2]);
                        }
                    }
                }
                Err(e) => {
                    out.push_error(i, e);
                    t_opt.push(f64::NAN);
                    point.extend([f64::NAN; 2]);
                }
            }
        }
        py.check_signals()?;
    }
    let dict = out.into_dict(py, n)?;
    dict.set_item("t", PyArray1::from_vec(py, t_opt))?;
    dict.set_item("point", PyArray1::from_vec(py, point).reshape([n, 2])?)?;
    Ok(dict)
}
