//! The exact convex hull of a few wrenches (at most [`SMALL`]) on fixed-size arrays, with
//! filtered orientation tests: the fast path of `check_batch`
//! ([`crate::metrics::exact_small`]).
//!
//! # Why a second hull
//!
//! [`crate::geometry::hull`] is general (hundreds of points, outside sets, an edge map) and
//! every predicate is a call to `robust::orient3d`. For a grasp of 4–16 wrenches most of its
//! time went to that bookkeeping and to the predicates' set-up, not to deciding anything.
//! Here the hull is built incrementally (each point tested against every face, the visible
//! faces replaced by a cone over their horizon) on arrays of the stack, and each face keeps
//! its plane in floating point so that a test is one subtraction and one dot product.
//!
//! # Start and order
//!
//! The first tetrahedron is four far-apart points: for 9 or more points four of the six
//! axis extremes (from the survey of `geometry::columns`, one vector pass: the two
//! ends of the longest coordinate extent, the candidate farthest from their line, the
//! candidate farthest from the plane of the three); for 5–8 points, or when those four coincide or are coplanar while the set may
//! not be, the argmax choice among all points. A point on or below its four faces is
//! inside the hull (four tests). The others are added farthest first, ranked by their
//! largest filtered value over the four faces: far points are likely hull vertices, and
//! once they are in, fewer faces are made only to be replaced (for 16 points of the bench's
//! cube, about 36 faces made for the 20 of the hull, against 42 in index order, close to
//! the 35 of Quickhull's farthest-point rule). The start and the order only change the
//! speed and, on flat facets, the triangulation: a point on a facet may become a vertex of
//! it. The decision and the facets' planes are the same. `geometry::nearest_facet`
//! grows the same tetrahedron toward the origin's nearest facet instead, with `SmallHull::add`
//! one point at a time.
//!
//! # Exactness: a semi-static filter
//!
//! For a face `a, b, c` let û = fl(b − a), v̂ = fl(c − a), n̂ = fl(û × v̂), ô = fl(n̂·a) and
//! P̂ = Σᵢ (|ûⱼ v̂ₖ| + |ûₖ v̂ⱼ|) (n̂ and ô computed once per face, P̂ when needed). The sign
//! wanted is that of
//! T = (u × v)·(p − a) (exact), which is −orient(a, b, c, p); the test computes
//! s = fl(fl(n̂·p) − ô). In the standard model (u = 2⁻⁵³, γₖ = ku/(1 − ku), no underflow):
//! |n̂ᵢ − nᵢ| ≤ γ₄ Pᵢ (two differences, a product, the subtraction), so n̂·(p − a) is within
//! γ₄ Σ Pᵢ|pᵢ − aᵢ| of T; each dot product is within γ₃ Σ |n̂ᵢ||xᵢ| of its value and the final
//! subtraction adds u|s|. The points have every coordinate below 2 in magnitude (scaled by a
//! power of two), so |pᵢ − aᵢ| < 4, |pᵢ| + |aᵢ| < 4 and |T| ≤ 4P, and in all
//! |s − T| ≤ (16 + 12 + 4)u · P̂ (1 + O(u)) < `FILTER` · P̂ = 40u · P̂ for every query point:
//! above that the sign of s is T's. Below it the test is `robust::orient3d` (Shewchuk's
//! adaptive, exact predicate). Every |ûᵢ|, |v̂ᵢ| is at most 4, so P̂ ≤ 96 for every face:
//! `FILTER` · 96 ≈ 4.3·10⁻¹³ is a static bound, tried first (faces store no bound; a face's
//! own P̂ is computed only for a test within it, and for Q on the hull's last faces). No product underflows because the caller keeps every nonzero
//! coordinate above 2⁻¹⁹⁰ (else it takes the general path), so the smallest product of three
//! differences of such doubles is above 2⁻⁷⁵⁰, a normal number.
//!
//! With exact signs the surface stays a closed, consistently oriented triangulation of a
//! 2-sphere after every step (coplanar faces have one exact plane, so a point sees all of a
//! flat facet or none of it), hence at most 2V − 4 ≤ 2·[`SMALL`] − 4 faces.

