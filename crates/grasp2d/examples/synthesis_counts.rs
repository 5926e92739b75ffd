//! `cargo run --release -p grasp2d --example synthesis_counts -- [OUTLINE] [RUNS] [MU FINGERS]`:
//! `synthesis::synthesize` on the outlines of bench/synthesize.py (margin 0.02, λ 1, tolerance
//! 1e-3), printing the answer's Q, bound and stats. OUTLINE is `star` (30 edges, the default),
//! `gear`, `blob`, or `star8` … `star64`; MU > 0 asks FINGERS friction fingers. For counting
//! instructions, which the shared machines' wall time cannot (docs/synthesis.md, "Benchmark"):
//!
//! ```sh
//! valgrind --tool=callgrind target/release/examples/synthesis_counts gear
//! ```
use grasp2d::synthesis::{synthesize, Rules};
use grasp2d::Polygon;
use std::f64::consts::PI;

/// bench/synthesize.py's star: vertices at radius 1 and `inner` alternating.
fn star(edges: usize, inner: f64) -> Vec<[f64; 2]> {
    (0..edges)
        .map(|k| {
            let r = if k % 2 == 0 { 1.0 } else { inner };
            let a = PI * k as f64 / (edges / 2) as f64;
            [r * a.cos(), r * a.sin()]
        })
        .collect()
}

/// bench/synthesize.py's gear: square teeth on a disc, 4·teeth edges.
fn gear(teeth: usize) -> Vec<[f64; 2]> {
    let mut p = Vec::new();
    for i in 0..teeth {
        let a0 = 2.0 * PI * i as f64 / teeth as f64;
        let w = PI / teeth as f64 / 2.0;
        for (a, r) in [
            (a0 - w, 0.6),
            (a0 - w * 0.6, 1.0),
            (a0 + w * 0.6, 1.0),
            (a0 + w, 0.6),
        ] {
            p.push([r * a.cos(), r * a.sin()]);
        }
    }
    p
}

/// bench/synthesize.py's `blob(32)` (seed 3), its vertices as numpy computed them.
const BLOB: &[[f64; 2]] = &[
    [1.2950821561733152, 0.0],
    [1.0498987363771168, 0.20883784316168374],
    [0.7802804503837706, 0.3232027450035447],
    [0.5869143978103445, 0.3921636629041415],
    [0.49461477213647415, 0.4946147721364741],
    [0.44422545248991246, 0.6648303721190874],
    [0.35497340911136155, 0.856981618558462],
    [0.19579664627673907, 0.9843362122528453],
    [6.084272815839376e-17, 0.9936371564561283],
    [-0.17951972291755897, 0.9025065926389343],
    [-0.3194965455442327, 0.7713328933842399],
    [-0.43334956001025854, 0.6485534487599076],
    [-0.5447866337435675, 0.5447866337435676],
    [-0.6687440174242558, 0.44684046667921906],
    [-0.8157573139508992, 0.3378977430435094],
    [-0.9952219326020386, 0.1979619506820303],
    [-1.1947384329591282, 1.463132597741721e-16],
    [-1.355511704030993, -0.26962804205963925],
    [-1.3874693352359928, -0.5747086160315305],
    [-1.2318806662346362, -0.8231163456437771],
    [-0.9195987902366212, -0.9195987902366209],
    [-0.5627754710405775, -0.8422530130461133],
    [-0.27784895931392306, -0.6707867258669221],
    [-0.10609875656645149, -0.5333944689519671],
    [-9.488727277339691e-17, -0.5165422544114278],
    [0.12237567992563124, -0.6152240885658782],
    [0.3133258228810515, -0.7564354510411442],
    [0.5736513635202306, -0.8585299364052933],
    [0.8694269286295272, -0.8694269286295276],
    [1.1500510466207245, -0.7684395418686998],
    [1.3519924716688638, -0.5600136179915669],
    [1.4101885078060703, -0.28050393453929345],
];

fn main() -> Result<(), grasp2d::Error> {
    let args: Vec<String> = std::env::args().collect();
    let outline = args.get(1).map_or("star", String::as_str);
    let runs: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1);
    let vertices = match outline {
        "gear" => gear(5),
        "blob" => BLOB.to_vec(),
        "star8" => star(8, 0.55),
        "star16" => star(16, 0.55),
        "star32" => star(32, 0.55),
        "star64" => star(64, 0.55),
        _ => star(30, 0.55),
    };
    let polygon = Polygon::new(vertices, None)?;
    let mut rules = Rules {
        margin: 0.02,
        lambda: 1.0,
        ..Rules::default()
    };
    if let Some(mu) = args.get(3).and_then(|s| s.parse().ok()) {
        rules.mu = mu;
        rules.fingers = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(4);
    }
    for _ in 0..runs {
        let a = synthesize(&polygon, &rules)?;
        let s = a.stats;
        println!(
            "{outline}: Q {:.6} bound {:.6} certified {} edge sets {} solved {} pruned {} unbalanced {} boxes {} seconds {:.4}",
            a.quality, a.upper_bound, a.certified, s.edge_sets, s.solved, s.pruned_by_bound,
            s.unbalanced, s.boxes, s.seconds
        );
    }
    Ok(())
}
