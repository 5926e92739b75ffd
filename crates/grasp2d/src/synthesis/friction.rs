//! Boxes of two to four friction contacts (docs/synthesis.md, "With friction"): each contact is
//! its two primitive wrenches ([`crate::geometry::contact`], the physical convention), whose
//! torques are affine in the contact's normal torque τ_n. A box of τ_n's is evaluated at its
//! centre (Q of the 2k primitives, the lower bound) and bounded by the support function along
//! the hull's facet normals there (the upper bound).

use crate::error::Result;
use crate::fourth_finger::force_space::{normalized, q_f_sorted};
use crate::geometry::contact::{edge_primitives, Convention, Primitive};
use crate::geometry::polygon::Edge;
use crate::geometry::wrench::Wrench;
use crate::metrics::exact_small::fast_verdict_normals_and_faces;
use crate::metrics::quality::{quality, quality_and_normals};
use crate::synthesis::antipodal::Pair;
use crate::synthesis::bound::cap_of_q_f;
use crate::synthesis::facets;
use crate::synthesis::hierarchy::Leaf;
use crate::synthesis::problem::{Contact, Grasp};
use crate::synthesis::queue::{BoxSearch, Incumbents, Node};
use crate::tolerances::BOUND_SLACK;

/// Most grasps one [`Friction::ascend`] tries.
const ASCENT_STEPS: usize = 400;

/// A usable edge with its two primitives (right, left).
pub(crate) struct FrictionEdge {
    pub edge: Edge,
    pub prims: [Primitive; 2],
    /// (cos θ, sin θ) of each primitive.
    pub dirs: [[f64; 2]; 2],
    /// θ of each primitive in [0, 2π).
    angles: [f64; 2],
    /// The contact's normal-torque interval with the margin kept.
    pub room: [f64; 2],
}

impl FrictionEdge {
    /// The primitives of a contact on `edge` with friction `mu` about `center`; `room`: its
    /// normal-torque interval with the margin kept.
    pub fn new(edge: Edge, center: [f64; 2], mu: f64, room: [f64; 2]) -> Result<Self> {
        let p = edge_primitives(0, &edge, center, mu, Convention::Exact)?;
        let prims = [p[0], p[1]];
        Ok(FrictionEdge {
            edge,
            prims,
            dirs: prims.map(|p| [p.theta.cos(), p.theta.sin()]),
            angles: prims.map(|p| normalized(p.theta)),
            room,
        })
    }
}

/// The usable edges, the edge sets of `fingers` edges and the incumbents.
pub(crate) struct Friction {
    pub edges: Vec<FrictionEdge>,
    /// Edge indices (into `edges`), non-decreasing; the first `fingers` are used.
    pub sets: Vec<[u32; 4]>,
    pub fingers: usize,
    pub lambda: f64,
    pub found: Incumbents,
    /// Skip the hull of a box that the last box's normals already bound to the incumbent
    /// (only when one grasp is asked).
    pub skip_dominated: bool,
    /// The Q at the centre of the box evaluated last (0 when its hull was skipped).
    last: f64,
    /// Scratch: the wrenches of the box being evaluated, the facet normals of the last
    /// hull built.
    wrenches: Vec<Wrench>,
    normals: Vec<Wrench>,
    /// Scratch: the vertex triples of those facets (empty when the general hull built them).
    faces: Vec<[u8; 3]>,
}

/// Q_f of the primitive force directions of the edge set `set` (edge indices), inflated by
/// [`BOUND_SLACK`]: the cap of its boxes (Lemma 1 of paper 000 holds for any number of
/// wrenches: Q ≤ Q_f). [`q_f_sorted`] of the normalised angles, sorted on a stack array.
pub(crate) fn q_f_cap(edges: &[FrictionEdge], set: &[u32]) -> f64 {
    let mut a = [0.0_f64; 8];
    let mut n = 0;
    for &e in set {
        for &x in &edges[e as usize].angles {
            // Insertion sort: at most eight angles.
            let mut i = n;
            while i > 0 && a[i - 1] > x {
                a[i] = a[i - 1];
                i -= 1;
            }
            a[i] = x;
            n += 1;
        }
    }
    cap_of_q_f(q_f_sorted(&a[..n]))
}

