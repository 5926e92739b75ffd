//! Decomposition of an N-contact grasp into non-redundant grasps (paper 001, section 4).
//!
//! Every contact contributes primitive wrenches ([`crate::geometry::contact::Primitive`]: one for a
//! frictionless contact, two for a friction contact) whose torques are affine in that contact's
//! normal torque τ_n. As in the paper, the primitive wrenches are first taken as independent:
//!
//! 1. for each pair (j, k) of primitive wrenches (O(N²) pairs), take their nominal ranges as
//!    Limited and collect, in O(N), the other wrenches whose forces lie in the closed cone of
//!    −f_j and −f_k — the ones with Infinite nominal ranges ([`crate::regions::nominal::cone_position`],
//!    Fig. 2);
//! 2. with fewer than two such wrenches the pair is rejected (2.1); otherwise each couple
//!    (h, i) of them forms, with j and k, a non-redundant grasp (2.2);
//! 3. its condition is δ = β_{j,h}τ_j + β_{k,h}τ_k − τ_h, ε = β_{j,i}τ_j + β_{k,i}τ_k − τ_i
//!    (eq. 18–19), force closure iff sign(δ) ≠ sign(ε) (eq. 17);
//! 4. substituting τ = a·τ_n + b (eq. 6–7, 21–22) makes δ and ε affine in the normal torques,
//!    one variable per contact; the two primitive wrenches of one contact share it.
//!
//! The classification costs O(N³). With parallel edges one set of four wrenches can arise from
//! several pairs (Proposition 1's special cases); it is kept once. Note that the *number* of
//! non-redundant grasps can itself grow as N⁴ (a constant fraction of all 4-subsets), which
//! bounds any method that lists them.
//!
//! Every 4-subset whose forces positively span the plane is found ([`spanning_subsets`] is the
//! brute-force check used by the tests). In degenerate configurations (e.g. two collinear
//! opposite forces through the centre of mass) an N-contact grasp can be force-closure while no
//! 4-subset is; [`crate::metrics::closure::closure_lp`] decides those exactly.

use crate::error::{finite_lazy, Error, Result};
use crate::fourth_finger::force_space::largest_gap;
use crate::geometry::contact::Primitive;
use crate::regions::nominal::{self, ConePosition};
use smallvec::SmallVec;
use std::collections::BTreeSet;

/// Contacts whose per-contact values an answer stores inline (no heap allocation): a grasp
/// involves at most four contacts, and problems of up to four contacts (the paper's example has
/// three) keep every per-contact vector of their answers inline.
pub const INLINE_CONTACTS: usize = 4;

/// A short list of per-contact values ([`Affine::coef`], [`crate::regions::GraspRegions`]'s
/// `contacts` and `regions`): a [`SmallVec`] that holds up to [`INLINE_CONTACTS`] values inline
/// and moves to the heap beyond; it derefs to a slice (index, iterate, `len`, `contains`) and
/// prints (`{:?}`) as a list.
pub type PerContact<T> = SmallVec<[T; INLINE_CONTACTS]>;

/// Largest number of primitive wrenches accepted (64 friction contacts).
pub const MAX_PRIMITIVES: usize = 128;

/// An affine function of the contacts' normal torques: Σ `coef[c]`·`τ_n[c]` + constant.
#[derive(Debug, Clone, PartialEq)]
pub struct Affine {
    /// One coefficient per contact.
    pub coef: PerContact<f64>,
    /// The constant term (from the τ_t of friction contacts, eq. 32–33).
    pub constant: f64,
}

impl Affine {
    /// Value at the normal torques `tau_n` (one per contact; missing ones count as 0).
    ///
    /// ```
    /// use grasp2d::geometry::contact::Primitive;
    /// use grasp2d::regions::decomposition::decompose;
    /// use std::f64::consts::PI;
    /// let p: Vec<Primitive> = (0..4).map(|c| Primitive::frictionless(c, c as f64 * PI / 2.0)).collect();
    /// let g = &decompose(&p, 4)?[0];
    /// // δ and ε are linear: 0 at zero torques.
    /// assert_eq!(g.delta.eval(&[0.0; 4]), 0.0);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn eval(&self, tau_n: &[f64]) -> f64 {
        self.constant + self.coef.iter().zip(tau_n).map(|(c, t)| c * t).sum::<f64>()
    }
}

