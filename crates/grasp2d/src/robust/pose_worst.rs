//! The certified worst case of a grasp under object pose uncertainty (issue 23, item 1;
//! `docs/robust.md`, "Pose: the proof"): fingers that keep their approach lines
//! ([`crate::robust::pose`]) or parallel jaws that keep their closing line
//! ([`crate::gripper::jaw`]), the object displaced by any pose of the box [−dx, dx] ×
//! [−dy, dy] × [−dθ, dθ], μ anywhere in an interval.
//!
//! Branch and bound over boxes of poses × intervals of μ. A box's bound: each finger's (jaw's)
//! contact lies in the pieces of [`crate::robust::sweep::enclosure`], so the least Q over the
//! box is at least the least, over the products of those pieces, of the exact corner bound
//! with the friction slack ([`crate::robust::bound::box_bound`]); a finger that may miss, a
//! jaw opening that may leave the gripper's range, or too many products give the bound 0. The
//! incumbent is the Q of actual poses: the box's centre, its corners and seeded uniform
//! samples, then every box's centre. The box of least bound is halved along its widest side
//! (relative to the root's) until that bound is within the tolerance of the incumbent.

use crate::error::{Error, Result};
use crate::geometry::point::{norm, sub, Point};
use crate::geometry::polygon::Polygon;
use crate::geometry::segment::segment_distance;
use crate::gripper::jaw::{jaw_grasp, JawPose, ParallelJaw};
use crate::regions::friction::Convention;
use crate::robust::arc::Piece;
use crate::robust::bound::box_bound;
use crate::robust::grasp::{quality, Contact, Grasp};
use crate::robust::pose::{approach_lines, contacts_on_lines, Pose};
pub use crate::robust::sweep::moved_jaw;
use crate::robust::sweep::{band, enclosure, finger_lines, jaw_lines, Line, Touch};
use crate::robust::worst::{LeastFirst, Limits, Stop};
use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution as _, Uniform};
use std::collections::BinaryHeap;
use web_time::Instant;

/// What holds the object.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Hand {
    /// The grasp's fingers, each on its nominal contact's approach line.
    Fingers,
    /// A parallel-jaw gripper with point pads at a jaw pose (the grasp's contacts unused).
    Jaw {
        /// The gripper (its opening range is kept).
        gripper: ParallelJaw,
        /// The nominal jaw pose.
        pose: JawPose,
    },
}

/// The answer of [`worst_pose`].
#[derive(Debug, Clone, PartialEq)]
pub struct PoseWorst {
    /// Proved: every pose of the box (and μ of the interval) has Q ≥ this.
    pub quality_lower: f64,
    /// The Q at [`PoseWorst::pose`] and [`PoseWorst::mu`]: the worst found.
    pub quality_upper: f64,
    /// quality_upper − quality_lower ≤ tolerance × quality_upper (or within the rounding
    /// allowance).
    pub certified: bool,
    /// Why the search stopped.
    pub stop: Stop,
    /// Boxes evaluated by the branch and bound.
    pub boxes: usize,
    /// The worst pose found.
    pub pose: Pose,
    /// Its μ.
    pub mu: f64,
    /// Its contacts in the object's frame (`None`: a finger missed, or a jaw line).
    pub contacts: Option<Vec<Contact>>,
    /// For a jaw: the jaw pose in the object's frame that has this Q (a `check` of it).
    pub jaw: Option<JawPose>,
    /// Poses sampled before the search (centre, 8 corners, uniform).
    pub samples: usize,
    /// The least sampled Q (an upper bound on the worst case).
    pub sampled_min: f64,
    /// The mean sampled Q.
    pub sampled_mean: f64,
    /// Sampled poses where a finger missed (or the jaw line missed the object).
    pub misses: usize,
}

/// Most products of pieces one box may open before its bound is taken as 0 (and split): each
/// costs two hulls, so a wide box over a many-edged outline stays cheap, and its halves have
/// fewer pieces.
const MAX_PRODUCTS: usize = 256;

/// Relative rounding allowance (as [`crate::robust::worst`]).
const SLACK: f64 = 1e-12;

/// A box of poses and μ, as the heap holds it ([`LeastFirst`], least bound first).
#[derive(Clone, Copy)]
struct PoseBox {
    centre: Pose,
    half: Pose,
    mu: [f64; 2],
}

/// One pose problem: the polygon, the hand, its lines, and the grasp's μ, λ and convention.
pub struct PoseProblem<'a> {
    poly: &'a Polygon,
    hand: Hand,
    rays: Vec<(Point, Point)>,
    lines: Vec<Line>,
    touch: Touch,
    g: &'a Grasp,
    slack: f64,
    r_all: f64,
}