/// Whether no placement of contacts on `set` (edge indices) with normal torques in
/// `[lo, hi]` is force closure, by the torque balance of their primitive wrenches
/// ([`crate::synthesis::balance::cannot_balance_any`]; a primitive's torque a·τ_n + b is
/// monotone in τ_n).
pub(crate) fn unbalanced(
    edges: &[FrictionEdge],
    set: &[u32],
    lo: &[f64; 4],
    hi: &[f64; 4],
) -> bool {
    let mut f = [[0.0; 2]; 8];
    let mut tmin = [0.0; 8];
    let mut tmax = [0.0; 8];
    let mut n = 0;
    for (i, &e) in set.iter().enumerate() {
        let fe = &edges[e as usize];
        for (p, d) in fe.prims.iter().zip(&fe.dirs) {
            let (a, b) = (p.torque(lo[i]), p.torque(hi[i]));
            f[n] = *d;
            tmin[n] = a.min(b);
            tmax[n] = a.max(b);
            n += 1;
        }
    }
    crate::synthesis::balance::cannot_balance_any(&f[..n], &tmin[..n], &tmax[..n])
}

impl Friction {
    pub fn new(edges: Vec<FrictionEdge>, sets: Vec<[u32; 4]>, fingers: usize, lambda: f64) -> Self {
        let n = sets.len();
        Friction {
            edges,
            sets,
            fingers,
            lambda,
            found: Incumbents::new(n),
            skip_dominated: false,
            last: 0.0,
            wrenches: Vec::with_capacity(8),
            normals: Vec::with_capacity(16),
            faces: Vec::with_capacity(16),
        }
    }

    fn fill_wrenches(&self, set: u32, tau: &[f64; 4], out: &mut Vec<Wrench>) {
        out.clear();
        let s = self.sets[set as usize];
        for i in 0..self.fingers {
            let fe = &self.edges[s[i] as usize];
            for (p, d) in fe.prims.iter().zip(&fe.dirs) {
                // Primitive::wrench's values, with the direction's cos and sin kept.
                out.push([d[0], d[1], self.lambda * p.torque(tau[i])]);
            }
        }
    }

    /// The grasp at normal torques `tau` of edge set `set`.
    pub fn grasp(&self, set: u32, tau: [f64; 4]) -> Result<Grasp> {
        let s = self.sets[set as usize];
        let contacts = (0..self.fingers)
            .map(|i| {
                let e = &self.edges[s[i] as usize].edge;
                let t = e.t_at_tau(tau[i]).clamp(0.0, 1.0);
                Contact {
                    edge: e.index,
                    t,
                    tau: tau[i],
                    point: e.point_at(t),
                    // On the polygon's edge: search::on_polygon.
                    reachable: false,
                }
            })
            .collect();
        let mut wrenches = Vec::with_capacity(2 * self.fingers);
        self.fill_wrenches(set, &tau, &mut wrenches);
        Ok(Grasp {
            quality: quality(&wrenches)?,
            // The search's answer sets these (search::answer).
            upper_bound: 0.0,
            certified: false,
            contacts,
            wrenches,
        })
    }
}

impl BoxSearch for Friction {
    fn dims(&self) -> usize {
        self.fingers
    }

    fn edge_set(&self, set: u32) -> [u32; 4] {
        self.sets[set as usize]
    }

    fn best(&self) -> f64 {
        self.found.best
    }

    fn threshold(&self) -> f64 {
        self.found.threshold()
    }

    fn incumbents(&self) -> &Incumbents {
        &self.found
    }

    fn last_quality(&self) -> f64 {
        self.last
    }

