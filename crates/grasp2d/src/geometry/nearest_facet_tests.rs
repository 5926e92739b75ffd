//! The search's two claims checked with the exact predicate on every point and against the
//! general exact path (`metrics::exact::decide`, a whole Quickhull): the face it ends at is a
//! facet of the hull (no point strictly above its plane), with the origin strictly below and
//! at the hull's Q (`Inside`), or on or above (`Outside`, and the set is not force closure).
//! On the bench's grasps, thin sets, lattice sets with exact zeros and repeated points.

use super::*;
use crate::geometry::hull::orient;
use crate::metrics::exact::{decide, exact_plane_distance};
use crate::test_rng::symmetric as rng;

/// Run the search on `pts` (coordinates below 2 in magnitude, as the caller scales them) and
/// check what it claims; `true` when it answered.
fn check(pts: &[Wrench], what: &str) -> bool {
    let columns = Columns::<32>::of(pts).unwrap();
    let mut hull = SmallHull::<60>::new();
    let Some(found) = nearest_facet(&mut hull, pts, &columns) else {
        return false;
    };
    let (Nearest::Inside(f) | Nearest::Outside(f)) = found;
    let [a, b, c] = hull.face(f).v.map(|i| pts[usize::from(i)]);
    // A facet: every point on or below its plane (orient ≥ 0 is "not above", exactly).
    for (j, &p) in pts.iter().enumerate() {
        assert!(
            orient(a, b, c, p) >= 0.0,
            "{what}: point {j} above the face: {pts:?}"
        );
    }
    let exact = decide(pts).unwrap();
    let origin = orient(a, b, c, [0.0; 3]);
    match found {
        Nearest::Inside(_) => {
            assert!(origin > 0.0, "{what}: the origin not strictly below");
            assert!(exact.force_closure, "{what}: {pts:?}");
            let d = exact_plane_distance(a, b, c);
            assert!(
                (d - exact.quality).abs() <= 1e-12 * exact.quality,
                "{what}: distance {d} against Q {}",
                exact.quality
            );
        }
        Nearest::Outside(_) => {
            assert!(origin <= 0.0, "{what}: the origin strictly below");
            assert!(!exact.force_closure, "{what}: {pts:?}");
        }
    }
    true
}

#[test]
fn the_benchs_grasps() {
    let mut next = rng(0x6e65_6172);
    let (mut answered, mut total) = (0, 0);
    for k in [5, 6, 8, 12, 16, 24, 32] {
        for case in 0..400 {
            let (dx, dy) = (0.5 * next(), 0.5 * next());
            let pts: Vec<Wrench> = (0..k).map(|_| [next() + dx, next() + dy, next()]).collect();
            answered += usize::from(check(&pts, &format!("k {k} case {case}")));
            total += 1;
        }
    }
    // The search stops short only on flat starts and capacity: almost never here.
    assert!(answered * 100 >= total * 99, "{answered} of {total}");
}

/// Points within δ of a plane at distance h from the origin: faces nearly coplanar, the
/// support query's values within the filter of zero, the origin near a facet.
#[test]
fn thin_sets_near_the_origin() {
    let mut next = rng(0x7468_696e);
    let mut answered = 0;
    for case in 0..2000 {
        let delta = [1e-2, 1e-6, 1e-10, 1e-14, 1e-16][case % 5];
        let h = [0.0, delta, -delta, 0.3][(case / 5) % 4];
        let k = 5 + case % 12;
        let mut pts: Vec<Wrench> = (0..k)
            .map(|_| [next(), next(), h + delta * next()])
            .collect();
        // One point off the slab on either side for some sets, so that the hull is not flat
        // and the origin may be inside.
        if case % 3 != 0 {
            pts.push([0.1 * next(), 0.1 * next(), -1.0]);
        }
        if case % 3 == 2 {
            pts.push([0.1 * next(), 0.1 * next(), 1.0]);
        }
        answered += usize::from(check(&pts, &format!("thin case {case} δ={delta:e}")));
    }
    assert!(answered > 1000, "{answered}");
}

/// Lattice points: exact zeros of every predicate, coplanar faces, repeated points, the
/// origin on facets and edges.
#[test]
fn lattice_sets_and_repeats() {
    let mut next = rng(0x6c61_7474);
    let mut answered = 0;
    for case in 0..2000 {
        let k = 5 + case % 20;
        let shift = if case % 4 == 0 { 0.5 } else { 0.0 };
        let pts: Vec<Wrench> = (0..k)
            .map(|_| std::array::from_fn(|_| ((next() * 2.5).round() + shift) * 0.5))
            .collect();
        answered += usize::from(check(&pts, &format!("lattice case {case}")));
    }
    assert!(answered > 1000, "{answered}");
}