/// One non-redundant grasp: four primitive wrenches and their force-closure condition.
#[derive(Debug, Clone, PartialEq)]
pub struct Grasp {
    /// Indices of the four primitive wrenches, ascending.
    pub wrenches: [usize; 4],
    /// The Limited pair (j, k) (primitive indices).
    pub limited: [usize; 2],
    /// The Infinite pair (h, i): h appears in δ, i in ε (primitive indices).
    pub infinite: [usize; 2],
    /// δ over the primitive torques (eq. 18, eq. 30): (primitive index, coefficient) for j, k, h.
    pub delta_torques: [(usize, f64); 3],
    /// ε over the primitive torques (eq. 19, eq. 31): for j, k, i.
    pub epsilon_torques: [(usize, f64); 3],
    /// δ in the contacts' normal torques (eq. 21, eq. 32).
    pub delta: Affine,
    /// ε in the contacts' normal torques (eq. 22, eq. 33).
    pub epsilon: Affine,
}

impl Grasp {
    /// The contacts the grasp involves, ascending, without repeats.
    ///
    /// ```
    /// use grasp2d::geometry::contact::{primitives, Convention};
    /// use grasp2d::regions::decomposition::decompose;
    /// let mut p = primitives(0, 0.0, 0.1, 0.5, Convention::Exact)?.to_vec();
    /// p.extend(primitives(1, std::f64::consts::PI, 0.1, 0.5, Convention::Exact)?);
    /// assert_eq!(decompose(&p, 2)?[0].contacts(&p), [0, 1]);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn contacts(&self, primitives: &[Primitive]) -> Vec<usize> {
        let mut c: Vec<usize> = self
            .wrenches
            .iter()
            .filter_map(|&w| primitives.get(w).map(|p| p.contact))
            .collect();
        c.sort_unstable();
        c.dedup();
        c
    }

    /// The paper's labels of its wrenches, e.g. `["1r", "1l", "2l", "3r"]`.
    ///
    /// ```
    /// use grasp2d::geometry::contact::Primitive;
    /// use grasp2d::regions::decomposition::decompose;
    /// use std::f64::consts::PI;
    /// let p: Vec<Primitive> = (0..4).map(|c| Primitive::frictionless(c, c as f64 * PI / 2.0)).collect();
    /// let g = &decompose(&p, 4)?[0];
    /// assert_eq!(g.labels(&p), ["1", "2", "3", "4"]);
    /// assert_eq!(g.contacts(&p), [0, 1, 2, 3]);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn labels(&self, primitives: &[Primitive]) -> Vec<String> {
        self.wrenches
            .iter()
            .filter_map(|&w| primitives.get(w).map(|p| p.label()))
            .collect()
    }

    /// Whether the condition sign(δ) ≠ sign(ε) (eq. 17) holds at the normal torques `tau_n`.
    ///
    /// ```
    /// use grasp2d::geometry::contact::Primitive;
    /// use grasp2d::regions::decomposition::decompose;
    /// use std::f64::consts::PI;
    /// let p: Vec<Primitive> = (0..4).map(|c| Primitive::frictionless(c, c as f64 * PI / 2.0)).collect();
    /// let g = &decompose(&p, 4)?[0];
    /// // Zero torques: every force through one point, no torque to resist; the fingers turning
    /// // the square both ways (τ = ±0.3 in turn) are force closure one way round.
    /// assert!(!g.holds(&[0.0; 4]));
    /// assert!(g.holds(&[0.3, 0.3, 0.3, 0.3]) || g.holds(&[0.3, -0.3, 0.3, -0.3]) || g.holds(&[-0.3, 0.3, -0.3, 0.3]));
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn holds(&self, tau_n: &[f64]) -> bool {
        self.delta.eval(tau_n) * self.epsilon.eval(tau_n) < 0.0
    }
}

