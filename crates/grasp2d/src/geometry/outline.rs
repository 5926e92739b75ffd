//! Cleaning an outline before it becomes a [`Polygon`]: what real data brings and
//! [`Polygon::new`] refuses, made into a polygon, with the map back to the input vertices.
//!
//! [`clean`] does, in order:
//! 1. drop a vertex that repeats the one before it (within 1e-12 × the extent, as
//!    [`Polygon::new`] counts repeats), cyclically: the closing repeat of a ring (shapely's
//!    `exterior.coords`, WKT, GeoJSON, matplotlib's `to_polygons()`) and zero-length edges;
//! 2. merge collinear edges: a vertex where the boundary goes straight on
//!    (|sin(turn)| ≤ [`COLLINEAR_MERGE`], the two edges pointing the same way) is dropped. A
//!    folded-back vertex (a spike: the boundary turns by π) is not merged; [`Polygon::new`]
//!    refuses it;
//! 3. when `simplify` = tol > 0, Douglas–Peucker on the closed ring: every dropped vertex
//!    is within tol of the edge that replaces it (the result may self-intersect when tol is
//!    large against the object's features; [`Polygon::new`] then says which edges cross);
//!    then step 2 again.
//!
//! The kept vertices keep the input's order and orientation; the first kept vertex is the
//! first input vertex that is kept. [`Cleaned::kept`] says which input vertex each polygon
//! vertex is; [`Cleaned::edge_inputs`] lists the input vertices lying along each polygon edge.

use crate::error::{finite, non_negative, Error, Result};
use crate::geometry::point::{cross, norm, sub, Point};
use crate::geometry::polygon::Polygon;
use crate::tolerances::COLLINEAR_MERGE;

/// An outline after [`clean`]: the vertices to build the polygon from, and where they came from.
#[derive(Debug, Clone, PartialEq)]
pub struct Cleaned {
    /// The cleaned vertices, in the input's order.
    pub vertices: Vec<Point>,
    /// For each cleaned vertex, the index of the input vertex it is.
    pub kept: Vec<usize>,
    /// Number of input vertices.
    pub input_len: usize,
    /// For each input vertex dropped as a repeat, the input vertex it repeats.
    repeat_of: Vec<Option<usize>>,
}

impl Cleaned {
    /// Build the polygon (validated by [`Polygon::new`]).
    ///
    /// ```
    /// let c = grasp2d::geometry::outline::clean(&[[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]], None)?;
    /// assert_eq!(c.polygon(Some([0.2, 0.2]))?.center_of_mass(), [0.2, 0.2]);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn polygon(&self, center_of_mass: Option<Point>) -> Result<Polygon> {
        Polygon::new(self.vertices.clone(), center_of_mass)
    }

    /// For each input vertex, the cleaned vertex it became: itself when kept, the kept vertex
    /// it repeats when dropped as a repeat, `None` when merged or simplified away (it then
    /// lies along an edge: see [`Cleaned::edge_inputs`]).
    ///
    /// ```
    /// let c = grasp2d::geometry::outline::clean(&[[0.0, 0.0], [0.5, 0.0], [1.0, 0.0], [0.0, 1.0]], None)?;
    /// // The collinear middle point is merged away: it maps to no vertex.
    /// assert_eq!(c.vertex_map().iter().filter(|v| v.is_none()).count(), 1);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn vertex_map(&self) -> Vec<Option<usize>> {
        let mut map = vec![None; self.input_len];
        for (k, &i) in self.kept.iter().enumerate() {
            map[i] = Some(k);
        }
        for (i, r) in self.repeat_of.iter().enumerate() {
            if let Some(j) = *r {
                map[i] = map[j];
            }
        }
        map
    }

    /// For each cleaned edge `k`, the input vertices from the one it starts at to the one it
    /// ends at, inclusive, in order (cyclically).
    ///
    /// ```
    /// let c = grasp2d::geometry::outline::clean(&[[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]], None)?;
    /// assert_eq!(c.edge_inputs().len(), 3);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn edge_inputs(&self) -> Vec<Vec<usize>> {
        let m = self.kept.len();
        (0..m)
            .map(|k| {
                let (start, end) = (self.kept[k], self.kept[(k + 1) % m]);
                let mut run = vec![start];
                let mut i = start;
                loop {
                    i = (i + 1) % self.input_len;
                    run.push(i);
                    if i == end {
                        break;
                    }
                }
                run
            })
            .collect()
    }
}