/// One evaluated pose: Q, contacts (object frame), the jaw pose, whether a finger missed.
type Eval = (f64, Option<Vec<Contact>>, Option<JawPose>, bool);

impl<'a> PoseProblem<'a> {
    /// The problem of `hand` holding `poly` with grasp `g` (its contacts for fingers).
    ///
    /// # Errors
    /// A bad grasp or gripper, finite pads, the paper convention with a jaw.
    ///
    /// ```
    /// use grasp2d::geometry::contact::Convention;
    /// use grasp2d::robust::{grasp::Grasp, pose_worst::{Hand, PoseProblem}};
    /// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
    /// // Three friction fingers: left, right and bottom.
    /// let contacts = vec![(3, 0.5), (1, 0.5), (0, 0.5)];
    /// let g = Grasp { contacts, mu: 0.5, lambda: 1.0, convention: Convention::Exact };
    /// let problem = PoseProblem::new(&square, &Hand::Fingers, &g)?;
    /// assert!(problem.bound([0.0; 3], [0.0; 3], [0.5, 0.5])? > 0.0);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn new(poly: &'a Polygon, hand: &Hand, g: &'a Grasp) -> Result<Self> {
        let (rays, lines, touch) = match hand {
            Hand::Fingers => {
                g.validate(poly)?;
                (
                    approach_lines(poly, &g.contacts),
                    finger_lines(poly, &g.contacts),
                    Touch::Finger,
                )
            }
            Hand::Jaw { gripper, pose } => {
                gripper.validate()?;
                if gripper.pad_width != 0.0 {
                    return Err(Error::invalid(
                        "uncertainty.pose",
                        "is modelled for point pads only: give gripper.pad_width 0",
                    ));
                }
                if g.convention != Convention::Exact {
                    return Err(Error::invalid(
                        "convention",
                        "jaw grasps use the physical convention \"exact\"",
                    ));
                }
                crate::error::finite("jaw.angle", pose.angle)?;
                crate::error::finite("jaw.offset", pose.offset)?;
                (Vec::new(), jaw_lines(poly, pose)?, Touch::Jaw)
            }
        };
        let r_all = (0..poly.len())
            .map(|i| norm(sub(poly.edge(i).start, poly.center_of_mass())))
            .fold(0.0, f64::max);
        let slack = SLACK * (1.0 + (g.lambda * r_all).powi(2)).sqrt();
        Ok(PoseProblem {
            poly,
            hand: *hand,
            rays,
            lines,
            touch,
            g,
            slack,
            r_all,
        })
    }

    fn eval(&self, p: Pose, mu: f64) -> Result<Eval> {
        let c = self.poly.center_of_mass();
        match self.hand {
            Hand::Fingers => match contacts_on_lines(self.poly, &self.rays, p) {
                None => Ok((0.0, None, None, true)),
                Some(cs) => {
                    let q = quality(self.poly, &cs, mu, self.g.lambda, self.g.convention)?;
                    Ok((q, Some(cs), None, false))
                }
            },
            Hand::Jaw { gripper, pose } => {
                let jp = moved_jaw(&pose, c, p);
                let jg = jaw_grasp(self.poly, &gripper, &jp, mu, self.g.lambda)?;
                let miss = jg.contacts.is_empty();
                let cs = (!miss).then(|| jg.contacts.iter().map(|k| (k.edge, k.t)).collect());
                Ok((jg.quality, cs, Some(jp), miss))
            }
        }
    }

    /// A lower bound (≥ 0) on Q over every pose of the box `centre` ± `half` and μ ∈ `mu`
    /// (module docs).
    ///
    /// # Errors
    /// A centre or half-width not finite (or a half-width negative), a bad μ interval; as
    /// [`quality`].
    ///
    /// ```
    /// use grasp2d::geometry::contact::Convention;
    /// use grasp2d::robust::{grasp::Grasp, pose_worst::{Hand, PoseProblem}};
    /// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
    /// // Three friction fingers: left, right and bottom.
    /// let contacts = vec![(3, 0.5), (1, 0.5), (0, 0.5)];
    /// let g = Grasp { contacts, mu: 0.5, lambda: 1.0, convention: Convention::Exact };
    /// let problem = PoseProblem::new(&square, &Hand::Fingers, &g)?;
    /// let q = grasp2d::robust::grasp::quality(&square, &g.contacts, 0.5, 1.0, Convention::Exact)?;
    /// // At the nominal pose the bound is the grasp's Q; over a box of poses it is lower.
    /// let at_nominal = problem.bound([0.0; 3], [0.0; 3], [0.5, 0.5])?;
    /// let over_box = problem.bound([0.0; 3], [0.02, 0.02, 0.02], [0.5, 0.5])?;
    /// assert!(over_box <= at_nominal && at_nominal <= q * (1.0 + 1e-9));
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn bound(&self, centre: Pose, half: Pose, mu: [f64; 2]) -> Result<f64> {
        if !(centre.iter().all(|x| x.is_finite())
            && half.iter().all(|x| x.is_finite() && *x >= 0.0))
        {
            return Err(Error::invalid(
                "uncertainty.pose",
                format!(
                    "a box must be finite with non-negative half-widths, got {centre:?} ± {half:?}"
                ),
            ));
        }
        if !(mu[0].is_finite() && mu[1].is_finite() && mu[0] >= 0.0 && mu[0] <= mu[1]) {
            return Err(Error::invalid(
                "uncertainty.mu",
                format!("must be [lo, hi] with 0 <= lo <= hi, finite, got {mu:?}"),
            ));
        }
        let c = self.poly.center_of_mass();
        let eps = 1e-9 * self.poly.extent();
        let mut lists: Vec<Vec<Piece>> = Vec::with_capacity(self.lines.len());
        for &l in &self.lines {
            let b = band(l, c, centre, half, eps + 1e-9 * norm(sub(l.0, c)));
            match enclosure(self.poly, &b, self.touch) {
                Some(l) if !l.is_empty() => lists.push(l),
                _ => return Ok(0.0),
            }
        }
        let Some(count) = lists
            .iter()
            .try_fold(1usize, |acc, l| acc.checked_mul(l.len()))
            .filter(|&n| n <= MAX_PRODUCTS)
        else {
            return Ok(0.0);
        };
        let mut least = f64::INFINITY;
        for mut k in 0..count {
            let product: Vec<Piece> = lists
                .iter()
                .map(|l| {
                    let p = l[k % l.len()];
                    k /= l.len();
                    p
                })
                .collect();
            if let Hand::Jaw { gripper, .. } = self.hand {
                let seg = |p: &Piece| {
                    let e = self.poly.edge(p.edge);
                    (e.point_at(p.t0), e.point_at(p.t1))
                };
                let ((a, b), (p, q)) = (seg(&product[0]), seg(&product[1]));
                let widest = [
                    norm(sub(a, p)),
                    norm(sub(a, q)),
                    norm(sub(b, p)),
                    norm(sub(b, q)),
                ]
                .into_iter()
                .fold(0.0, f64::max);
                let narrowest = segment_distance(a, b, p, q);
                let tol = 1e-9 * self.poly.extent();
                // The opening |p₂ − p₁| of any pose of the box lies in [narrowest, widest].
                let too_narrow = gripper.min_opening > 0.0 && narrowest - tol < gripper.min_opening;
                if widest + tol > gripper.max_opening || too_narrow {
                    return Ok(0.0);
                }
            }
            let (b, _, _) = box_bound(
                self.poly,
                &product,
                mu,
                self.g.lambda,
                self.g.convention,
                self.slack,
            )?;
            least = least.min(b);
        }
        Ok(least.max(0.0))
    }
}