    fn evaluate(&mut self, set: u32, lo: [f64; 4], hi: [f64; 4], cap: f64) -> Result<f64> {
        let centre: [f64; 4] = std::array::from_fn(|i| 0.5 * (lo[i] + hi[i]));
        let half: [f64; 4] = std::array::from_fn(|i| 0.5 * (hi[i] - lo[i]));
        let mut normals = std::mem::take(&mut self.normals);
        // Any unit vectors bound Q over the box (docs/synthesis.md): first those of the box
        // evaluated last (most often this box's sibling). When they already bring the bound
        // to the incumbent the queue drops the box, so its hull is not built (one grasp
        // asked only: with top k the centre's Q also feeds the other edge sets' grasps).
        self.last = 0.0;
        // Two contacts: the face bound, exact across a pinch's ridge, and the grasp where its
        // relaxation is largest (docs/synthesis.md, "Two friction contacts").
        let face =
            (self.fingers == 2).then(|| self.pair(set).bound([lo[0], lo[1]], [hi[0], hi[1]]));
        let before = self
            .support_bound(set, &centre, &half, &normals, cap)
            .min(face.map_or(f64::INFINITY, |f| f.bound));
        if self.skip_dominated && before <= self.found.best {
            self.normals = normals;
            return Ok(before);
        }
        let at = match face.and_then(|f| f.argmax) {
            Some([a, b]) => [a, b, centre[2], centre[3]],
            None => centre,
        };
        let mut w = std::mem::take(&mut self.wrenches);
        self.fill_wrenches(set, &at, &mut w);
        normals.clear();
        let mut faces = std::mem::take(&mut self.faces);
        faces.clear();
        // The small exact hull first (stack arrays, filtered predicates); the general hull
        // when it cannot decide (the origin near ∂P1, a flat set).
        let q = match fast_verdict_normals_and_faces(&w, &mut normals, &mut faces) {
            Some(v) => v.quality,
            None => {
                normals.clear();
                faces.clear();
                quality_and_normals(&w, &mut normals)?
            }
        };
        // A grasp kept is kept with `quality`'s Q, the one the answer reports (the small
        // hull's is within 10⁻¹¹ of it).
        if q > 0.0 && self.found.improves(set, q) {
            // One grasp asked: a set's grasp far below the incumbent only ranks the sets, and
            // the small hull's Q does (no set can overtake the incumbent by its 10⁻¹¹).
            let q = if self.skip_dominated && q < self.found.best * (1.0 - 1e-9) {
                q
            } else {
                quality(&w)?
            };
            if q > 0.0 {
                if q > self.found.best {
                    // A new incumbent: climbed to the nearest local optimum first (a higher
                    // incumbent prunes more and stops the search sooner).
                    let (tau, q) = self.ascend(set, at, q, &mut w)?;
                    self.found.record(set, tau, q);
                    self.fill_wrenches(set, &at, &mut w);
                } else {
                    self.found.record(set, at, q);
                }
            }
        }
        self.wrenches = w;
        self.last = q;
        let mut after = self
            .support_bound(set, &centre, &half, &normals, cap)
            .min(before);
        // Three or four contacts: the facet bound when the support bound keeps the box
        // (docs/synthesis.md, "The facet bound").
        if self.fingers >= 3 && after > self.found.threshold() && !faces.is_empty() {
            let t0 = if q > 0.0 { q } else { after };
            after = after.min(self.facet_bound(set, &centre, &half, &faces, t0));
        }
        self.normals = normals;
        self.faces = faces;
        Ok(after)
    }
}

impl Friction {
    /// A pattern search from the grasp `tau` of `set` (Q `q`) within the contacts' rooms:
    /// each torque moved by ± a step while that raises Q, the step halved when neither does,
    /// from 1/16 of the widest room down to 10⁻⁹ of it, at most [`ASCENT_STEPS`] grasps
    /// tried. The grasp reached and its Q (`quality`'s), at least `q`'s.
    fn ascend(
        &self,
        set: u32,
        mut tau: [f64; 4],
        mut q: f64,
        w: &mut Vec<Wrench>,
    ) -> Result<([f64; 4], f64)> {
        let s = self.sets[set as usize];
        let rooms: [[f64; 2]; 4] = s.map(|e| self.edges[e as usize].room);
        let widest = (0..self.fingers).fold(0.0_f64, |m, i| m.max(rooms[i][1] - rooms[i][0]));
        let mut step = widest / 16.0;
        let mut tried = 0;
        let fast = |w: &[Wrench]| match crate::metrics::exact_small::fast_verdict(w) {
            Some(v) => Ok(v.quality),
            None => quality(w),
        };
        while step > 1e-9 * widest && tried < ASCENT_STEPS {
            let mut moved = false;
            for i in 0..self.fingers {
                for dir in [1.0, -1.0] {
                    let mut t = tau;
                    t[i] = (t[i] + dir * step).clamp(rooms[i][0], rooms[i][1]);
                    if t[i] == tau[i] {
                        continue;
                    }
                    tried += 1;
                    self.fill_wrenches(set, &t, w);
                    let qt = fast(w)?;
                    if qt > q {
                        (tau, q, moved) = (t, qt, true);
                    }
                }
            }
            if !moved {
                step *= 0.5;
            }
        }
        self.fill_wrenches(set, &tau, w);
        let exact = quality(w)?;
        Ok((tau, exact))
    }