/// Clean `input` (see the module docs); `simplify` is the Douglas–Peucker tolerance in
/// length units (`None` or 0: no simplification). Errors name `polygon[i]` for a
/// non-finite coordinate and `simplify` for a bad tolerance; what is left is checked by
/// [`Polygon::new`] (fewer than 3 vertices, crossings, zero area, …).
///
/// ```
/// use grasp2d::geometry::outline::clean;
/// // A square traced with a repeated closing vertex and a point in the middle of a side.
/// let c = clean(&[[0.0, 0.0], [0.5, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]], None)?;
/// let square = c.polygon(None)?;
/// assert_eq!(square.len(), 4);
/// assert!((square.area() - 1.0).abs() < 1e-12);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn clean(input: &[Point], simplify: Option<f64>) -> Result<Cleaned> {
    for (i, v) in input.iter().enumerate() {
        finite(format!("polygon[{i}][0]"), v[0])?;
        finite(format!("polygon[{i}][1]"), v[1])?;
    }
    if let Some(tol) = simplify {
        finite("simplify", non_negative("simplify", tol)?)?;
    }
    let n = input.len();
    let (mut lo, mut hi) = ([f64::MAX; 2], [f64::MIN; 2]);
    for v in input {
        for a in 0..2 {
            lo[a] = lo[a].min(v[a]);
            hi[a] = hi[a].max(v[a]);
        }
    }
    let extent = (hi[0] - lo[0]).max(hi[1] - lo[1]);
    if n < 3 || !extent.is_finite() || extent <= 0.0 {
        // Polygon::new says what is wrong.
        return Ok(Cleaned {
            vertices: input.to_vec(),
            kept: (0..n).collect(),
            input_len: n,
            repeat_of: vec![None; n],
        });
    }
    let len_tol = extent * 1e-12;
    let same =
        |a: Point, b: Point| (a[0] - b[0]).abs() <= len_tol && (a[1] - b[1]).abs() <= len_tol;
    // 1. Repeats of the previous kept vertex, then of the first at the end.
    let mut kept: Vec<usize> = Vec::with_capacity(n);
    let mut repeat_of = vec![None; n];
    for i in 0..n {
        match kept.last() {
            Some(&j) if same(input[j], input[i]) => repeat_of[i] = Some(j),
            _ => kept.push(i),
        }
    }
    while kept.len() > 1 && same(input[kept[kept.len() - 1]], input[kept[0]]) {
        let last = kept.pop().unwrap_or(0);
        for r in repeat_of.iter_mut().filter(|r| **r == Some(last)) {
            *r = Some(kept[0]);
        }
        repeat_of[last] = Some(kept[0]);
    }
    // 2. Collinear merging.
    kept = merge_collinear(input, kept);
    // 3. Douglas–Peucker.
    if let Some(tol) = simplify.filter(|&t| t > 0.0) {
        let before = kept.len();
        kept = merge_collinear(input, douglas_peucker(input, &kept, tol));
        if kept.len() < 3 && before >= 3 {
            return Err(Error::invalid(
                "simplify",
                format!(
                    "{tol} leaves {} vertices of {before}, fewer than a polygon's 3: use a smaller tolerance",
                    kept.len()
                ),
            ));
        }
    }
    Ok(Cleaned {
        vertices: kept.iter().map(|&i| input[i]).collect(),
        kept,
        input_len: n,
        repeat_of,
    })
}

/// Whether the boundary goes straight on at `cur` (between `prev` and `next`).
fn straight(prev: Point, cur: Point, next: Point) -> bool {
    let (a, b) = (sub(cur, prev), sub(next, cur));
    let dot = a[0] * b[0] + a[1] * b[1];
    dot > 0.0 && cross(a, b).abs() <= COLLINEAR_MERGE * norm(a) * norm(b)
}

/// Drop the straight-on vertices of the cyclic list `kept` (indices into `v`).
fn merge_collinear(v: &[Point], kept: Vec<usize>) -> Vec<usize> {
    let m = kept.len();
    if m < 3 {
        return kept;
    }
    let at = |k: usize| v[kept[k % m]];
    // Start at a corner (a vertex that is not straight on): it stays one, since dropping a
    // straight-on neighbour leaves the direction of its edge unchanged.
    let Some(first) = (0..m).find(|&k| !straight(at(k + m - 1), at(k), at(k + 1))) else {
        return kept; // every vertex straight on: no area, Polygon::new says so
    };
    let mut out = vec![first];
    for step in 1..m {
        let k = first + step;
        let last = v[kept[*out.last().unwrap_or(&first) % m]];
        if !straight(last, at(k), at(k + 1)) {
            out.push(k % m);
        }
    }
    // Back in input order, from the first kept input vertex.
    let mut idx: Vec<usize> = out.into_iter().map(|k| kept[k]).collect();
    idx.sort_unstable();
    idx
}

