//! The box problem of one non-redundant grasp solved in closed form, without an LP solver
//! (paper 001, section 3.4, Proposition 2 and eq. 23; the proof is docs/paper001.md,
//! "Dedicated box solve").
//!
//! One branch asks for a box [s_q, s_q + ℓ_q] on each involved contact's edge [a_q, b_q] (at most
//! four) such that the two affine functions f₁ = ±δ, f₂ = ∓ε are ≥ 0 at every vertex, i.e. their
//! minima over the box are ≥ 0. Each length ℓ_q is either the common length t (a free contact)
//! or held at a floor. A longer box never helps (its minimum is smaller), so every length is
//! exactly its lower bound, and the minimum of f_i over the box is
//! `k_i + Σ_q c_iq·s_q + min(0, c_iq)·ℓ_q`: two linear constraints on the positions s.
//!
//! By the minimax theorem, positions exist iff, for every λ ∈ [0, 1],
//! Φ(t, λ) = max_s [λ·min f₁ + (1 − λ)·min f₂] ≥ 0. Φ(t, ·) is convex and piecewise linear,
//! with breaks where a coefficient λc₁q + (1 − λ)c₂q changes sign, so λ = 0, 1 and those breaks
//! (at most four) decide it; for a fixed λ, Φ(·, λ) is affine and non-increasing in t. The
//! largest t is therefore the least of at most six roots of affine functions. The positions
//! reaching it come from a fractional knapsack (maximise f₁ subject to f₂ ≥ 0), which is exact
//! for two linear constraints over a box.

/// Relative margin under which a negative Φ(0, λ) is taken as rounding, not infeasibility (the
/// LP path's `REGION_LP`).
const NOISE: f64 = crate::tolerances::REGION_LP;

/// The two rows of one branch, f_i = `signs[i]`·(`constants[i]` + Σ_q `coefs[i][q]`·τ_q):
/// f₁ = ±δ, f₂ = ∓ε over the involved contacts.
pub(crate) struct Branchrows<'a> {
    pub(crate) coefs: [&'a [f64]; 2],
    pub(crate) constants: [f64; 2],
    pub(crate) signs: [f64; 2],
}

impl Branchrows<'_> {
    fn coef(&self, i: usize, q: usize) -> f64 {
        self.signs[i] * self.coefs[i].get(q).copied().unwrap_or(0.0)
    }

    fn constant(&self, i: usize) -> f64 {
        self.signs[i] * self.constants[i]
    }
}

/// The most contacts one non-redundant grasp involves (its four primitive wrenches).
pub(crate) const MAX_INVOLVED: usize = 4;

/// A box over the involved contacts: `[lo, hi]` of the q-th; the entries past their number are
/// unused.
pub(crate) type Quadbox = [[f64; 2]; MAX_INVOLVED];

/// The parts of Φ(t, λ) (module docs) that depend on the coefficients only, for the λ that
/// decide it (0, 1 and the breaks): λk₁ + (1 − λ)k₂ and, per contact, g_q(λ) = λc₁q + (1 − λ)c₂q
/// and h_q(λ) = λ·min(0, c₁q) + (1 − λ)·min(0, c₂q). Built once per grasp and branch; every
/// question the growth asks of that branch reuses it.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Phi {
    count: usize,
    base: [f64; MAX_INVOLVED + 2],
    g: [[f64; MAX_INVOLVED]; MAX_INVOLVED + 2],
    h: [[f64; MAX_INVOLVED]; MAX_INVOLVED + 2],
}