/// The one check of a list of primitive wrenches, shared by [`decompose`] and
/// [`crate::regions::RegionProblem::new`]: at most [`MAX_PRIMITIVES`], each naming one of the
/// `n_contacts` contacts, with finite direction, scale and offset (errors name the contact).
///
/// ```
/// use grasp2d::geometry::contact::Primitive;
/// use grasp2d::regions::decomposition::validate_primitives;
/// let p: Vec<Primitive> = (0..4).map(|c| Primitive::frictionless(c, c as f64)).collect();
/// assert!(validate_primitives(&p, 4).is_ok());
/// assert!(validate_primitives(&p, 3).is_err()); // a primitive of a fourth contact
/// ```
pub fn validate_primitives(primitives: &[Primitive], n_contacts: usize) -> Result<()> {
    if primitives.len() > MAX_PRIMITIVES {
        return Err(Error::invalid(
            "contacts",
            format!(
                "give {} primitive wrenches, above the limit of {MAX_PRIMITIVES}",
                primitives.len()
            ),
        ));
    }
    for (w, p) in primitives.iter().enumerate() {
        if p.contact >= n_contacts {
            return Err(Error::invalid(
                format!("primitives[{w}].contact"),
                format!("is {} but there are {n_contacts} contacts", p.contact),
            ));
        }
        for (name, v) in [("theta", p.theta), ("scale", p.scale), ("offset", p.offset)] {
            finite_lazy(|| format!("contacts[{}].{name}", p.contact), v)?;
        }
    }
    Ok(())
}

/// A non-redundant grasp before its δ, ε are built: the Limited pair (j, k), the Infinite pair
/// (h, i) and the four primitive indices ascending.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Quad {
    pub(crate) limited: [usize; 2],
    pub(crate) infinite: [usize; 2],
    pub(crate) wrenches: [usize; 4],
}

/// sin(θ_a − θ_b) for every ordered pair of primitive directions, each computed once (the
/// classification and eq. 12–13 ask for the same few sines thousands of times).
pub(crate) struct Sines {
    n: usize,
    table: Vec<f64>,
}

impl Sines {
    pub(crate) fn new(primitives: &[Primitive]) -> Self {
        let n = primitives.len();
        let mut table = Vec::with_capacity(n * n);
        for a in primitives {
            table.extend(primitives.iter().map(|b| (a.theta - b.theta).sin()));
        }
        Sines { n, table }
    }

    /// sin(θ_a − θ_b).
    pub(crate) fn get(&self, a: usize, b: usize) -> f64 {
        self.table.get(a * self.n + b).copied().unwrap_or(0.0)
    }
}

/// The δ and ε terms over the primitive torques (eq. 18–19): (j, β_j), (k, β_k), (target, −1).
type Terms = [(usize, f64); 3];

fn terms(sines: &Sines, q: &Quad) -> Result<(Terms, Terms)> {
    let [j, k] = q.limited;
    let form = |t: usize| -> Result<Terms> {
        let [bj, bk] = nominal::beta_from_sines(sines.get(t, k), sines.get(j, t), sines.get(j, k))?;
        Ok([(j, bj), (k, bk), (t, -1.0)])
    };
    Ok((form(q.infinite[0])?, form(q.infinite[1])?))
}

/// δ or ε over the contacts a grasp involves: `coef[q]` multiplies the normal torque of the
/// q-th involved contact (ascending contact index).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Local {
    pub(crate) coef: [f64; 4],
    pub(crate) constant: f64,
}

/// The contacts a grasp involves (ascending, at most four) and its δ, ε over them: the same
/// sums, in the same order, as the [`Affine`] forms of [`Grasp`], without building them.
pub(crate) fn local(
    p: &[Primitive],
    sines: &Sines,
    q: &Quad,
) -> Result<(([usize; 4], usize), Local, Local)> {
    let mut contacts = [0usize; 4];
    let mut m = 0;
    for w in q.wrenches {
        let c = p.get(w).map_or(0, |x| x.contact);
        if !contacts[..m].contains(&c) {
            contacts[m] = c;
            m += 1;
        }
    }
    contacts[..m].sort_unstable();
    let (d, e) = terms(sines, q)?;
    let fold = |t: &Terms| {
        let mut l = Local {
            coef: [0.0; 4],
            constant: 0.0,
        };
        for &(w, c) in t {
            let x = &p[w];
            if let Some(slot) = contacts[..m].iter().position(|&k| k == x.contact) {
                l.coef[slot] += c * x.scale;
            }
            l.constant += c * x.offset;
        }
        l
    };
    Ok(((contacts, m), fold(&d), fold(&e)))
}