/// Distance from `p` to the segment `a`–`b`.
fn segment_distance(p: Point, a: Point, b: Point) -> f64 {
    let d = sub(b, a);
    let len2 = d[0] * d[0] + d[1] * d[1];
    let w = sub(p, a);
    let t = if len2 > 0.0 {
        ((w[0] * d[0] + w[1] * d[1]) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    norm(sub(p, [a[0] + t * d[0], a[1] + t * d[1]]))
}

/// Douglas–Peucker on the closed ring `kept`: split at the first vertex and the vertex
/// farthest from it, simplify the two chains, keep every vertex that some chain needs.
fn douglas_peucker(v: &[Point], kept: &[usize], tol: f64) -> Vec<usize> {
    let m = kept.len();
    if m <= 3 {
        return kept.to_vec();
    }
    let p0 = v[kept[0]];
    let far = (1..m)
        .max_by(|&a, &b| norm(sub(v[kept[a]], p0)).total_cmp(&norm(sub(v[kept[b]], p0))))
        .unwrap_or(m / 2);
    let mut keep = vec![false; m + 1];
    keep[0] = true;
    keep[far] = true;
    keep[m] = true;
    // Chains over positions 0..=m (position m is position 0 again); an explicit stack.
    let pos = |k: usize| v[kept[k % m]];
    let mut stack = vec![(0, far), (far, m)];
    while let Some((a, b)) = stack.pop() {
        if b <= a + 1 {
            continue;
        }
        let (pa, pb) = (pos(a), pos(b));
        let (mut worst, mut at) = (-1.0, a);
        for k in a + 1..b {
            let d = segment_distance(pos(k), pa, pb);
            if d > worst {
                worst = d;
                at = k;
            }
        }
        if worst > tol {
            keep[at] = true;
            stack.push((a, at));
            stack.push((at, b));
        }
    }
    (0..m).filter(|&k| keep[k]).map(|k| kept[k]).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closing_repeats_and_collinear_vertices_go() {
        // A square given as a closed ring, with a collinear vertex on edge 1 and a repeat.
        let v = [
            [0.0, 0.0],
            [1.0, 0.0],
            [1.0, 0.5],
            [1.0, 1.0],
            [1.0, 1.0],
            [0.0, 1.0],
            [0.0, 0.0],
        ];
        let c = clean(&v, None).unwrap();
        assert_eq!(
            c.vertices,
            vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]
        );
        assert_eq!(c.kept, vec![0, 1, 3, 5]);
        assert_eq!(
            c.vertex_map(),
            vec![Some(0), Some(1), None, Some(2), Some(2), Some(3), Some(0)]
        );
        assert_eq!(
            c.edge_inputs(),
            vec![vec![0, 1], vec![1, 2, 3], vec![3, 4, 5], vec![5, 6, 0]]
        );
        assert!(c.polygon(None).is_ok());
    }

    #[test]
    fn a_collinear_first_vertex_is_merged_too() {
        let v = [[0.5, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]];
        let c = clean(&v, None).unwrap();
        assert_eq!(c.kept, vec![1, 2, 3, 4]);
        assert_eq!(c.edge_inputs()[3], vec![4, 0, 1]);
    }

    #[test]
    fn a_spike_is_left_for_polygon_new_to_refuse() {
        let v = [[0.0, 0.0], [2.0, 0.0], [1.0, 0.0], [1.0, 1.0]];
        let c = clean(&v, None).unwrap();
        assert_eq!(c.kept.len(), 4);
        assert!(c.polygon(None).is_err());
    }

    #[test]
    fn douglas_peucker_keeps_vertices_beyond_the_tolerance() {
        // A square with a bump of 0.01 on its bottom edge.
        let v = [[0.0, 0.0], [0.5, -0.01], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        assert_eq!(clean(&v, Some(0.02)).unwrap().kept, vec![0, 2, 3, 4]);
        assert_eq!(clean(&v, Some(0.005)).unwrap().kept, vec![0, 1, 2, 3, 4]);
        assert!(clean(&v, Some(-1.0))
            .unwrap_err()
            .to_string()
            .starts_with("simplify"));
        // Every dropped vertex within the tolerance of the polygon that replaces it.
        let ring: Vec<Point> = (0..200)
            .map(|i| {
                let a = i as f64 * std::f64::consts::TAU / 200.0;
                let r = 1.0 + 0.05 * (7.0 * a).sin();
                [r * a.cos(), r * a.sin()]
            })
            .collect();
        let c = clean(&ring, Some(0.01)).unwrap();
        assert!(c.kept.len() < 100, "{}", c.kept.len());
        let poly = c.polygon(None).unwrap();
        for p in &ring {
            let (_, _, d) = poly.nearest_edge(*p);
            assert!(d <= 0.01 + 1e-12, "{d}");
        }
    }

    #[test]
    fn non_finite_input_names_the_vertex() {
        let v = [[0.0, 0.0], [1.0, f64::NAN], [0.0, 1.0]];
        assert!(clean(&v, None)
            .unwrap_err()
            .to_string()
            .starts_with("polygon[1][1]"));
    }
}
