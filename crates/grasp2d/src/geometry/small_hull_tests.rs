//! The small hull's invariants (every point on or below every face, a closed surface,
//! Euler's count) on a cube with repeated and inner points and on thin sets; the filtered
//! side test never against the exact sign; flat and oversized sets left to the general path.

use super::*;

fn build(pts: &[Wrench]) -> Option<SmallHull<{ 2 * SMALL - 4 }>> {
    let mut hull = SmallHull::new();
    let columns = Columns::<SMALL>::of(pts)?;
    hull.build(pts, &columns).map(|()| hull)
}

/// Every point on or below every face, closed surface (each directed edge's twin
/// present), Euler's formula with the hull's vertices.
fn assert_valid(pts: &[Wrench]) {
    let hull = build(pts).expect("full-dimensional");
    let faces: Vec<Face> = hull.faces().collect();
    let mut edges = Vec::new();
    for f in &faces {
        for e in 0..3 {
            edges.push((f.v[e], f.v[(e + 1) % 3]));
        }
        let [a, b, c] = f.v.map(|i| pts[i as usize]);
        for &q in pts {
            assert!(orient(a, b, c, q) >= 0.0);
            assert_eq!(f.side(pts, q) > 0.0, orient(a, b, c, q) < 0.0);
        }
    }
    for &(s, t) in &edges {
        assert_eq!(edges.iter().filter(|&&e| e == (t, s)).count(), 1);
    }
    let mut verts: Vec<u8> = faces.iter().flat_map(|f| f.v).collect();
    verts.sort();
    verts.dedup();
    assert_eq!(verts.len() + faces.len(), edges.len() / 2 + 2);
}

#[test]
fn cube_with_repeats_and_inner_points() {
    let mut pts = Vec::new();
    for x in [-1.0, 1.0] {
        for y in [-1.0, 1.0] {
            for z in [-1.0, 1.0] {
                pts.push([x, y, z]);
            }
        }
    }
    pts.push([0.0, 0.0, 0.0]);
    pts.push([1.0, 1.0, 1.0]);
    pts.push([1.0, 0.0, 0.5]);
    assert_valid(&pts);
    // Every face on a face of the cube (a point on a square may be a vertex of its
    // triangulation, depending on the insertion order), and Euler's count 2V − 4.
    let hull = build(&pts).unwrap();
    let mut verts: Vec<u8> = hull.faces().flat_map(|f| f.v).collect();
    verts.sort();
    verts.dedup();
    assert_eq!(hull.faces().count(), 2 * verts.len() - 4);
    // The eight corners (one of the two copies of (1, 1, 1)), perhaps (1, 0, 0.5), never
    // the centre.
    assert!(verts.len() == 8 || verts.len() == 9, "{verts:?}");
    assert!(!verts.contains(&8));
    assert!(!(verts.contains(&7) && verts.contains(&9)));
    for f in hull.faces() {
        assert_eq!(f.n.iter().filter(|&&x| x == 0.0).count(), 2, "{f:?}");
    }
}

#[test]
fn flat_and_oversized_sets_are_left_to_the_general_path() {
    let sq = [
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0],
    ];
    assert!(build(&sq).is_none());
    assert!(build(&sq[..3]).is_none());
    let many: Vec<Wrench> = (0..=SMALL).map(|i| [i as f64 / 40.0, 0.1, 0.2]).collect();
    assert!(build(&many).is_none());
}

#[test]
fn the_filter_never_contradicts_the_exact_sign() {
    // Nearly coplanar quadruples of the scaled box (coordinates in (−2, 2)), the query
    // point within 10⁻ᵏ of the face's plane: where |s| exceeds the bound, its sign is
    // orient3d's; and the bound does decide most of the far ones.
    let mut seed = 0x0dd_ba11_u64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0
    };
    let (mut decided, mut far) = (0, 0);
    for case in 0..200_000 {
        let pts: Vec<Wrench> = (0..3).map(|_| [next(), next(), next() * 1e-3]).collect();
        let f = Face::new(&pts, [0, 1, 2]);
        let h = 10f64.powi(-(case % 18)) * next() * 0.5;
        let (x, y) = (next() * 0.999, next() * 0.999);
        // On the plane through the three points at (x, y), then lifted by h.
        let [a, b, c] = [pts[0], pts[1], pts[2]];
        let det = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        if det.abs() < 1e-3 {
            continue;
        }
        let l1 = ((x - a[0]) * (c[1] - a[1]) - (y - a[1]) * (c[0] - a[0])) / det;
        let l2 = ((b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0])) / det;
        let z = a[2] + l1 * (b[2] - a[2]) + l2 * (c[2] - a[2]) + h;
        let p = [x, y, z.clamp(-1.999, 1.999)];
        let s = f.value(p);
        let exact = -orient(a, b, c, p);
        if s.abs() > f.error(&pts) {
            assert_eq!(s > 0.0, exact > 0.0, "{pts:?} {p:?}");
            assert!(exact != 0.0);
            decided += 1;
        }
        far += usize::from(h.abs() > 1e-6);
    }
    assert!(decided >= far, "{decided} {far}");
}

#[test]
fn thin_sets_stay_valid() {
    let mut seed = 0x1234_5678_u64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    for case in 0..400 {
        let delta = 10f64.powi(-(case % 17));
        let n = 5 + case as usize % 20;
        let pts: Vec<Wrench> = (0..n).map(|_| [next(), next(), delta * next()]).collect();
        assert_valid(&pts);
    }
}