/// Build the grasp (j, k | h, i) with its δ/ε, in primitive torques and in normal torques.
pub(crate) fn make_grasp(
    p: &[Primitive],
    n_contacts: usize,
    sines: &Sines,
    q: &Quad,
) -> Result<Grasp> {
    let to_affine = |terms: &Terms| {
        let mut a = Affine {
            coef: PerContact::from_elem(0.0, n_contacts),
            constant: 0.0,
        };
        for &(w, c) in terms {
            a.coef[p[w].contact] += c * p[w].scale;
            a.constant += c * p[w].offset;
        }
        a
    };
    let (d, e) = terms(sines, q)?;
    Ok(Grasp {
        wrenches: q.wrenches,
        limited: q.limited,
        infinite: q.infinite,
        delta: to_affine(&d),
        epsilon: to_affine(&e),
        delta_torques: d,
        epsilon_torques: e,
    })
}

/// All non-redundant grasps of the primitive wrenches `primitives` of `n_contacts` contacts
/// (section 4, steps 1–4 in the module docs), in ascending order of their wrench indices.
/// No limit on their number (up to C(N, 4)); [`crate::regions::solve`] uses
/// [`decompose_at_most`] with [`crate::regions::MAX_GRASPS`].
///
/// ```
/// use grasp2d::geometry::contact::{primitives, Convention};
/// use grasp2d::regions::decomposition::decompose;
/// // Two friction contacts face to face: their four primitive wrenches are one grasp.
/// let mut p = primitives(0, 0.0, 0.1, 0.5, Convention::Exact)?.to_vec();
/// p.extend(primitives(1, std::f64::consts::PI, 0.1, 0.5, Convention::Exact)?);
/// assert_eq!(decompose(&p, 2)?.len(), 1);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn decompose(primitives: &[Primitive], n_contacts: usize) -> Result<Vec<Grasp>> {
    decompose_at_most(primitives, n_contacts, usize::MAX)
}

/// [`decompose`], refused with an error naming `contacts` and the limit when there are more
/// than `max_grasps` non-redundant grasps. They are counted (as sets of four wrench indices,
/// O(N³) work and at most `max_grasps` of them in memory) before any grasp and its δ, ε are
/// built: a grasp costs O(N) memory and its LPs, and their number grows as N⁴.
///
/// ```
/// use grasp2d::geometry::contact::Primitive;
/// use grasp2d::regions::decomposition::decompose_at_most;
/// use std::f64::consts::PI;
/// let p: Vec<Primitive> = (0..4).map(|c| Primitive::frictionless(c, c as f64 * PI / 2.0)).collect();
/// assert_eq!(decompose_at_most(&p, 4, 10)?.len(), 1);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn decompose_at_most(
    primitives: &[Primitive],
    n_contacts: usize,
    max_grasps: usize,
) -> Result<Vec<Grasp>> {
    let (quads, sines) = quads_at_most(primitives, n_contacts, max_grasps)?;
    quads
        .iter()
        .map(|q| make_grasp(primitives, n_contacts, &sines, q))
        .collect()
}

/// Steps 1–2 of [`decompose_at_most`]: the non-redundant grasps as [`Quad`]s, ascending by their
/// wrench indices, and the sines they were classified with (for their δ, ε).
pub(crate) fn quads_at_most(
    primitives: &[Primitive],
    n_contacts: usize,
    max_grasps: usize,
) -> Result<(Vec<Quad>, Sines)> {
    validate_primitives(primitives, n_contacts)?;
    let n = primitives.len();
    let sines = Sines::new(primitives);
    // A set of four wrenches found again from another Limited pair (parallel edges,
    // Proposition 1) keeps its first (j, k | h, i). At most C(n, 4) sets.
    let mut seen = BTreeSet::new();
    let most = (1..=4).fold(1usize, |c, i| c.saturating_mul(n.saturating_sub(4 - i)) / i);
    let mut found: Vec<Quad> = Vec::with_capacity(most.min(max_grasps).min(1 << 16));
    let mut infinite: Vec<(usize, ConePosition)> = Vec::with_capacity(n);
    for j in 0..n {
        for k in (j + 1)..n {
            let s_jk = sines.get(j, k);
            if s_jk.abs() <= crate::tolerances::PARALLEL {
                continue;
            }
            // Step 1: the wrenches with Infinite nominal ranges for this Limited pair.
            infinite.clear();
            infinite.extend((0..n).filter(|&h| h != j && h != k).filter_map(|h| {
                nominal::cone_position_from_sines(sines.get(h, k), sines.get(j, h), s_jk)
                    .map(|pos| (h, pos))
            }));
            // Step 2.1: at most one: rejected (the loops below are empty).
            for (a, &(h, ph)) in infinite.iter().enumerate() {
                for &(i, pi) in &infinite[a + 1..] {
                    // Both on the same boundary ray: the forces do not positively span the plane.
                    if ph == pi && ph != ConePosition::Inside {
                        continue;
                    }
                    let mut key = [j, k, h, i];
                    key.sort_unstable();
                    if seen.insert(key) {
                        if found.len() == max_grasps {
                            return Err(too_many_grasps(max_grasps, n));
                        }
                        found.push(Quad {
                            limited: [j, k],
                            infinite: [h, i],
                            wrenches: key,
                        });
                    }
                }
            }
        }
    }
    drop(seen);
    // The keys are distinct, so the unstable sort is the order of `decompose`.
    found.sort_unstable_by_key(|q| q.wrenches);
    Ok((found, sines))
}

