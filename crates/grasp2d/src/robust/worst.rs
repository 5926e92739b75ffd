//! The certified worst case of a grasp under contact and friction uncertainty (issue 23): the
//! least Ferrari–Canny Q over every contact within arc length δ_i of its nominal point
//! ([`crate::robust::arc`]) and every μ in [μ_lo, μ_hi], with a proved lower bound.
//!
//! Branch and bound over boxes, each a product of one piece per contact × an interval of μ.
//! A box's bound is exact in the contacts ([`crate::robust::bound::corner_minimum`]: the least
//! Q over the pieces at the interval's centre μ_c is at one of two corners) and Lipschitz in
//! friction ([`crate::robust::bound::friction_slack`]): every grasp of the box has
//! Q ≥ min corner Q at μ_c − Δφ·√(1 + λ²r²). With μ fixed no box is ever split and the worst
//! case is exact. The box of least bound is halved in μ until that bound is within the
//! tolerance of the least Q found (`docs/robust.md`).

use crate::error::{Error, Result};
use crate::geometry::polygon::Polygon;
use crate::robust::arc::{pieces, Piece};
use crate::robust::bound::{box_bound, corner_minimum};
use crate::robust::grasp::{Contact, Grasp};
use std::cmp::Ordering;
use std::collections::BinaryHeap;
use web_time::Instant;

/// The uncertainty set: each contact's arc-length radius and an optional friction interval.
#[derive(Debug, Clone, PartialEq)]
pub struct Uncertainty {
    /// δ_i ≥ 0 for each contact (0: the contact is fixed).
    pub contact: Vec<f64>,
    /// μ ∈ [lo, hi] (0 ≤ lo ≤ hi) instead of the grasp's nominal μ; `None`: μ is the nominal.
    pub mu: Option<[f64; 2]>,
}

/// When the search stops.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// Certified when quality_upper − quality_lower ≤ tolerance × quality_upper (default 10⁻³).
    pub tolerance: f64,
    /// Most boxes evaluated (default 10⁶).
    pub max_boxes: usize,
    /// Most seconds (default none).
    pub time_limit: Option<f64>,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            tolerance: 1e-3,
            max_boxes: 1_000_000,
            time_limit: None,
        }
    }
}

/// What the search is for: the worst Q to a tolerance, or only whether it reaches a floor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Goal {
    /// Bracket the worst Q within [`Limits::tolerance`].
    Worst,
    /// Decide whether every grasp of the set has Q ≥ `q` (`strict`: Q > q, for force closure
    /// with q = 0); stops at the first grasp below, or once every box's bound clears it.
    Floor {
        /// The floor.
        q: f64,
        /// Strictly above.
        strict: bool,
    },
}

/// Why the search stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stop {
    /// The goal was reached (certified, or the floor decided).
    Done,
    /// [`Limits::max_boxes`] boxes.
    Boxes,
    /// [`Limits::time_limit`].
    Time,
    /// A box could not be split further and its bound stays below the tolerance (rounding).
    Resolution,
}

/// The answer of [`worst_case`].
#[derive(Debug, Clone, PartialEq)]
pub struct Worst {
    /// Proved: every grasp of the set has Q ≥ this.
    pub quality_lower: f64,
    /// The Q of [`Worst::contacts`] at [`Worst::mu`], a grasp of the set: the worst found.
    pub quality_upper: f64,
    /// quality_upper − quality_lower ≤ tolerance × quality_upper, or within the rounding
    /// allowance (10⁻¹² × the largest wrench norm √(1 + λ²r_max²)): Q that small is 0 to
    /// within the rounding of its computation.
    pub certified: bool,
    /// The worst grasp found.
    pub contacts: Vec<Contact>,
    /// Its friction.
    pub mu: f64,
    /// Boxes evaluated.
    pub boxes: usize,
    /// Why the search stopped.
    pub stop: Stop,
    /// For [`Goal::Floor`]: `Some(true)` proved, `Some(false)` refuted, `None` undecided.
    pub floor: Option<bool>,
}

/// Relative rounding allowance of a bound (Q's own rounding is ~10⁻¹⁶ of the wrenches).
const SLACK: f64 = 1e-12;

/// A box of a worst-case search with its proved lower bound, in a `BinaryHeap` least bound
/// first (the heap is a max-heap): the order of this search and of the pose search
/// ([`crate::robust::pose_worst`]).
pub(crate) struct LeastFirst<T> {
    pub(crate) bound: f64,
    pub(crate) item: T,
}