    /// [`facets::facet_bound`] over the box `centre ± half` of `set`, with the facets `faces`
    /// of the hull at the centre.
    fn facet_bound(
        &self,
        set: u32,
        centre: &[f64; 4],
        half: &[f64; 4],
        faces: &[[u8; 3]],
        t0: f64,
    ) -> f64 {
        let s = self.sets[set as usize];
        let mut prims = [facets::Prim {
            f: [0.0; 2],
            z: 0.0,
            dz: 0.0,
            contact: 0,
        }; 8];
        let mut n = 0;
        for (i, &e) in s.iter().enumerate().take(self.fingers) {
            let fe = &self.edges[e as usize];
            for (p, d) in fe.prims.iter().zip(&fe.dirs) {
                prims[n] = facets::Prim {
                    f: *d,
                    z: self.lambda * p.torque(centre[i]),
                    dz: self.lambda * p.scale,
                    contact: i,
                };
                n += 1;
            }
        }
        // The padding coordinates of fewer than four contacts are not torques of the grasp.
        let half: [f64; 4] = std::array::from_fn(|i| if i < self.fingers { half[i] } else { 0.0 });
        facets::facet_bound(&prims[..n], &half, faces, t0)
    }

    /// The four primitive wrenches of a two-finger edge set.
    fn pair(&self, set: u32) -> Pair {
        let s = self.sets[set as usize];
        let (e0, e1) = (&self.edges[s[0] as usize], &self.edges[s[1] as usize]);
        Pair::new([&e0.prims, &e1.prims], [&e0.dirs, &e1.dirs], self.lambda)
    }

    /// The support bound over the box `centre ± half` of edge set `set` along `normals`
    /// (unit vectors), never below 0, inflated by [`BOUND_SLACK`], capped by `cap`: ⟨u, ω⟩
    /// of a primitive with torque a·τ_n + b is affine in τ_n with slope λ·a·u_z, so its
    /// maximum over the box is at the centre plus λ·a·|u_z|·h (docs/synthesis.md). No
    /// normals: `cap`.
    fn support_bound(
        &self,
        set: u32,
        centre: &[f64; 4],
        half: &[f64; 4],
        normals: &[Wrench],
        cap: f64,
    ) -> f64 {
        if normals.is_empty() {
            return cap;
        }
        let s = self.sets[set as usize];
        let lambda = self.lambda;
        // Per primitive: its force and λ·torque at the centre ± λ·a·h (the side each normal's
        // u_z picks: u_z·z + |u_z|·a·h = u_z·(z ± a·h)), in fixed arrays of eight. Padding
        // (three contacts) adds a value ≤ 0 for every normal, which the bound's max(0, ·)
        // absorbs.
        let mut fx = [0.0; 8];
        let mut fy = [0.0; 8];
        let mut up = [-1e300; 8];
        let mut down = [1e300; 8];
        let mut n = 0;
        let mut scale = 0.0_f64;
        for (i, &e) in s.iter().enumerate().take(self.fingers) {
            let fe = &self.edges[e as usize];
            for (p, d) in fe.prims.iter().zip(&fe.dirs) {
                let t = p.torque(centre[i]);
                let (z, zh) = (lambda * t, lambda * p.scale * half[i]);
                fx[n] = d[0];
                fy[n] = d[1];
                up[n] = z + zh;
                down[n] = z - zh;
                scale = scale.max(t.abs() + p.scale * half[i]);
                n += 1;
            }
        }
        let mut b = f64::INFINITY;
        for u in normals {
            let zs = if u[2] >= 0.0 { &up } else { &down };
            let mut m = f64::NEG_INFINITY;
            for j in 0..8 {
                let v = u[0] * fx[j] + u[1] * fy[j] + u[2] * zs[j];
                m = if v > m { v } else { m };
            }
            b = b.min(m);
        }
        let scale = 1.0 + lambda * scale;
        (b.max(0.0) + BOUND_SLACK * scale).min(cap)
    }
}

impl crate::synthesis::hierarchy::Leaves for Friction {
    fn fingers(&self) -> usize {
        self.fingers
    }

    fn lambda(&self) -> f64 {
        self.lambda
    }