fn too_many_grasps(max_grasps: usize, n_primitives: usize) -> Error {
    Error::invalid(
        "contacts",
        format!(
            "give more than {max_grasps} non-redundant grasps (counted before solving; \
             {n_primitives} primitive wrenches), above the limit of {max_grasps} \
             (grasp2d::regions::MAX_GRASPS): use fewer contacts, or fewer whose normals \
             (and friction cones) face opposite ways"
        ),
    )
}

/// Brute force: every 4-subset (ascending indices) whose force directions positively span the
/// plane, i.e. whose largest angular gap is below π − [`crate::tolerances::CONE`]. O(N⁴); used to check
/// [`decompose`].
///
/// ```
/// use grasp2d::geometry::contact::Primitive;
/// use grasp2d::regions::decomposition::spanning_subsets;
/// use std::f64::consts::PI;
/// let p: Vec<Primitive> = (0..4).map(|c| Primitive::frictionless(c, c as f64 * PI / 2.0)).collect();
/// assert_eq!(spanning_subsets(&p), vec![[0, 1, 2, 3]]);
/// ```
pub fn spanning_subsets(primitives: &[Primitive]) -> Vec<[usize; 4]> {
    let n = primitives.len();
    let mut out = Vec::new();
    for a in 0..n {
        for b in (a + 1)..n {
            for c in (b + 1)..n {
                for d in (c + 1)..n {
                    let idx = [a, b, c, d];
                    if positively_spans(&idx.map(|w| primitives[w].theta)) {
                        out.push(idx);
                    }
                }
            }
        }
    }
    out
}