use crate::geometry::columns::Columns;
use crate::geometry::hull::orient;
use crate::geometry::wrench::{cross3 as cross, dot3 as dot, sub3 as sub, Wrench};
use wide::f64x4;

/// Largest number of points the small hull takes (more go to [`crate::geometry::hull`]).
pub const SMALL: usize = 32;

/// 40u (u = 2⁻⁵³): the filter's error bound per unit of P̂ (module docs: 32u would do, the
/// margin covers the rounding of P̂ and of the bound itself).
pub(crate) const FILTER: f64 = 40.0 * f64::EPSILON / 2.0;

/// The filter's bound for every face at once: each difference of two coordinates below 2 in
/// magnitude is at most 4 (rounded too), so P̂ ≤ 6 · 4 · 4 = 96 and `FILTER` · 96 bounds the
/// error of s for any face and any point of the scaled box (module docs). A test whose |s|
/// exceeds it needs no per-face bound; below it the face's own bound `FILTER` · P̂, then
/// `orient3d`.
pub(crate) const STATIC: f64 = FILTER * PERMANENT_MAX;

/// The largest P̂ of a face of the scaled box (6 · 4 · 4).
pub(crate) const PERMANENT_MAX: f64 = 96.0;

/// A face, counter-clockwise seen from outside, with its plane in floating point.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Face {
    /// Vertex indices into the points; the first is the base `a` of the plane's arithmetic.
    pub(crate) v: [u8; 3],
    /// n̂ = fl((b − a) × (c − a)), pointing outwards.
    pub(crate) n: Wrench,
    /// ô = fl(n̂·a), the plane's offset: det[a b c] to within [`Self::error`].
    off: f64,
}

impl Face {
    /// The face `v` of the points `a, b, c` (= the points `v` names).
    #[inline]
    fn of(v: [u8; 3], a: Wrench, b: Wrench, c: Wrench) -> Face {
        let n = cross(sub(b, a), sub(c, a));
        Face {
            v,
            n,
            off: dot(n, a),
        }
    }

    fn new(pts: &[Wrench], v: [u8; 3]) -> Face {
        // (Indexing, not `v.map`: the array map was left a call in the hot loop.)
        Face::of(
            v,
            pts[v[0] as usize],
            pts[v[1] as usize],
            pts[v[2] as usize],
        )
    }

    /// ô, the plane's offset.
    #[inline]
    pub(crate) fn plane_offset(&self) -> f64 {
        self.off
    }

    /// The filtered value s (module docs): its sign is exact when |s| > [`Self::error`].
    #[inline]
    pub(crate) fn value(&self, p: Wrench) -> f64 {
        dot(self.n, p) - self.off
    }

    /// The exact −orient(a, b, c, p) (approximate magnitude).
    fn exact(&self, pts: &[Wrench], p: Wrench) -> f64 {
        let v = self.v;
        let (a, b, c) = (pts[v[0] as usize], pts[v[1] as usize], pts[v[2] as usize]);
        -orient(a, b, c, p)
    }

    /// s when its sign is certain, else the exact −orient(a, b, c, p): positive exactly when
    /// `p` is strictly above (outside) the face's plane.
    #[inline]
    pub(crate) fn side(&self, pts: &[Wrench], p: Wrench) -> f64 {
        let s = self.value(p);
        self.certain(pts, s).unwrap_or_else(|| self.exact(pts, p))
    }

    /// `s` (this face's filtered value at some point) when its sign is certain: |s| above
    /// [`STATIC`], else above the face's own bound.
    #[inline]
    fn certain(&self, pts: &[Wrench], s: f64) -> Option<f64> {
        (s.abs() > STATIC || s.abs() > self.error(pts)).then_some(s)
    }

    /// ô = det[a b c] up to the filter's error ([`Self::error`]), and its exact sign when
    /// that error cannot decide it: positive exactly when the origin is strictly below.
    pub(crate) fn origin_det(&self, pts: &[Wrench]) -> f64 {
        // s at the origin is (n̂·0) − ô = −ô exactly: −side(origin) without the dot product.
        self.certain(pts, self.off)
            .unwrap_or_else(|| -self.exact(pts, [0.0; 3]))
    }