impl<T> PartialEq for LeastFirst<T> {
    fn eq(&self, o: &Self) -> bool {
        self.bound.total_cmp(&o.bound) == Ordering::Equal
    }
}
impl<T> Eq for LeastFirst<T> {}
impl<T> PartialOrd for LeastFirst<T> {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl<T> Ord for LeastFirst<T> {
    fn cmp(&self, o: &Self) -> Ordering {
        o.bound.total_cmp(&self.bound)
    }
}

/// An opened product of pieces and its μ interval.
#[derive(Clone, Copy)]
struct Opened {
    product: usize,
    mu: [f64; 2],
}

/// Validate the uncertainty against the grasp.
fn validate(g: &Grasp, u: &Uncertainty, lim: &Limits) -> Result<()> {
    if u.contact.len() != g.contacts.len() {
        return Err(Error::invalid(
            "uncertainty.contact",
            format!(
                "has {} radii for {} contacts",
                u.contact.len(),
                g.contacts.len()
            ),
        ));
    }
    for (i, &d) in u.contact.iter().enumerate() {
        if !(d.is_finite() && d >= 0.0) {
            return Err(Error::invalid(
                format!("uncertainty.contact[{i}]"),
                format!("must be finite and non-negative, got {d}"),
            ));
        }
    }
    if let Some([lo, hi]) = u.mu {
        if !(lo.is_finite() && hi.is_finite() && lo >= 0.0 && lo <= hi) {
            return Err(Error::invalid(
                "uncertainty.mu",
                format!("must be [lo, hi] with 0 <= lo <= hi, finite, got [{lo}, {hi}]"),
            ));
        }
    }
    if !(lim.tolerance.is_finite() && lim.tolerance > 0.0 && lim.tolerance < 1.0) {
        return Err(Error::invalid(
            "uncertainty.tolerance",
            format!("must lie in (0, 1), got {}", lim.tolerance),
        ));
    }
    if lim.max_boxes == 0 {
        return Err(Error::invalid(
            "uncertainty.max_boxes",
            "must be at least 1",
        ));
    }
    if let Some(t) = lim.time_limit {
        if !(t.is_finite() && t >= 0.0) {
            return Err(Error::invalid(
                "uncertainty.time_limit",
                format!("must be finite and non-negative, got {t}"),
            ));
        }
    }
    Ok(())
}

/// The worst case of grasp `g` of `poly` over the set `u` (module docs).
///
/// # Errors
/// A contact off the polygon, a negative or non-finite radius, a bad μ interval or limit
/// ([`Error::InvalidInput`] naming `uncertainty.…`).
///
/// ```
/// use grasp2d::robust::{grasp::Grasp, worst::{worst_case, Goal, Limits, Uncertainty}};
/// use grasp2d::geometry::contact::Convention;
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// // Two friction fingers face to face, each free to slide 0.05 along its side.
/// let g = Grasp { contacts: vec![(3, 0.5), (1, 0.5)], mu: 0.5, lambda: 1.0, convention: Convention::Exact };
/// let u = Uncertainty { contact: vec![0.05, 0.05], mu: None };
/// let w = worst_case(&square, &g, &u, &Limits::default(), Goal::Worst)?;
/// assert!(w.quality_lower <= w.quality_upper && w.quality_lower > 0.0);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn worst_case(
    poly: &Polygon,
    g: &Grasp,
    u: &Uncertainty,
    lim: &Limits,
    goal: Goal,
) -> Result<Worst> {
    g.validate(poly)?;
    validate(g, u, lim)?;
    let start = Instant::now();
    let lists: Vec<Vec<Piece>> = g
        .contacts
        .iter()
        .zip(&u.contact)
        .map(|(&(e, t), &d)| pieces(poly, e, t, d))
        .collect::<Result<_>>()?;
    let count = lists
        .iter()
        .try_fold(1usize, |acc, l| acc.checked_mul(l.len()))
        .unwrap_or(usize::MAX);
    let mu_range = u.mu.unwrap_or([g.mu, g.mu]);
    let (lambda, conv) = (g.lambda, g.convention);
    // Wrench norms are at most √(1 + λ²r_max²): the scale of Q's rounding.
    let r_all = poly
        .ring_edges(0)
        .chain((1..=poly.holes().len()).flat_map(|r| poly.ring_edges(r)))
        .map(|i| {
            let e = poly.edge(i);
            crate::geometry::point::norm(crate::geometry::point::sub(
                e.start,
                poly.center_of_mass(),
            ))
        })
        .fold(0.0, f64::max);
    let slack = SLACK * (1.0 + (lambda * r_all).powi(2)).sqrt();
    let product_of = |mut k: usize| -> Vec<Piece> {
        let mut p = Vec::with_capacity(lists.len());
        for l in &lists {
            p.push(l[k % l.len()]);
            k /= l.len();
        }
        p
    };
    let mut best = Worst {
        quality_lower: 0.0,
        quality_upper: f64::INFINITY,
        certified: false,
        contacts: g.contacts.clone(),
        mu: mu_range[0],
        boxes: 0,
        stop: Stop::Done,
        floor: None,
    };
    let below_floor = |q: f64| match goal {
        Goal::Floor { q: f, strict } => {
            if strict {
                q <= f
            } else {
                q < f
            }
        }
        Goal::Worst => false,
    };
    let consider = |best: &mut Worst, q: f64, c: Vec<Contact>, mu: f64| {
        if q < best.quality_upper {
            best.quality_upper = q;
            best.contacts = c;
            best.mu = mu;
        }
    };
    // Evaluates a box: its bound, the incumbent updated with its centre's worst corner.
    let eval = |best: &mut Worst, product: &[Piece], mu: [f64; 2]| -> Result<f64> {
        let (b, q, c) = box_bound(poly, product, mu, lambda, conv, slack)?;
        consider(best, q, c, 0.5 * (mu[0] + mu[1]));
        Ok(b)
    };
    let mut heap = BinaryHeap::new();
    // The clock is read every 32 boxes or so, never before the first box (so there is always
    // a worst grasp).
    let mut next_reading = 1usize;
    let mut time_up = |boxes: usize| {
        if boxes < next_reading {
            return false;
        }
        next_reading = boxes + 32;
        lim.time_limit
            .is_some_and(|t| start.elapsed().as_secs_f64() >= t)
    };
    // Root boxes: every product with the whole μ interval (and its ends, for the incumbent).
    let mut unopened = false;
    for k in 0..count {
        if best.boxes >= lim.max_boxes {
            best.stop = Stop::Boxes;
            unopened = true;
            break;
        }
        if time_up(best.boxes) {
            best.stop = Stop::Time;
            unopened = true;
            break;
        }
        let product = product_of(k);
        let b = eval(&mut best, &product, mu_range)?;
        best.boxes += 1;
        if mu_range[1] > mu_range[0] {
            for m in mu_range {
                let (q, c) = corner_minimum(poly, &product, m, lambda, conv)?;
                consider(&mut best, q, c, m);
            }
        }
        heap.push(LeastFirst {
            bound: b,
            item: Opened {
                product: k,
                mu: mu_range,
            },
        });
        if below_floor(best.quality_upper) {
            // Refuted: the products not yet opened bound nothing.
            unopened = true;
            break;
        }
    }
    loop {
        let done_worst = |best: &Worst, bound: f64| {
            bound >= best.quality_upper - (lim.tolerance * best.quality_upper).max(slack)
        };
        if below_floor(best.quality_upper) {
            best.floor = Some(false);
            best.stop = Stop::Done;
            break;
        }
        let Some(top) = heap.peek() else { break };
        let bound = top.bound;
        match goal {
            Goal::Worst if !unopened && done_worst(&best, bound) => {
                best.stop = Stop::Done;
                break;
            }
            Goal::Floor { q, strict }
                if !unopened && (if strict { bound > q } else { bound >= q }) =>
            {
                best.floor = Some(true);
                best.stop = Stop::Done;
                break;
            }
            _ => {}
        }
        if unopened {
            break;
        }
        if best.boxes >= lim.max_boxes {
            best.stop = Stop::Boxes;
            break;
        }
        if time_up(best.boxes) {
            best.stop = Stop::Time;
            break;
        }
        let Some(top) = heap.pop() else { break };
        let [lo, hi] = top.item.mu;
        let mid = 0.5 * (lo + hi);
        if !(mid > lo && mid < hi) || hi - lo <= crate::tolerances::MIN_BOX * (1.0 + hi) {
            // Cannot split: its bound is all there is.
            heap.push(top);
            best.stop = Stop::Resolution;
            break;
        }
        let product = product_of(top.item.product);
        for mu in [[lo, mid], [mid, hi]] {
            let b = eval(&mut best, &product, mu)?;
            best.boxes += 1;
            heap.push(LeastFirst {
                bound: b.max(top.bound),
                item: Opened {
                    product: top.item.product,
                    mu,
                },
            });
        }
    }
    let least = if unopened {
        0.0
    } else {
        heap.peek().map_or(best.quality_upper, |e| e.bound)
    };
    best.quality_lower = least.max(0.0).min(best.quality_upper);
    best.certified =
        !unopened && best.quality_upper - best.quality_lower <= lim.tolerance * best.quality_upper;
    if best.floor.is_none() {
        if let Goal::Floor { q, strict } = goal {
            let l = best.quality_lower;
            if !unopened && (if strict { l > q } else { l >= q }) {
                best.floor = Some(true);
            }
        }
    }
    Ok(best)
}
