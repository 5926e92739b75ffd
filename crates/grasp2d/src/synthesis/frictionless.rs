//! Boxes of four frictionless contacts: the analytic fourth finger as the lower bound, the
//! support bound of [`crate::synthesis::bound`] as the upper (docs/synthesis.md, "The search",
//! step 3).

use crate::error::Result;
use crate::fourth_finger::{solve_brief, Finger, Problem};
use crate::geometry::polygon::Edge;
use crate::geometry::wrench::Wrench;
use crate::metrics::quality::tetrahedron_quality;
use crate::synthesis::balance::{balance_rays, cannot_balance};
use crate::synthesis::bound::{face_normals, q_f_cap, TorqueBox};
use crate::synthesis::hierarchy::Leaf;
use crate::synthesis::problem::{Contact, Grasp};
use crate::synthesis::queue::{BoxSearch, Incumbents, Node};

/// How far (relative) below its edge set's incumbent the solve's Q of a grasp may be and the
/// grasp still be recorded: the solve's Q and [`tetrahedron_quality`] round differently.
const RECHECK: f64 = 1e-6;

/// Most fourth-finger solves one [`Frictionless::ascend`] makes.
const ASCENT_STEPS: usize = 200;

/// The usable edges, the edge sets and the incumbents of a frictionless search.
pub(crate) struct Frictionless {
    pub edges: Vec<Edge>,
    /// (cos α, sin α) of each edge, computed once (the cosines were an eighth of the time).
    pub dirs: Vec<[f64; 2]>,
    /// Edge indices (into `edges`) of each multiset, non-decreasing.
    pub sets: Vec<[u32; 4]>,
    pub lambda: f64,
    pub margin: f64,
    pub found: Incumbents,
    /// Skip the fourth-finger solve of a box whose bound already falls to the incumbent (only when one grasp is asked: the solve also feeds
    /// the other edge sets' grasps of `top`).
    pub skip_dominated: bool,
    /// The Q found by the last evaluation.
    pub last: f64,
    /// Evaluating the halves of a box halved along the fourth torque: the first three
    /// torques' centre is the halved box's, so the fourth-finger solve would find its grasp
    /// (already recorded) again; its Q.
    pub same_solve: Option<f64>,
    /// Climb each new incumbent to a local optimum ([`Frictionless::ascend`]).
    pub climb: bool,
}

impl Frictionless {
    fn forces(&self, set: u32) -> [[f64; 2]; 4] {
        self.sets[set as usize].map(|e| self.dirs[e as usize])
    }

    /// The wrenches at torques `tau`, as [`crate::geometry::wrench::wrench`] gives them.
    fn wrenches(&self, set: u32, tau: &[f64; 4]) -> [Wrench; 4] {
        let s = self.sets[set as usize];
        std::array::from_fn(|i| {
            let [c, sn] = self.dirs[s[i] as usize];
            [c, sn, self.lambda * tau[i]]
        })
    }

