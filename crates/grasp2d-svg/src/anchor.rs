//! The file's own vertex order for the answer's rings, where it has one.
//!
//! The boolean operations return rings that start anywhere, turn one fixed way and lose
//! the collinear vertices; the edge numbers of every answer follow the rings' vertex order,
//! so a drawing of one closed path should keep the order it was drawn in. A ring of the
//! answer is replaced by a ring of the file (flattened) when that ring traces the same
//! boundary: every vertex of the answer's ring is one of its vertices (within `eps`), and
//! each of its other vertices lies straight between its neighbours (a vertex on an edge,
//! which the cleaning merges later, never a spike).

use std::collections::HashMap;

type Ring = Vec<[f64; 2]>;

fn area(r: &[[f64; 2]]) -> f64 {
    let n = r.len();
    (0..n)
        .map(|i| r[i][0] * r[(i + 1) % n][1] - r[i][1] * r[(i + 1) % n][0])
        .sum::<f64>()
        / 2.0
}

fn bbox(r: &[[f64; 2]]) -> [f64; 4] {
    r.iter().fold(
        [
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        ],
        |b, p| {
            [
                b[0].min(p[0]),
                b[1].min(p[1]),
                b[2].max(p[0]),
                b[3].max(p[1]),
            ]
        },
    )
}

/// Does the file's ring `input` trace the boundary `ring` (see the module documentation)?
fn traces(input: &[[f64; 2]], ring: &[[f64; 2]], eps: f64) -> bool {
    let cell = |p: &[f64; 2]| ((p[0] / eps).floor() as i64, (p[1] / eps).floor() as i64);
    let mut grid: HashMap<(i64, i64), Vec<usize>> = HashMap::new();
    for (i, p) in input.iter().enumerate() {
        grid.entry(cell(p)).or_default().push(i);
    }
    let mut matched = vec![false; input.len()];
    for q in ring {
        let (cx, cy) = cell(q);
        let mut found = false;
        for dx in -1..=1 {
            for dy in -1..=1 {
                for &i in grid.get(&(cx + dx, cy + dy)).map_or(&[][..], Vec::as_slice) {
                    let p = input[i];
                    if (p[0] - q[0]).hypot(p[1] - q[1]) <= eps {
                        matched[i] = true;
                        found = true;
                    }
                }
            }
        }
        if !found {
            return false;
        }
    }
    let n = input.len();
    (0..n).all(|i| {
        if matched[i] {
            return true;
        }
        let (a, p, b) = (input[(i + n - 1) % n], input[i], input[(i + 1) % n]);
        let (u, v) = ([p[0] - a[0], p[1] - a[1]], [b[0] - p[0], b[1] - p[1]]);
        let cross = u[0] * v[1] - u[1] * v[0];
        let dot = u[0] * v[0] + u[1] * v[1];
        dot > 0.0 && cross.abs() <= eps * (u[0].hypot(u[1]) + v[0].hypot(v[1]))
    })
}

/// `ring` as the file drew it when one of `inputs` traces it, else as it is.
pub(crate) fn anchored(ring: Ring, inputs: &[Ring], eps: f64) -> Ring {
    let (a, b) = (area(&ring).abs(), bbox(&ring));
    let close = |x: f64, y: f64| (x - y).abs() <= eps;
    for input in inputs {
        if input.len() < ring.len() || !close(area(input).abs() / a.max(f64::MIN_POSITIVE), 1.0) {
            continue;
        }
        let c = bbox(input);
        if (0..4).all(|k| close(b[k], c[k])) && traces(input, &ring, eps) {
            let mut out = input.clone();
            if out.len() > 1 && out.first() == out.last() {
                out.pop();
            }
            return out;
        }
    }
    ring
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_the_drawn_order_only_for_the_same_boundary() {
        let drawn = vec![
            [0.0, 0.0],
            [0.0, 10.0],
            [5.0, 10.0],
            [10.0, 10.0],
            [10.0, 0.0],
        ];
        // The same square, counter-clockwise from another corner, without (5, 10).
        let out = vec![[10.0, 10.0], [0.0, 10.0], [0.0, 0.0], [10.0, 0.0]];
        assert_eq!(
            anchored(out.clone(), std::slice::from_ref(&drawn), 1e-9),
            drawn
        );
        // A spike is not on the boundary: not the same ring.
        let spiked = vec![
            [0.0, 0.0],
            [0.0, 10.0],
            [5.0, 10.0],
            [5.0, 12.0],
            [5.0, 10.0],
            [10.0, 10.0],
            [10.0, 0.0],
        ];
        assert_eq!(anchored(out.clone(), &[spiked], 1e-9), out);
        // Another square: not it.
        let other = vec![[0.0, 0.0], [0.0, 10.0], [10.0, 10.0], [10.0, 1.0]];
        assert_eq!(anchored(out.clone(), &[other], 1e-9), out);
    }
}