/// Whether unit vectors of these directions positively span the plane (largest gap < π).
///
/// ```
/// use grasp2d::regions::decomposition::positively_spans;
/// assert!(positively_spans(&[0.0, 2.1, 4.2]));
/// assert!(!positively_spans(&[0.0, 1.0, 2.0]));
/// ```
pub fn positively_spans(thetas: &[f64]) -> bool {
    thetas.len() >= 3
        && thetas.iter().all(|x| x.is_finite())
        && largest_gap(thetas) < std::f64::consts::PI - crate::tolerances::CONE
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::contact::{primitives, Convention};
    use crate::geometry::wrench::Wrench;
    use crate::metrics::closure::cofactor_sign;

    use crate::test_rng::Rng;

    fn paper_primitives() -> Vec<Primitive> {
        let rows = [(1.570, 0.331), (4.112, 0.083), (4.957, 0.278)];
        rows.iter()
            .enumerate()
            .flat_map(|(c, &(th, tt))| primitives(c, th, tt, 0.3, Convention::Paper).unwrap())
            .collect()
    }

    #[test]
    fn paper_example_has_the_twelve_printed_combinations() {
        let p = paper_primitives();
        let g = decompose(&p, 3).unwrap();
        let mut labels: Vec<Vec<String>> = g.iter().map(|x| x.labels(&p)).collect();
        labels.sort();
        let printed = [
            ["1r", "2r", "3r", "3l"],
            ["1r", "2l", "3r", "3l"],
            ["1r", "1l", "2r", "3r"],
            ["1r", "1l", "2l", "3r"],
            ["1r", "2r", "2l", "3r"],
            ["1r", "2r", "2l", "3l"],
            ["1r", "1l", "3r", "3l"],
            ["1l", "2r", "2l", "3l"],
            ["1l", "2r", "3r", "3l"],
            ["1l", "2l", "3r", "3l"],
            ["1r", "1l", "2r", "3l"],
            ["1r", "1l", "2l", "3l"],
        ];
        // Our wrench order is 1r, 1l, 2r, 2l, 3r, 3l: sort each printed set the same way.
        let order = |s: &str| p.iter().position(|q| q.label() == s).unwrap();
        let mut want: Vec<Vec<String>> = printed
            .iter()
            .map(|c| {
                let mut v: Vec<&str> = c.to_vec();
                v.sort_by_key(|s| order(s));
                v.iter().map(|s| s.to_string()).collect()
            })
            .collect();
        want.sort();
        assert_eq!(labels, want);
    }

    #[test]
    fn matches_brute_force_and_cofactors_on_random_sets() {
        let mut rng = Rng(0x9e3779b97f4a7c15);
        for case in 0..60 {
            let friction = case % 2 == 1;
            let n_contacts = if friction { 2 + case % 4 } else { 4 + case % 5 };
            let mut prims = Vec::new();
            for c in 0..n_contacts {
                let th = rng.next() * std::f64::consts::TAU;
                if friction {
                    let tt = rng.next() - 0.5;
                    prims.extend(
                        primitives(c, th, tt, 0.2 + rng.next(), Convention::Exact).unwrap(),
                    );
                } else {
                    prims.push(Primitive::frictionless(c, th));
                }
            }
            let g = decompose(&prims, n_contacts).unwrap();
            let got: Vec<[usize; 4]> = g.iter().map(|x| x.wrenches).collect();
            assert_eq!(got, spanning_subsets(&prims), "case {case}");
            // The affine δ/ε condition agrees with the cofactor test at random normal torques.
            for grasp in &g {
                for _ in 0..20 {
                    let tau_n: Vec<f64> = (0..n_contacts).map(|_| 4.0 * rng.next() - 2.0).collect();
                    let w: [Wrench; 4] = grasp
                        .wrenches
                        .map(|i| prims[i].wrench(tau_n[prims[i].contact], 1.0));
                    let d = grasp.delta.eval(&tau_n);
                    let e = grasp.epsilon.eval(&tau_n);
                    if (d * e).abs() < 1e-9 {
                        continue;
                    }
                    assert_eq!(grasp.holds(&tau_n), cofactor_sign(&w) != 0, "case {case}");
                }
            }
        }
    }

    #[test]
    fn parallel_edges_are_kept_once() {
        use std::f64::consts::PI;
        // A rectangle-like set: two pairs of facing edges plus a fifth direction.
        let th = [0.0, PI / 2.0, PI, 1.5 * PI, 0.3];
        let prims: Vec<Primitive> = th
            .iter()
            .enumerate()
            .map(|(c, &t)| Primitive::frictionless(c, t))
            .collect();
        let g = decompose(&prims, 5).unwrap();
        let got: Vec<[usize; 4]> = g.iter().map(|x| x.wrenches).collect();
        assert_eq!(got, spanning_subsets(&prims));
        assert!(got.contains(&[0, 1, 2, 3]));
        let mut rng = Rng(42);
        for grasp in &g {
            for _ in 0..50 {
                let tau_n: Vec<f64> = (0..5).map(|_| 4.0 * rng.next() - 2.0).collect();
                let w: [Wrench; 4] = grasp.wrenches.map(|i| prims[i].wrench(tau_n[i], 1.0));
                assert_eq!(grasp.holds(&tau_n), cofactor_sign(&w) != 0);
            }
        }
    }

    #[test]
    fn bad_input() {
        let p = vec![Primitive::frictionless(3, 0.0)];
        assert!(decompose(&p, 2)
            .unwrap_err()
            .to_string()
            .contains("contact"));
        let p = vec![Primitive::frictionless(0, f64::NAN)];
        assert!(decompose(&p, 1).is_err());
        let p: Vec<Primitive> = (0..200)
            .map(|c| Primitive::frictionless(c, c as f64))
            .collect();
        assert!(decompose(&p, 200).is_err());
        assert!(decompose(&[], 0).unwrap().is_empty());
    }
}