/// The worst case of `hand` holding `poly` (grasp `g`'s contacts for fingers; its μ, λ and
/// convention) over the pose box ±`half` and μ ∈ `mu` (or the grasp's), after `samples`
/// seeded uniform poses (module docs).
///
/// # Errors
/// A bad grasp, half-width, μ interval or limit, `samples` above 10⁶, a jaw pose with the
/// paper convention or finite pads ([`Error::InvalidInput`] naming `uncertainty.…`).
#[allow(clippy::too_many_arguments)]
///
/// ```
/// use grasp2d::geometry::contact::Convention;
/// use grasp2d::robust::{grasp::Grasp, pose_worst::{worst_pose, Hand}, worst::Limits};
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let contacts = vec![(3, 0.5), (1, 0.5), (0, 0.5)];
/// let g = Grasp { contacts, mu: 0.5, lambda: 1.0, convention: Convention::Exact };
/// let lim = Limits { tolerance: 0.05, ..Limits::default() };
/// let w = worst_pose(&square, &Hand::Fingers, &g, [0.02, 0.02, 0.02], None, &lim, 25, 1)?;
/// // A proved bound under the worst pose found, itself no better than the nominal grasp.
/// let q = grasp2d::robust::grasp::quality(&square, &g.contacts, 0.5, 1.0, Convention::Exact)?;
/// assert!(0.0 < w.quality_lower && w.quality_lower <= w.quality_upper);
/// assert!(w.quality_upper <= q * (1.0 + 1e-9));
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn worst_pose(
    poly: &Polygon,
    hand: &Hand,
    g: &Grasp,
    half: Pose,
    mu: Option<[f64; 2]>,
    lim: &Limits,
    samples: usize,
    seed: u64,
) -> Result<PoseWorst> {
    if !half.iter().all(|x| x.is_finite() && *x >= 0.0) {
        return Err(Error::invalid(
            "uncertainty.pose",
            format!("must be [dx, dy, dtheta], each finite and non-negative, got {half:?}"),
        ));
    }
    let far = 1e6 * poly.extent();
    if half[0] > far || half[1] > far {
        return Err(Error::invalid(
            "uncertainty.pose",
            format!("a translation beyond 10^6 times the polygon's extent ({far}) leaves the fingers nowhere near the object, got {half:?}"),
        ));
    }
    let [lo, hi] = mu.unwrap_or([g.mu, g.mu]);
    if !(lo.is_finite() && hi.is_finite() && lo >= 0.0 && lo <= hi) {
        return Err(Error::invalid(
            "uncertainty.mu",
            "must be [lo, hi], 0 <= lo <= hi, finite",
        ));
    }
    if samples > 1_000_000 {
        return Err(Error::invalid(
            "uncertainty.pose_samples",
            format!("must be at most 10^6, got {samples}"),
        ));
    }
    if !(lim.tolerance.is_finite() && lim.tolerance > 0.0 && lim.tolerance < 1.0) {
        return Err(Error::invalid(
            "uncertainty.tolerance",
            format!("must lie in (0, 1), got {}", lim.tolerance),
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
    let pb = PoseProblem::new(poly, hand, g)?;
    let slack = pb.slack;
    let r_all = pb.r_all;
    let start = Instant::now();
    let mut best = PoseWorst {
        quality_lower: 0.0,
        quality_upper: f64::INFINITY,
        certified: false,
        stop: Stop::Done,
        boxes: 0,
        pose: [0.0; 3],
        mu: lo,
        contacts: None,
        jaw: None,
        samples: 0,
        sampled_min: f64::INFINITY,
        sampled_mean: 0.0,
        misses: 0,
    };
    let consider = |best: &mut PoseWorst, p: Pose, m: f64, e: Eval| {
        if e.0 < best.quality_upper {
            best.quality_upper = e.0;
            best.pose = p;
            best.mu = m;
            best.contacts = e.1;
            best.jaw = e.2;
        }
    };
    // Samples: the centre, the eight corners at μ_lo, then uniform poses and μ (seeded).
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let unit = Uniform::new_inclusive(-1.0, 1.0)
        .map_err(|_| Error::invalid("uncertainty.pose", "bad range"))?;
    let mut fixed: Vec<(Pose, f64)> = vec![([0.0; 3], lo)];
    for k in 0..8 {
        let sgn = |b: usize| if k >> b & 1 == 1 { 1.0 } else { -1.0 };
        fixed.push(([sgn(0) * half[0], sgn(1) * half[1], sgn(2) * half[2]], lo));
    }
    let mut sum = 0.0;
    let total = fixed.len() + samples;
    for i in 0..total {
        let (p, m) = if i < fixed.len() {
            fixed[i]
        } else {
            let p = [
                half[0] * unit.sample(&mut rng),
                half[1] * unit.sample(&mut rng),
                half[2] * unit.sample(&mut rng),
            ];
            (p, lo + (hi - lo) * 0.5 * (1.0 + unit.sample(&mut rng)))
        };
        let e = pb.eval(p, m)?;
        best.samples += 1;
        best.misses += usize::from(e.3);
        sum += e.0;
        best.sampled_min = best.sampled_min.min(e.0);
        consider(&mut best, p, m, e);
    }
    best.sampled_mean = sum / best.samples as f64;
    // Branch and bound.
    let root_half = [half[0], half[1], half[2], 0.5 * (hi - lo)];
    let mut heap = BinaryHeap::new();
    let b = pb.bound([0.0; 3], half, [lo, hi])?;
    best.boxes = 1;
    heap.push(LeastFirst {
        bound: b,
        item: PoseBox {
            centre: [0.0; 3],
            half,
            mu: [lo, hi],
        },
    });
    let scale = poly.extent() + r_all;
    while let Some(bound) = heap.peek().map(|e| e.bound) {
        let inc = best.quality_upper;
        if bound >= inc - (lim.tolerance * inc).max(slack) {
            best.stop = Stop::Done;
            break;
        }
        if best.boxes >= lim.max_boxes {
            best.stop = Stop::Boxes;
            break;
        }
        if (best.boxes / 2).is_multiple_of(8)
            && lim
                .time_limit
                .is_some_and(|t| start.elapsed().as_secs_f64() >= t)
        {
            best.stop = Stop::Time;
            break;
        }
        let Some(top) = heap.pop() else { break };
        let bx = top.item;
        let widths = [
            bx.half[0],
            bx.half[1],
            bx.half[2],
            0.5 * (bx.mu[1] - bx.mu[0]),
        ];
        let dim = (0..4)
            .filter(|&i| root_half[i] > 0.0)
            .max_by(|&a, &b| (widths[a] / root_half[a]).total_cmp(&(widths[b] / root_half[b])));
        let tiny = |i: usize| {
            let unit = if i == 2 {
                1.0
            } else if i == 3 {
                1.0 + bx.mu[1]
            } else {
                scale
            };
            widths[i] <= crate::tolerances::MIN_BOX * unit
        };
        let Some(dim) = dim.filter(|&i| !tiny(i)) else {
            heap.push(top);
            best.stop = Stop::Resolution;
            break;
        };
        for sign in [-1.0, 1.0] {
            let (mut centre, mut h, mut mu) = (bx.centre, bx.half, bx.mu);
            if dim < 3 {
                h[dim] *= 0.5;
                centre[dim] += sign * h[dim];
            } else {
                let mid = 0.5 * (mu[0] + mu[1]);
                mu = if sign < 0.0 {
                    [mu[0], mid]
                } else {
                    [mid, mu[1]]
                };
            }
            let mc = 0.5 * (mu[0] + mu[1]);
            let e = pb.eval(centre, mc)?;
            consider(&mut best, centre, mc, e);
            let b = pb.bound(centre, h, mu)?;
            best.boxes += 1;
            heap.push(LeastFirst {
                bound: b.max(top.bound),
                item: PoseBox {
                    centre,
                    half: h,
                    mu,
                },
            });
        }
    }
    let least = heap.peek().map_or(best.quality_upper, |e| e.bound);
    best.quality_lower = least.max(0.0).min(best.quality_upper);
    let gap = best.quality_upper - best.quality_lower;
    best.certified = gap <= lim.tolerance * best.quality_upper || gap <= slack;
    Ok(best)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_square_pinch_under_pose_is_bracketed() {
        let lim = Limits {
            tolerance: 1e-2,
            ..Limits::default()
        };
        let sq = Polygon::new(vec![[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]], None).unwrap();
        let g = Grasp {
            contacts: vec![(0, 0.3), (2, 0.6), (1, 0.5)],
            mu: 0.5,
            lambda: 1.0,
            convention: Convention::Exact,
        };
        let w = worst_pose(
            &sq,
            &Hand::Fingers,
            &g,
            [0.02, 0.02, 0.02],
            None,
            &lim,
            100,
            0,
        )
        .unwrap();
        assert!(w.certified, "{w:?}");
        assert!(w.quality_lower > 0.0 && w.quality_lower <= w.sampled_min);
        let cs = w.contacts.clone().unwrap();
        assert_eq!(
            quality(&sq, &cs, w.mu, 1.0, Convention::Exact).unwrap(),
            w.quality_upper
        );
        // The jaw through y = 0.5 across the square.
        let hand = Hand::Jaw {
            gripper: ParallelJaw::new(3.0),
            pose: JawPose {
                angle: 0.0,
                offset: 0.5,
            },
        };
        let w = worst_pose(&sq, &hand, &g, [0.02, 0.02, 0.02], None, &lim, 100, 0).unwrap();
        assert!(w.certified && w.quality_lower > 0.0, "{w:?}");
        let jp = w.jaw.unwrap();
        let jg = jaw_grasp(&sq, &ParallelJaw::new(3.0), &jp, w.mu, 1.0).unwrap();
        assert_eq!(jg.quality, w.quality_upper);
        // Too narrow a gripper for some pose: the bound is 0 there.
        let tight = Hand::Jaw {
            gripper: ParallelJaw::new(2.0 + 1e-6),
            pose: JawPose {
                angle: 0.0,
                offset: 0.5,
            },
        };
        let w = worst_pose(&sq, &tight, &g, [0.0, 0.0, 0.05], None, &lim, 0, 0).unwrap();
        assert_eq!(w.quality_upper, 0.0);
        assert_eq!(w.quality_lower, 0.0);
    }
}