    fn add_set(&mut self, s: [u32; 4]) -> Result<Leaf> {
        let k = self.fingers;
        let qf = q_f_cap(&self.edges, &s[..k]);
        if qf <= 0.0 {
            return Ok(Leaf::NoSpan);
        }
        let lo = s.map(|e| self.edges[e as usize].room[0]);
        let hi = s.map(|e| self.edges[e as usize].room[1]);
        if unbalanced(&self.edges, &s[..k], &lo, &hi) {
            return Ok(Leaf::Unbalanced);
        }
        let set = u32::try_from(self.sets.len())
            .map_err(|_| crate::error::Error::invalid("polygon", "too many edge sets to search"))?;
        self.sets.push(s);
        self.found
            .push_set(s.map(|e| self.edges[e as usize].edge.index));
        Ok(Leaf::Root(Node {
            ub: qf,
            set,
            lo,
            hi,
            fresh: true,
            depth: 0,
            lower: 0.0,
            arcs: false,
        }))
    }

    fn set_normals(&self, s: [u32; 4], out: &mut Vec<Wrench>) -> Result<()> {
        let mut w = Vec::with_capacity(8);
        for &e in &s[..self.fingers] {
            let fe = &self.edges[e as usize];
            let tau = 0.5 * (fe.room[0] + fe.room[1]);
            for (p, d) in fe.prims.iter().zip(&fe.dirs) {
                w.push([d[0], d[1], self.lambda * p.torque(tau)]);
            }
        }
        quality_and_normals(&w, out)?;
        Ok(())
    }

    fn try_corners(&mut self, set: u32) -> Result<()> {
        let k = self.fingers;
        let s = self.sets[set as usize];
        let rooms: [[f64; 2]; 4] = s.map(|e| self.edges[e as usize].room);
        let mut w = Vec::with_capacity(8);
        let mut best: Option<([f64; 4], f64)> = None;
        for mask in 0..(1u32 << k) {
            let tau: [f64; 4] = std::array::from_fn(|i| {
                if i < k {
                    rooms[i][((mask >> i) & 1) as usize]
                } else {
                    0.0
                }
            });
            self.fill_wrenches(set, &tau, &mut w);
            let q = quality(&w)?;
            if q > 0.0 && best.is_none_or(|b| q > b.1) {
                best = Some((tau, q));
            }
        }
        if let Some((tau, q)) = best {
            let (tau, q) = if q > self.found.best {
                self.ascend(set, tau, q, &mut w)?
            } else {
                (tau, q)
            };
            self.found.record(set, tau, q);
        }
        Ok(())
    }

    fn sample(&self, s: [u32; 4], at: [f64; 4]) -> Result<f64> {
        let mut w = Vec::with_capacity(8);
        for (i, &e) in s.iter().enumerate().take(self.fingers) {
            let fe = &self.edges[e as usize];
            let tau = fe.room[0] + at[i] * (fe.room[1] - fe.room[0]);
            for (p, d) in fe.prims.iter().zip(&fe.dirs) {
                w.push([d[0], d[1], self.lambda * p.torque(tau)]);
            }
        }
        // A ranking only: a failed hull ranks last.
        Ok(match crate::metrics::exact_small::fast_verdict(&w) {
            Some(v) => v.quality,
            None => quality(&w).unwrap_or(0.0),
        })
    }

    fn try_grasp(&mut self, set: u32, at: [f64; 4]) -> Result<()> {
        let s = self.sets[set as usize];
        let tau: [f64; 4] = std::array::from_fn(|i| {
            let r = self.edges[s[i] as usize].room;
            r[0] + at[i] * (r[1] - r[0])
        });
        let mut w = Vec::with_capacity(8);
        self.fill_wrenches(set, &tau, &mut w);
        let q = quality(&w)?;
        if q > 0.0 {
            let (tau, q) = if q > self.found.best {
                self.ascend(set, tau, q, &mut w)?
            } else {
                (tau, q)
            };
            self.found.record(set, tau, q);
        }
        Ok(())
    }

    fn best_normals(&self, out: &mut Vec<Wrench>) -> Result<()> {
        if let Some((set, tau)) = self.found.best_at {
            let mut w = Vec::with_capacity(8);
            self.fill_wrenches(set, &tau, &mut w);
            quality_and_normals(&w, out)?;
        }
        Ok(())
    }
}