impl Phi {
    /// The table of the rows `f` over `m` ≤ [`MAX_INVOLVED`] contacts (more are ignored).
    pub(crate) fn new(f: &Branchrows<'_>, m: usize) -> Self {
        let m = m.min(MAX_INVOLVED);
        let mut c1 = [0.0; MAX_INVOLVED];
        let mut c2 = [0.0; MAX_INVOLVED];
        for q in 0..m {
            c1[q] = f.coef(0, q);
            c2[q] = f.coef(1, q);
        }
        let (k1, k2) = (f.constant(0), f.constant(1));
        let mut lambdas = [0.0; MAX_INVOLVED + 2];
        let mut count = 2;
        lambdas[1] = 1.0;
        for q in 0..m {
            let d = c2[q] - c1[q];
            if d != 0.0 {
                let l = c2[q] / d;
                if l > 0.0 && l < 1.0 {
                    lambdas[count] = l;
                    count += 1;
                }
            }
        }
        let mut phi = Phi {
            count,
            base: [0.0; MAX_INVOLVED + 2],
            g: [[0.0; MAX_INVOLVED]; MAX_INVOLVED + 2],
            h: [[0.0; MAX_INVOLVED]; MAX_INVOLVED + 2],
        };
        for (i, &l) in lambdas[..count].iter().enumerate() {
            phi.base[i] = l * k1 + (1.0 - l) * k2;
            for q in 0..m {
                phi.g[i][q] = l * c1[q] + (1.0 - l) * c2[q];
                phi.h[i][q] = l * c1[q].min(0.0) + (1.0 - l) * c2[q].min(0.0);
            }
        }
        phi
    }
}

/// The largest common length t ∈ [0, `t_max`] of the contacts with `len[q] = None` (the others
/// have length `len[q]`) such that a box of those lengths inside `ranges` satisfies both rows at
/// every vertex, and one such box. `None` when no box exists (some Φ(0, λ) is clearly negative,
/// or a held length exceeds its edge).
#[cfg(test)]
pub(crate) fn max_common(
    f: &Branchrows<'_>,
    ranges: &[[f64; 2]],
    len: &[Option<f64>],
    t_max: f64,
) -> Option<(f64, Quadbox)> {
    let (t, lengths) = max_t(&Phi::new(f, ranges.len()), ranges, len, t_max)?;
    Some((t, positions(f, ranges, &lengths[..ranges.len()])))
}

/// [`max_common`]'s t and the lengths of the box reaching it (t for the free contacts, the
/// held length, at most its edge, for the others), without placing the box: the growth asks
/// many such questions and needs a box only for some (`positions`). `phi`: the rows' table
/// ([`Phi::new`]). At most [`MAX_INVOLVED`] contacts (`None` beyond).
pub(crate) fn max_t(
    phi: &Phi,
    ranges: &[[f64; 2]],
    len: &[Option<f64>],
    t_max: f64,
) -> Option<(f64, [f64; MAX_INVOLVED])> {
    let m = ranges.len();
    if m > MAX_INVOLVED {
        return None;
    }
    let mut held = [None; MAX_INVOLVED];
    for (q, r) in ranges.iter().enumerate() {
        if let Some(Some(v)) = len.get(q) {
            if *v > r[1] - r[0] + NOISE * (1.0 + r[1].abs() + r[0].abs()) {
                return None;
            }
            held[q] = Some(v.min(r[1] - r[0]));
        }
    }
    let mut t = t_max.max(0.0);
    for i in 0..phi.count {
        // Φ(t, λ) = A + B·t (module docs), with its magnitude for the rounding margin.
        let mut a = phi.base[i];
        let mut b = 0.0;
        let mut mag = a.abs();
        for (q, r) in ranges.iter().enumerate() {
            let (g, h) = (phi.g[i][q], phi.h[i][q]);
            match held[q] {
                Some(v) => {
                    let term = if g > 0.0 { g * (r[1] - v) } else { g * r[0] } + h * v;
                    a += term;
                    mag += term.abs();
                }
                None => {
                    if g > 0.0 {
                        a += g * r[1];
                        b += h - g;
                        mag += (g * r[1]).abs();
                    } else {
                        a += g * r[0];
                        b += h;
                        mag += (g * r[0]).abs();
                    }
                }
            }
        }
        if a < -NOISE * (1.0 + mag) {
            return None;
        }
        if a + b * t < 0.0 && b < 0.0 {
            t = (-a / b).max(0.0);
        }
    }
    let mut lengths = [0.0; MAX_INVOLVED];
    for q in 0..m {
        lengths[q] = held[q].unwrap_or(t);
    }
    Some((t, lengths))
}

