//! The two searches of the boxes of each edge set, frictionless and with friction, seen alike
//! by the set-up that runs either on the multisets or on the hierarchy of arcs
//! (`search::per_set`, docs/synthesis.md, "The search").

use crate::error::Result;
use crate::geometry::polygon::Edge;
use crate::synthesis::arcs::Families;
use crate::synthesis::edge_sets::{edge_sets, friction_sets, EdgeSets};
use crate::synthesis::friction::Friction;
use crate::synthesis::frictionless::Frictionless;
use crate::synthesis::hierarchy::Leaves;
use crate::synthesis::problem::Grasp;
use crate::synthesis::queue::Incumbents;
use std::sync::atomic::AtomicBool;

/// The contact-torque interval of an edge with the margin applied.
pub(crate) fn room(e: &Edge, margin: f64) -> [f64; 2] {
    let [lo, hi] = e.tau_range();
    [lo + margin, hi - margin]
}

/// What `search::per_set` needs of a search of the boxes of each edge set, frictionless or with
/// friction, beyond what the queue and the hierarchy ask.
pub(crate) trait PerSet: Leaves {
    /// Every multiset of the searched edges, with the root boxes (the multiset front).
    fn multisets(&self, cancel: &AtomicBool) -> Result<EdgeSets>;
    /// Per searched edge, its primitive forces: direction and torque range (the arcs' tree).
    fn families(&self) -> Vec<Families>;
    /// Where the edge sets and the incumbents are kept.
    fn sets_and_found(&mut self) -> (&mut Vec<[u32; 4]>, &mut Incumbents);
    /// The grasp of edge set `set` at torques `tau`, on the searched edges.
    fn grasp_at(&self, set: u32, tau: [f64; 4]) -> Result<Grasp>;
}

impl PerSet for Frictionless {
    fn multisets(&self, cancel: &AtomicBool) -> Result<EdgeSets> {
        let alphas: Vec<f64> = self.edges.iter().map(|e| e.alpha).collect();
        let rooms: Vec<[f64; 2]> = self.edges.iter().map(|e| room(e, self.margin)).collect();
        edge_sets(&alphas, &self.dirs, &rooms, cancel)
    }

    fn families(&self) -> Vec<Families> {
        // One frictionless force per edge: the normal, with the room's torques.
        self.edges
            .iter()
            .map(|e| vec![(e.alpha, room(e, self.margin))])
            .collect()
    }

    fn sets_and_found(&mut self) -> (&mut Vec<[u32; 4]>, &mut Incumbents) {
        (&mut self.sets, &mut self.found)
    }

    fn grasp_at(&self, set: u32, tau: [f64; 4]) -> Result<Grasp> {
        Ok(self.grasp(set, tau))
    }
}

impl PerSet for Friction {
    fn multisets(&self, cancel: &AtomicBool) -> Result<EdgeSets> {
        friction_sets(&self.edges, self.fingers, cancel)
    }

    fn families(&self) -> Vec<Families> {
        // Per edge, the right and the left primitive: direction and torque range (a·τ_n ± b
        // is monotone in τ_n: its values at the room's ends).
        self.edges
            .iter()
            .map(|f| {
                f.prims
                    .iter()
                    .map(|p| {
                        let (a, b) = (p.torque(f.room[0]), p.torque(f.room[1]));
                        (p.theta, [a.min(b), a.max(b)])
                    })
                    .collect()
            })
            .collect()
    }

    fn sets_and_found(&mut self) -> (&mut Vec<[u32; 4]>, &mut Incumbents) {
        (&mut self.sets, &mut self.found)
    }

    fn grasp_at(&self, set: u32, tau: [f64; 4]) -> Result<Grasp> {
        self.grasp(set, tau)
    }
}