    /// The filter's bound on the error of s (and of ô) for any point of the scaled box.
    pub(crate) fn error(&self, pts: &[Wrench]) -> f64 {
        FILTER * self.permanent(pts)
    }

    /// P̂ = Σᵢ (|ûⱼ v̂ₖ| + |ûₖ v̂ⱼ|), the size of the terms of n̂ (module docs), from the
    /// same rounded differences as n̂. Computed when asked (most tests are decided by
    /// [`STATIC`], and only the hull's last faces need it for Q), not for every face made.
    #[inline]
    pub(crate) fn permanent(&self, pts: &[Wrench]) -> f64 {
        let v = self.v;
        let a = pts[v[0] as usize];
        let u = sub(pts[v[1] as usize], a);
        let w = sub(pts[v[2] as usize], a);
        (u[1] * w[2]).abs()
            + (u[2] * w[1]).abs()
            + (u[2] * w[0]).abs()
            + (u[0] * w[2]).abs()
            + (u[0] * w[1]).abs()
            + (u[1] * w[0]).abs()
    }
}

/// The hull surface of at most `CAP / 2 + 2` points (a triangulated sphere on V vertices has
/// 2V − 4 faces): the caller picks the capacity for its number of points, so a grasp of four
/// wrenches clears four faces, not sixty (`CAP` a multiple of four, at most 60). The faces are
/// stored by field (one array per coordinate of the planes), so that the visibility test of
/// a point against every face is one loop over contiguous numbers, four faces at a time.
pub(crate) struct SmallHull<const CAP: usize> {
    v: [[u8; 3]; CAP],
    nx: [f64; CAP],
    ny: [f64; CAP],
    nz: [f64; CAP],
    off: [f64; CAP],
    /// ô|ô|/|n̂|², the origin's signed squared distance below the face (float): kept so that
    /// the faces' distances are compared without a division each time they are scanned.
    distance2: [f64; CAP],
    len: usize,
}

/// Four points far apart in floating point, the start of the hull (the choice only affects
/// speed: that they span is decided exactly by [`SmallHull::build`]): the point of largest
/// first coordinate, the point farthest from it, the point farthest from their line, the
/// point farthest from the plane of the three. `None` when two of them coincide (the points
/// may be collinear or coplanar: the caller decides those on the general path).
fn simplex(pts: &[Wrench]) -> Option<[u8; 4]> {
    if pts.len() == 4 {
        return Some([0, 1, 2, 3]);
    }
    fn argmax(pts: &[Wrench], f: impl Fn(Wrench) -> f64) -> usize {
        let mut best = (0, f64::NEG_INFINITY);
        for (i, &p) in pts.iter().enumerate() {
            let x = f(p);
            if x > best.1 {
                best = (i, x);
            }
        }
        best.0
    }
    let i0 = argmax(pts, |p| p[0]);
    let p0 = pts[i0];
    let i1 = argmax(pts, |p| {
        let d = sub(p, p0);
        dot(d, d)
    });
    let d01 = sub(pts[i1], p0);
    let i2 = argmax(pts, |p| {
        let c = cross(d01, sub(p, p0));
        dot(c, c)
    });
    let n = cross(d01, sub(pts[i2], p0));
    let i3 = argmax(pts, |p| dot(n, sub(p, p0)).abs());
    let s = [i0, i1, i2, i3];
    let distinct = (0..4).all(|i| (i + 1..4).all(|j| s[i] != s[j]));
    distinct.then_some(s.map(|i| i as u8))
}

/// The exact side of `s[3]` from the face `s[0], s[1], s[2]`: 0 when the four are coplanar.
fn tetrahedron_side(pts: &[Wrench], s: [u8; 4]) -> f64 {
    Face::new(pts, [s[0], s[1], s[2]]).side(pts, pts[usize::from(s[3])])
}