/// [`max_t`] asked once for each contact q in `free` with q alone free (its t bounded by its
/// edge) and every other contact held at `len` (all `Some`): entry q of the result is that
/// question's t. One pass over the λ shared by every question, each question's Φ(·, λ) summed
/// term by term in the same order as [`max_t`] sums it, so every answer is bit for bit
/// [`max_t`]'s.
pub(crate) fn max_each(
    phi: &Phi,
    ranges: &[[f64; 2]],
    len: &[Option<f64>],
    free: &[usize],
) -> [Option<f64>; MAX_INVOLVED] {
    let mut out = [None; MAX_INVOLVED];
    let m = ranges.len();
    if m > MAX_INVOLVED || len.len() < m {
        return out;
    }
    // Held lengths, and the contacts whose held length exceeds its edge (a question holding
    // one of them has no box).
    let mut held = [0.0; MAX_INVOLVED];
    let mut too_long = [false; MAX_INVOLVED];
    for (q, r) in ranges.iter().enumerate() {
        let v = len[q].unwrap_or(0.0);
        too_long[q] = v > r[1] - r[0] + NOISE * (1.0 + r[1].abs() + r[0].abs());
        held[q] = v.min(r[1] - r[0]);
    }
    let mut alive = [false; MAX_INVOLVED];
    let mut t = [0.0; MAX_INVOLVED];
    for &q in free.iter().filter(|&&q| q < m) {
        alive[q] = !(0..m).any(|r| r != q && too_long[r]);
        t[q] = (ranges[q][1] - ranges[q][0]).max(0.0);
    }
    for i in 0..phi.count {
        if !alive.iter().any(|&x| x) {
            break;
        }
        // Each contact's term held, and free (intercept, slope).
        let mut held_term = [0.0; MAX_INVOLVED];
        let mut free_a = [0.0; MAX_INVOLVED];
        let mut free_b = [0.0; MAX_INVOLVED];
        for (q, r) in ranges.iter().enumerate() {
            let (g, h) = (phi.g[i][q], phi.h[i][q]);
            let v = held[q];
            held_term[q] = if g > 0.0 { g * (r[1] - v) } else { g * r[0] } + h * v;
            if g > 0.0 {
                free_a[q] = g * r[1];
                free_b[q] = h - g;
            } else {
                free_a[q] = g * r[0];
                free_b[q] = h;
            }
        }
        // Question q's sums, in [`max_t`]'s order: the held terms before q (a running prefix
        // shared by all questions), q's free term, then the held terms after q.
        let (mut pre_a, mut pre_mag) = (phi.base[i], phi.base[i].abs());
        for q in 0..m {
            if alive[q] {
                let (mut a, mut mag) = (pre_a + free_a[q], pre_mag + free_a[q].abs());
                for &h in &held_term[q + 1..m] {
                    a += h;
                    mag += h.abs();
                }
                let b = 0.0 + free_b[q];
                if a < -NOISE * (1.0 + mag) {
                    alive[q] = false;
                } else if a + b * t[q] < 0.0 && b < 0.0 {
                    t[q] = (-a / b).max(0.0);
                }
            }
            pre_a += held_term[q];
            pre_mag += held_term[q].abs();
        }
    }
    for q in 0..m {
        if alive[q] {
            out[q] = Some(t[q]);
        }
    }
    out
}

