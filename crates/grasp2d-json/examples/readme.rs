// The paper prints its angles to four decimals, π/2 among them.
#![allow(clippy::approx_constant)]

use grasp2d::fourth_finger::{solve, Problem};

fn main() -> grasp2d::Result<()> {
    // (α, τ) of fingers 1-3, then α4 and [τ_min, τ_max] of the fourth edge; λ = 1, no margin.
    let problem = Problem::new(
        [(0.0, 0.2), (2.774, 1.0), (1.5708, 0.4)],
        4.112,
        [-2.463, -0.160],
    );
    let s = solve(&problem)?;
    println!(
        "τ4 = {:?}, Q = {:.4}, case {}",
        s.tau_opt, s.quality, s.case
    );

    // The JSON front end that the command line and the Python package use.
    let answer = grasp2d_json::run(
        "fourth-finger",
        r#"{"fingers": [{"alpha": 0, "tau": 0.2}, {"alpha": 2.774, "tau": 1}, {"alpha": 1.5708, "tau": 0.4}],
            "fourth": {"alpha": 4.112, "tau_min": -2.463, "tau_max": -0.16}}"#,
    )?;
    println!("{answer}");
    Ok(())
}