/// The set bits of a mask, lowest first.
fn bits(mut mask: u64) -> impl Iterator<Item = usize> {
    std::iter::from_fn(move || {
        (mask != 0).then(|| {
            let b = mask.trailing_zeros() as usize;
            mask &= mask - 1;
            b
        })
    })
}

impl<const CAP: usize> SmallHull<CAP> {
    /// An empty surface.
    pub(crate) fn new() -> Self {
        SmallHull {
            v: [[0; 3]; CAP],
            nx: [0.0; CAP],
            ny: [0.0; CAP],
            nz: [0.0; CAP],
            off: [0.0; CAP],
            distance2: [0.0; CAP],
            len: 0,
        }
    }

    /// Face `f`.
    fn get(&self, f: usize) -> Face {
        Face {
            v: self.v[f],
            n: [self.nx[f], self.ny[f], self.nz[f]],
            off: self.off[f],
        }
    }

    /// Store `face` as face `f`.
    fn set(&mut self, f: usize, face: Face) {
        self.v[f] = face.v;
        self.nx[f] = face.n[0];
        self.ny[f] = face.n[1];
        self.nz[f] = face.n[2];
        self.off[f] = face.off;
        self.distance2[f] = face.off * face.off.abs() / dot(face.n, face.n);
    }

    /// Face `from` moved to slot `to`.
    fn relocate(&mut self, from: usize, to: usize) {
        self.v[to] = self.v[from];
        self.nx[to] = self.nx[from];
        self.ny[to] = self.ny[from];
        self.nz[to] = self.nz[from];
        self.off[to] = self.off[from];
        self.distance2[to] = self.distance2[from];
    }

    /// Each face's ô|ô|/|n̂|² (the origin's signed squared distance below its plane, in
    /// floating point; 0/0 is NaN for a face of zero float normal), one entry per face.
    pub(crate) fn distances2(&self) -> &[f64] {
        &self.distance2[..self.len]
    }

    /// The first tetrahedron (faces 0–3) of 4 to [`SMALL`] points (module docs, "Start and
    /// order"), and its corners in the order its faces name them: `[a, b, c, d]` with faces
    /// abc, bad, cbd, acd. `None` when the points may be coplanar or there are too many (or
    /// `CAP` is not a multiple of four up to 60).
    #[inline]
    pub(crate) fn start<const N: usize>(
        &mut self,
        pts: &[Wrench],
        columns: &Columns<N>,
    ) -> Option<[u8; 4]> {
        if pts.len() < 4 || pts.len() > SMALL || !(4..=60).contains(&CAP) || !CAP.is_multiple_of(4)
        {
            return None;
        }
        // The start: four axis extremes, else (two coincide, or the four are coplanar
        // though the set may not be) the slower choice among all points.
        let mut start = match pts.len() {
            4 => Some([0, 1, 2, 3]),
            5..=8 => simplex(pts),
            _ => columns.axis_extremes(),
        };
        let mut side = start.map_or(0.0, |s| tetrahedron_side(pts, s));
        if side == 0.0 {
            start = simplex(pts);
            side = start.map_or(0.0, |s| tetrahedron_side(pts, s));
        }
        let [a, b, c, d] = start?;
        // The first face's side of the fourth point, exact: zero when the four are coplanar;
        // its sign orients the tetrahedron, whose other faces follow (each directed edge once).
        if side == 0.0 {
            return None;
        }
        let (b, c) = if side > 0.0 { (c, b) } else { (b, c) };
        let tetrahedron = [
            Face::new(pts, [a, b, c]),
            Face::new(pts, [b, a, d]),
            Face::new(pts, [c, b, d]),
            Face::new(pts, [a, c, d]),
        ];
        for (f, face) in tetrahedron.into_iter().enumerate() {
            self.set(f, face);
        }
        self.len = 4;
        Some([a, b, c, d])
    }

