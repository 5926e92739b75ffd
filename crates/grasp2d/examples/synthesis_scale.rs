//! `cargo run --release -p grasp2d --example synthesis_scale -- SHAPE N [MU FINGERS] [old]`:
//! `synthesis::synthesize` on a regular N-gon (`regular`), an N-edge star (`star`, radii 1
//! and 0.55 alternating) or blob (`blob`, a smooth random radius), margin 0 (λ 1,
//! tolerance 1e-3), printing Q, bound, stats and seconds; `old` runs the multiset search
//! instead (at most 100 edges). A development aid beside bench/synthesize_scale.py.
use grasp2d::synthesis::search::synthesize_by_multisets;
use grasp2d::synthesis::{synthesize, Rules};
use grasp2d::Polygon;
use std::f64::consts::PI;

fn outline(shape: &str, n: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|k| {
            let a = 2.0 * PI * k as f64 / n as f64;
            let r = match shape {
                "star" => {
                    if k % 2 == 0 {
                        1.0
                    } else {
                        0.55
                    }
                }
                "blob" => 1.0 + 0.25 * (3.0 * a).sin() + 0.15 * (5.0 * a + 1.0).cos(),
                _ => 1.0,
            };
            [r * a.cos(), r * a.sin()]
        })
        .collect()
}

fn main() -> Result<(), grasp2d::Error> {
    let args: Vec<String> = std::env::args().collect();
    let shape = args.get(1).map_or("regular", |s| s.as_str());
    let n: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(64);
    let mu: f64 = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(0.0);
    let fingers: usize = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(4);
    let old = args.iter().any(|a| a == "old");
    let polygon = Polygon::new(outline(shape, n), None)?;
    let rules = Rules {
        mu,
        fingers,
        time_limit: Some(60.0),
        ..Rules::default()
    };
    let a = if old {
        synthesize_by_multisets(&polygon, &rules)?
    } else {
        synthesize(&polygon, &rules)?
    };
    println!(
        "{shape} {n} mu {mu} fingers {fingers}: Q {:.6} bound {:.6} certified {} box_limit {} timed_out {} | nodes {} sets opened {} boxes {} unbalanced {} | {:.3} s",
        a.quality,
        a.upper_bound,
        a.certified,
        a.box_limit_reached,
        a.timed_out,
        a.stats.nodes,
        a.stats.solved,
        a.stats.boxes,
        a.stats.unbalanced,
        a.stats.seconds
    );
    Ok(())
}