    /// The grasp at torques `tau` of edge set `set`.
    pub fn grasp(&self, set: u32, tau: [f64; 4]) -> Grasp {
        let s = self.sets[set as usize];
        let contacts = (0..4)
            .map(|i| {
                let e = &self.edges[s[i] as usize];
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
        let wrenches = self.wrenches(set, &tau);
        Grasp {
            quality: tetrahedron_quality(&wrenches),
            // The search's answer sets these (search::answer).
            upper_bound: 0.0,
            certified: false,
            contacts,
            wrenches: wrenches.to_vec(),
        }
    }
}

impl BoxSearch for Frictionless {
    fn dims(&self) -> usize {
        4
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

    fn halves_of(&mut self, dim: Option<usize>, lower: f32) {
        // The solve places the fourth finger anywhere on its edge, whatever the box's
        // interval for it: halving that interval leaves the solve's problem unchanged.
        self.same_solve = (dim == Some(3)).then_some(f64::from(lower));
    }

    /// The fourth-finger solve at the centre of the first three torques (the lower bound),
    /// then the support bound with the normals at the centre and at that grasp.
    fn evaluate(&mut self, set: u32, lo: [f64; 4], hi: [f64; 4], cap: f64) -> Result<f64> {
        let s = self.sets[set as usize];
        self.last = 0.0;
        let centre: [f64; 4] = std::array::from_fn(|i| 0.5 * (lo[i] + hi[i]));
        let half: [f64; 4] = std::array::from_fn(|i| 0.5 * (hi[i] - lo[i]));
        let e4 = &self.edges[s[3] as usize];
        let problem = Problem {
            fingers: std::array::from_fn(|i| Finger {
                alpha: self.edges[s[i] as usize].alpha,
                tau: centre[i],
            }),
            alpha4: e4.alpha,
            tau_range: e4.tau_range(),
            lambda: self.lambda,
            margin: self.margin,
        };
        let tbox = TorqueBox {
            forces: self.forces(set),
            centre,
            half,
            lambda: self.lambda,
        };
        let (normals, n) = tbox.hull_normals();
        let bound = tbox.bound(&normals[..n], cap);
        if self.skip_dominated && bound <= self.found.best {
            // The queue drops the box: no grasp in it can beat the incumbent.
            return Ok(bound);
        }
        if let Some(q) = self.same_solve {
            self.last = q;
            return Ok(bound);
        }
        // Without the candidates' and internal bounds' lists (same τ₄ and Q, no allocation).
        let solution = solve_brief(&problem)?;
        if let Some(t4) = solution.tau_opt {
            let tau = [centre[0], centre[1], centre[2], t4];
            // The solve's own Q (its face distances) says whether the grasp can improve its
            // edge set's incumbent; only then is the reported Q (exact predicates) computed.
            self.last = solution.quality;
            let set_best = self.found.per_set[set as usize].map_or(f64::NEG_INFINITY, |(q, _)| q);
            if solution.quality >= set_best * (1.0 - RECHECK) {
                let q = tetrahedron_quality(&self.wrenches(set, &tau));
                self.last = q;
                // A new incumbent is climbed first (hierarchy only: the multiset search's
                // answers stay as they were).
                let (tau, q) = if self.climb && q > self.found.best {
                    self.ascend(set, tau, q)?
                } else {
                    (tau, q)
                };
                self.found.record(set, tau, q);
            }
        }
        Ok(bound)
    }
}

impl crate::synthesis::hierarchy::Leaves for Frictionless {
    fn fingers(&self) -> usize {
        4
    }

    fn lambda(&self) -> f64 {
        self.lambda
    }

    fn add_set(&mut self, s: [u32; 4]) -> Result<Leaf> {
        let alphas = s.map(|e| self.edges[e as usize].alpha);
        let qf = q_f_cap(&alphas);
        if qf <= 0.0 {
            return Ok(Leaf::NoSpan);
        }
        let (rays, m) = balance_rays(&s.map(|e| self.dirs[e as usize]));
        let rooms = s.map(|e| self.room(e));
        let lo = rooms.map(|r| r[0]);
        let hi = rooms.map(|r| r[1]);
        if cannot_balance(&rays[..m], &lo, &hi) {
            return Ok(Leaf::Unbalanced);
        }
        let set = u32::try_from(self.sets.len())
            .map_err(|_| crate::error::Error::invalid("polygon", "too many edge sets to search"))?;
        self.sets.push(s);
        self.found.push_set(s.map(|e| self.edges[e as usize].index));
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
        let rooms = s.map(|e| self.room(e));
        let tbox = TorqueBox {
            forces: s.map(|e| self.dirs[e as usize]),
            centre: rooms.map(|r| 0.5 * (r[0] + r[1])),
            half: rooms.map(|r| 0.5 * (r[1] - r[0])),
            lambda: self.lambda,
        };
        let (normals, n) = tbox.hull_normals();
        out.extend_from_slice(&normals[..n]);
        Ok(())
    }

    fn try_corners(&mut self, set: u32) -> Result<()> {
        Frictionless::try_corners(self, set)
    }

    fn sample(&self, s: [u32; 4], at: [f64; 4]) -> Result<f64> {
        // The solve's own Q (face distances): a ranking only (a failed solve ranks last).
        if q_f_cap(&s.map(|e| self.edges[e as usize].alpha)) <= 0.0 {
            return Ok(0.0);
        }
        let problem = self.problem(s, self.at(s, at));
        Ok(solve_brief(&problem).map_or(0.0, |x| x.quality))
    }

    fn try_grasp(&mut self, set: u32, at: [f64; 4]) -> Result<()> {
        let t3 = self.at(self.sets[set as usize], at);
        if let Some((tau, q)) = self.solved(set, t3)? {
            if q > 0.0 {
                self.record_climbed(set, tau, q)?;
            }
        }
        Ok(())
    }

    fn best_normals(&self, out: &mut Vec<Wrench>) -> Result<()> {
        if let Some((set, tau)) = self.found.best_at {
            face_normals(&self.wrenches(set, &tau), out);
        }
        Ok(())
    }
}

impl Frictionless {
    /// The grasp of `set` with the first three torques `t3` and the fourth placed by the
    /// fourth-finger solve, and its Q (`tetrahedron_quality`); None when it has none.
    fn solved(&self, set: u32, t3: [f64; 3]) -> Result<Option<([f64; 4], f64)>> {
        let solution = solve_brief(&self.problem(self.sets[set as usize], t3))?;
        Ok(solution.tau_opt.map(|t4| {
            let tau = [t3[0], t3[1], t3[2], t4];
            (tau, tetrahedron_quality(&self.wrenches(set, &tau)))
        }))
    }

    /// The corners of the first three torques' box of `set` (the fourth solved), recorded;
    /// the best climbed by [`Frictionless::ascend`] when it beats the incumbent. For shapes
    /// whose box centres hold no force-closure grasp (a regular polygon's optimum puts the
    /// fingers at the edges' ends).
    pub fn try_corners(&mut self, set: u32) -> Result<()> {
        let s = self.sets[set as usize];
        let rooms = s.map(|e| self.room(e));
        let mut best: Option<([f64; 4], f64)> = None;
        for mask in 0..8u32 {
            let t3: [f64; 3] = std::array::from_fn(|i| rooms[i][((mask >> i) & 1) as usize]);
            if let Some((tau, q)) = self.solved(set, t3)? {
                if q > 0.0 && best.is_none_or(|b| q > b.1) {
                    best = Some((tau, q));
                }
            }
        }
        if let Some((tau, q)) = best {
            self.record_climbed(set, tau, q)?;
        }
        Ok(())
    }

    /// The grasp `tau` of `set` (Q `q`) recorded, climbed first by [`Frictionless::ascend`]
    /// when it beats the incumbent.
    fn record_climbed(&mut self, set: u32, tau: [f64; 4], q: f64) -> Result<()> {
        let (tau, q) = if q > self.found.best {
            self.ascend(set, tau, q)?
        } else {
            (tau, q)
        };
        self.found.record(set, tau, q);
        Ok(())
    }

    /// The fourth-finger problem of edge set `s` with the first three torques `t3`.
    fn problem(&self, s: [u32; 4], t3: [f64; 3]) -> Problem {
        let e4 = &self.edges[s[3] as usize];
        Problem {
            fingers: std::array::from_fn(|i| Finger {
                alpha: self.edges[s[i] as usize].alpha,
                tau: t3[i],
            }),
            alpha4: e4.alpha,
            tau_range: e4.tau_range(),
            lambda: self.lambda,
            margin: self.margin,
        }
    }

    /// The first three torques of edge set `s` at fractions `at` of their rooms.
    fn at(&self, s: [u32; 4], at: [f64; 4]) -> [f64; 3] {
        let rooms = s.map(|e| self.room(e));
        std::array::from_fn(|i| rooms[i][0] + at[i] * (rooms[i][1] - rooms[i][0]))
    }

    /// A pattern search from the grasp `tau` of `set` (Q `q`): each of the first three
    /// torques moved by ± a step within its room while Q (the fourth solved) rises, the step
    /// halved when none does, from 1/16 of the widest room down to 10⁻⁹ of it, at most
    /// [`ASCENT_STEPS`] solves. The grasp reached and its Q, at least `q`.
    fn ascend(&self, set: u32, mut tau: [f64; 4], mut q: f64) -> Result<([f64; 4], f64)> {
        let s = self.sets[set as usize];
        let rooms = s.map(|e| self.room(e));
        let widest = (0..3).fold(0.0_f64, |m, i| m.max(rooms[i][1] - rooms[i][0]));
        let mut step = widest / 16.0;
        let mut tried = 0;
        while step > 1e-9 * widest && tried < ASCENT_STEPS {
            let mut moved = false;
            for i in 0..3 {
                for dir in [1.0, -1.0] {
                    let mut t3 = [tau[0], tau[1], tau[2]];
                    t3[i] = (t3[i] + dir * step).clamp(rooms[i][0], rooms[i][1]);
                    if t3[i] == tau[i] {
                        continue;
                    }
                    tried += 1;
                    if let Some((t, qt)) = self.solved(set, t3)? {
                        if qt > q {
                            (tau, q, moved) = (t, qt, true);
                        }
                    }
                }
            }
            if !moved {
                step *= 0.5;
            }
        }
        Ok((tau, q))
    }

    /// The contact-torque interval of searched edge `e`, the margin kept.
    fn room(&self, e: u32) -> [f64; 2] {
        let [lo, hi] = self.edges[e as usize].tau_range();
        [lo + self.margin, hi - self.margin]
    }
}