    /// Build the hull of 4 to `CAP / 2 + 2` points (each coordinate below 2 in magnitude and
    /// nonzero ones above 2⁻¹⁹⁰, module docs) in place; `None` when the points may be coplanar
    /// or there are too many — the general path decides those.
    pub(crate) fn build<const N: usize>(
        &mut self,
        pts: &[Wrench],
        columns: &Columns<N>,
    ) -> Option<()> {
        // Room for the whole hull (2V − 4 faces), checked here: a polytope grown toward one
        // facet (geometry::nearest_facet) may live in less, and stops when `add` finds none.
        if 2 * pts.len() > CAP + 4 {
            return None;
        }
        let [a, b, c, d] = self.start(pts, columns)?;
        let tetrahedron = [self.get(0), self.get(1), self.get(2), self.get(3)];
        let hull = self;
        // A point on or below the four faces of the first tetrahedron is inside the hull:
        // four tests instead of one per face, all before the hull grows. The others are
        // added farthest first (by their largest filtered value s over the four faces, which
        // is |n| times the distance): far points are likely vertices of the hull, and once
        // they are in, fewer of the nearer ones see a face and fewer faces are made only to
        // be replaced (about 36 instead of 42 for 16 points in a cube). The order only
        // affects speed.
        let corners = 1u64 << a | 1 << b | 1 << c | 1 << d;
        // The other points' indices (compacted without a branch per point).
        let mut others = [0u8; SMALL];
        let mut m = 0;
        for i in 0..pts.len() {
            others[m] = i as u8;
            m += usize::from(corners & (1 << i) == 0);
        }
        // Keys: s as the key's high bits, the index in the low byte (a nonnegative double's
        // bits order as the double, so the keys compare as the values s, ties broken by the
        // index; as doubles they compare with SSE2).
        let mut keys = [0.0f64; SMALL];
        let mut outside = 0;
        for &i in &others[..m] {
            let p = pts[usize::from(i)];
            // The filter on all four first (no branch per face); exactly only if undecided.
            let (mut above, mut unsure, mut far) = (false, false, 0.0_f64);
            for f in &tetrahedron {
                let s = f.value(p);
                above |= s > STATIC;
                unsure |= s.abs() <= STATIC;
                far = if s > far { s } else { far };
            }
            if unsure && !above {
                above = tetrahedron.iter().any(|f| f.side(pts, p) > 0.0);
            }
            keys[outside] = f64::from_bits((far.to_bits() & !0xff) | u64::from(i));
            outside += usize::from(above);
        }
        // Farthest first: each key's rank is the number of larger keys (all distinct); no
        // sort, whose branches on these random keys cost more than the counting.
        let keys = &keys[..outside];
        let mut order = [0u8; SMALL];
        for &key in keys {
            let rank = keys.iter().filter(|&&other| other > key).count();
            order[rank] = key.to_bits() as u8;
        }
        for &i in &order[..outside] {
            hull.add(pts, i, pts[usize::from(i)])?;
        }
        Some(())
    }