/// A box of the given `lengths` maximising f₁'s minimum subject to f₂'s minimum ≥ 0 (a fractional
/// knapsack: start at f₁'s best corner, then move the contacts that raise f₂ at the least cost
/// in f₁ per unit, cheapest first, until f₂'s minimum reaches 0). At most [`MAX_INVOLVED`]
/// contacts (the rest are ignored).
pub(crate) fn positions(f: &Branchrows<'_>, ranges: &[[f64; 2]], lengths: &[f64]) -> Quadbox {
    let m = ranges.len().min(lengths.len()).min(MAX_INVOLVED);
    let mut lo = [0.0; MAX_INVOLVED];
    let mut up = [0.0; MAX_INVOLVED];
    let mut s = [0.0; MAX_INVOLVED];
    for q in 0..m {
        lo[q] = ranges[q][0];
        up[q] = (ranges[q][1] - lengths[q]).max(lo[q]);
        let (c1, c2) = (f.coef(0, q), f.coef(1, q));
        let to_top = if c1 != 0.0 { c1 > 0.0 } else { c2 >= 0.0 };
        s[q] = if to_top { up[q] } else { lo[q] };
    }
    let min_f2 = |s: &[f64; MAX_INVOLVED]| {
        f.constant(1)
            + (0..m)
                .map(|q| {
                    let c = f.coef(1, q);
                    c * s[q] + c.min(0.0) * lengths[q]
                })
                .sum::<f64>()
    };
    let mut deficit = -min_f2(&s);
    if deficit > 0.0 {
        // Contacts whose move raises f₂: (cost in f₁ per unit of f₂, index), cheapest first
        // (a stable insertion sort of at most four).
        let mut moves = [(0.0f64, 0usize); MAX_INVOLVED];
        let mut count = 0;
        for q in 0..m {
            let c2 = f.coef(1, q);
            if (c2 > 0.0 && s[q] < up[q]) || (c2 < 0.0 && s[q] > lo[q]) {
                let cost: f64 = (f.coef(0, q) / c2).abs();
                let mut at = count;
                while at > 0 && moves[at - 1].0.total_cmp(&cost).is_gt() {
                    moves[at] = moves[at - 1];
                    at -= 1;
                }
                moves[at] = (cost, q);
                count += 1;
            }
        }
        for &(_, q) in &moves[..count] {
            let c2 = f.coef(1, q);
            let room = up[q] - lo[q];
            let gain = c2.abs() * room;
            let step = if gain >= deficit {
                deficit / c2.abs()
            } else {
                room
            };
            s[q] = if c2 > 0.0 {
                (s[q] + step).min(up[q])
            } else {
                (s[q] - step).max(lo[q])
            };
            deficit -= c2.abs() * step;
            if deficit <= 0.0 {
                break;
            }
        }
    }
    let mut out = [[0.0; 2]; MAX_INVOLVED];
    for q in 0..m {
        out[q] = [s[q], (s[q] + lengths[q]).min(ranges[q][1])];
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rows<'a>(c: [&'a [f64]; 2], k: [f64; 2]) -> Branchrows<'a> {
        Branchrows {
            coefs: c,
            constants: k,
            signs: [1.0, 1.0],
        }
    }

    #[test]
    fn one_contact_by_hand() {
        // −τ − 0.2 ≥ 0 on [−0.5, 0.5]: the box [−0.5, −0.2].
        let f = rows([&[-1.0], &[0.0]], [-0.2, 1.0]);
        let (t, b) = max_common(&f, &[[-0.5, 0.5]], &[None], 1.0).unwrap();
        assert!(
            (t - 0.3).abs() < 1e-15 && (b[0][0] + 0.5).abs() < 1e-15,
            "{t} {b:?}"
        );
        assert!((b[0][1] + 0.2).abs() < 1e-15);
        // Infeasible: −τ − 0.6 ≥ 0.
        let f = rows([&[-1.0], &[0.0]], [-0.6, 1.0]);
        assert!(max_common(&f, &[[-0.5, 0.5]], &[None], 1.0).is_none());
    }

    #[test]
    fn two_contacts_by_hand() {
        // τ₀ − τ₁ ≥ 0 and 1 − τ₀ ≥ 0 over [0, 2]²: s₀ ≥ s₁ + t, s₀ + t ≤ 1, s₁ ≥ 0, so t = 0.5
        // with [0.5, 1] and [0, 0.5].
        let f = rows([&[1.0, -1.0], &[-1.0, 0.0]], [0.0, 1.0]);
        let r = [[0.0, 2.0], [0.0, 2.0]];
        let (t, b) = max_common(&f, &r, &[None, None], 2.0).unwrap();
        assert!((t - 0.5).abs() < 1e-15, "{t}");
        assert_eq!(b[..2], [[0.5, 1.0], [0.0, 0.5]]);
        // Holding contact 1 at length 0.2 lets contact 0 reach 0.8.
        let (t, b) = max_common(&f, &r, &[None, Some(0.2)], 2.0).unwrap();
        assert!((t - 0.8).abs() < 1e-15, "{t} {b:?}");
        // A held length longer than its edge: no box.
        assert!(max_common(&f, &r, &[None, Some(2.5)], 2.0).is_none());
    }
}