    /// Add point `i` (= `p`): nothing when it is inside or on the hull, else the faces it
    /// sees are replaced by the cone from it over their horizon. `None` only if the capacity
    /// were exceeded (impossible with exact signs, module docs).
    pub(crate) fn add(&mut self, pts: &[Wrench], i: u8, p: Wrench) -> Option<()> {
        // Bit f of `maybe`: face f may see p, s ≥ −STATIC (s as in Face::value): it does when
        // s > STATIC, else its own bound or the exact test decides. One comparison with a
        // constant per face in the loop over all faces (at most 60); the few maybe-faces
        // (three or four of twenty) afterwards.
        let n = self.len;
        let (nx, ny, nz, off) = (&self.nx[..n], &self.ny[..n], &self.nz[..n], &self.off[..n]);
        let value = |f: usize| (nx[f] * p[0] + ny[f] * p[1] + nz[f] * p[2]) - off[f];
        // Four faces at a time (the slots past the last face hold old planes: masked off).
        let [px, py, pz, floor] = [p[0], p[1], p[2], -STATIC].map(f64x4::splat);
        let mut maybe = 0u64;
        for q in 0..n.div_ceil(4) {
            let at =
                |a: &[f64; CAP]| f64x4::new([a[4 * q], a[4 * q + 1], a[4 * q + 2], a[4 * q + 3]]);
            let s = at(&self.nx) * px + at(&self.ny) * py + at(&self.nz) * pz - at(&self.off);
            maybe |= u64::from(s.simd_ge(floor).to_bitmask()) << (4 * q);
        }
        maybe &= (1u64 << n) - 1;
        let mut visible = 0u64;
        for f in bits(maybe) {
            if value(f) > STATIC || self.get(f).side(pts, p) > 0.0 {
                visible |= 1 << f;
            }
        }
        if visible == 0 {
            return Some(());
        }
        // out[s] has bit t for each edge (s, t) of a visible face, into[t] bit s: the horizon
        // edges out of s are those whose twin (t, s) is on no visible face, out[s] & !into[s].
        let mut out = [0u32; SMALL];
        let mut into = [0u32; SMALL];
        let mut touched = 0u32;
        // slots: the visible faces, lowest first (where the cone goes, below).
        let (mut slots, mut v) = ([0u8; 64], 0);
        for f in bits(visible) {
            slots[v] = f as u8;
            v += 1;
            let [a, b, c] = [self.v[f][0], self.v[f][1], self.v[f][2]].map(usize::from);
            out[a] |= 1 << b;
            out[b] |= 1 << c;
            out[c] |= 1 << a;
            into[b] |= 1 << a;
            into[c] |= 1 << b;
            into[a] |= 1 << c;
            touched |= 1 << a | 1 << b | 1 << c;
        }
        let mut horizon = [[0u8; 2]; SMALL];
        let mut h = 0;
        for s in bits(u64::from(touched)) {
            for t in bits(u64::from(out[s] & !into[s])) {
                *horizon.get_mut(h)? = [s as u8, t as u8];
                h += 1;
            }
        }
        // The cone goes into the visible faces' slots (lowest first), then after the last
        // face. Slots left over are
        // filled from the end, the highest first (so the face moved is never one).
        let len = self.len;
        if len + h > CAP + v {
            return None;
        }
        let into_slots = h.min(v);
        for (&[s, t], &f) in horizon[..into_slots].iter().zip(&slots) {
            // (i, s, t): the same orientation as (s, t, i), the new point the base.
            let face = Face::of([i, s, t], p, pts[usize::from(s)], pts[usize::from(t)]);
            self.set(usize::from(f), face);
        }
        for (f, &[s, t]) in (len..).zip(&horizon[into_slots..h]) {
            let face = Face::of([i, s, t], p, pts[usize::from(s)], pts[usize::from(t)]);
            self.set(f, face);
        }
        self.len = len + h.saturating_sub(v);
        let mut free = 0u64;
        for &f in &slots[h.min(v)..v] {
            free |= 1 << f;
        }
        while free != 0 {
            let hole = 63 - free.leading_zeros() as usize;
            free &= !(1 << hole);
            self.len -= 1;
            self.relocate(self.len, hole);
        }
        Some(())
    }

    /// The faces' planes by field: n̂'s three coordinates and ô, one entry per face.
    pub(crate) fn planes(&self) -> [&[f64]; 4] {
        let n = self.len;
        [&self.nx[..n], &self.ny[..n], &self.nz[..n], &self.off[..n]]
    }

    /// [`Self::planes`] as whole arrays, for passes four faces at a time: the entries from
    /// the second value (the number of faces) on are old planes, to be masked off.
    pub(crate) fn plane_arrays(&self) -> ([&[f64; CAP]; 4], usize) {
        ([&self.nx, &self.ny, &self.nz, &self.off], self.len)
    }

    /// Face `f` (of `0..self.planes()[0].len()`).
    pub(crate) fn face(&self, f: usize) -> Face {
        self.get(f)
    }

    /// The faces, counter-clockwise seen from outside.
    pub(crate) fn faces(&self) -> impl Iterator<Item = Face> + '_ {
        (0..self.len).map(|f| self.get(f))
    }
}

#[cfg(test)]
#[path = "small_hull_tests.rs"]
mod tests;
