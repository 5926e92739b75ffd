//! Sampled estimates of a grasp's robustness under a stated distribution (issue 23, item 3),
//! beside the certified worst case, to compare with Dex-Net's robust Ferrari–Canny metric (the
//! mean Q over 25 samples, with no error bound).
//!
//! Each sample moves every contact independently along its ring
//! ([`crate::robust::arc::displaced`]) and draws μ:
//!
//! * **uniform**: displacement uniform on [−δ_i, δ_i], μ uniform on [lo, hi] (the worst-case
//!   set itself);
//! * **normal**: displacement N(0, σ_i²) (unbounded: a walk may pass several vertices), μ
//!   N(μ₀, σ_μ²) clipped at 0.
//!
//! Two intervals at confidence 1 − α, both exact (not asymptotic):
//!
//! * the probability of force closure, k of n samples: **Clopper–Pearson**, the Beta(α/2; k,
//!   n − k + 1) and Beta(1 − α/2; k + 1, n − k) quantiles (statrs);
//! * the mean Q: **Hoeffding**. Q ∈ [0, 1] for every grasp (the forces are unit vectors, so the
//!   ball of radius Q inside the hull projects into the unit disc), so P(|Q̄ − E Q| ≥ h) ≤
//!   2·exp(−2nh²), and the half-width at confidence 1 − α is h = √(ln(2/α)/(2n)). Hence the
//!   number of samples for a half-width h: n = ⌈ln(2/α)/(2h²)⌉ ([`samples_for`]; 18 445 for
//!   h = 0.01 at 95 %). The same n bounds the force-closure estimate (a Bernoulli variable is in
//!   [0, 1] too); Clopper–Pearson is reported, never wider than that.
//!
//! The stream is ChaCha8 seeded by the caller's seed: the same seed gives the same samples on
//! every platform.

use crate::error::{Error, Result};
use crate::geometry::polygon::Polygon;
use crate::robust::arc::displaced;
use crate::robust::grasp::{quality, Contact, Grasp};
use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution as _, Normal, Uniform};
use statrs::distribution::{Beta, ContinuousCDF};

/// The distribution of the perturbations.
#[derive(Debug, Clone, PartialEq)]
pub enum Distribution {
    /// Displacements uniform on [−δ_i, δ_i], μ uniform on [lo, hi].
    Uniform {
        /// δ_i per contact.
        contact: Vec<f64>,
        /// μ's interval (lo = hi: fixed).
        mu: [f64; 2],
    },
    /// Displacements N(0, σ_i²), μ N(μ₀, σ_μ²) clipped at 0 (μ₀ the grasp's).
    Normal {
        /// σ_i per contact.
        contact: Vec<f64>,
        /// σ_μ (0: μ fixed).
        mu: f64,
    },
}

/// Sampled estimates ([`estimate`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Estimate {
    /// Samples drawn.
    pub samples: usize,
    /// The confidence 1 − α of the intervals.
    pub confidence: f64,
    /// Samples that were force closure.
    pub force_closure: usize,
    /// The fraction that were.
    pub p_force_closure: f64,
    /// Its Clopper–Pearson interval.
    pub p_interval: [f64; 2],
    /// The mean Q.
    pub mean_quality: f64,
    /// Its Hoeffding interval (within [0, 1]).
    pub mean_interval: [f64; 2],
    /// The least Q sampled (an upper bound on the worst case, not a certificate).
    pub min_quality: f64,
}

/// The number of samples whose Hoeffding interval on a quantity in [0, 1] has half-width
/// `half_width` at confidence `confidence`: ⌈ln(2/α)/(2h²)⌉ (module docs).
///
/// # Errors
/// `half_width` not in (0, 1] or `confidence` not in (0, 1).
///
/// ```
/// use grasp2d::robust::sampling::samples_for;
/// // Hoeffding: n ≥ ln(2/(1 − c)) / (2 h²).
/// let n = samples_for(0.05, 0.95)?;
/// assert_eq!(n, ((2.0f64 / 0.05).ln() / (2.0 * 0.05 * 0.05)).ceil() as usize);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn samples_for(half_width: f64, confidence: f64) -> Result<usize> {
    check_confidence(confidence)?;
    if !(half_width > 0.0 && half_width <= 1.0) {
        return Err(Error::invalid(
            "probability.width",
            format!("must lie in (0, 2], got {}", 2.0 * half_width),
        ));
    }
    let alpha = 1.0 - confidence;
    Ok(((2.0 / alpha).ln() / (2.0 * half_width * half_width)).ceil() as usize)
}

fn check_confidence(c: f64) -> Result<()> {
    if !(c > 0.0 && c < 1.0) {
        return Err(Error::invalid(
            "probability.confidence",
            format!("must lie in (0, 1), got {c}"),
        ));
    }
    Ok(())
}

/// The Clopper–Pearson interval of k successes in n trials at confidence 1 − α.
///
/// ```
/// use grasp2d::robust::sampling::clopper_pearson;
/// let [lo, hi] = clopper_pearson(50, 100, 0.95)?;
/// assert!(lo < 0.5 && 0.5 < hi && hi - lo < 0.25);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn clopper_pearson(k: usize, n: usize, confidence: f64) -> Result<[f64; 2]> {
    check_confidence(confidence)?;
    if n == 0 || k > n {
        return Err(Error::invalid("samples", format!("{k} of {n}")));
    }
    let a = 1.0 - confidence;
    let (kf, nf) = (k as f64, n as f64);
    let quantile = |p: f64, s: f64, t: f64| -> Result<f64> {
        Beta::new(s, t)
            .map(|b| b.inverse_cdf(p))
            .map_err(|e| Error::invalid("samples", format!("beta quantile: {e}")))
    };
    let lo = if k == 0 {
        0.0
    } else {
        quantile(a / 2.0, kf, nf - kf + 1.0)?
    };
    let hi = if k == n {
        1.0
    } else {
        quantile(1.0 - a / 2.0, kf + 1.0, nf - kf)?
    };
    Ok([lo, hi])
}

/// Most samples [`estimate`] draws.
pub const MAX_SAMPLES: usize = 1_000_000;

/// Draw `samples` perturbed grasps of `g` from `dist` (seeded by `seed`) and estimate the
/// probability of force closure and the mean Q (module docs).
///
/// # Errors
/// A negative or non-finite δ, σ or μ bound, a count of radii unlike the contacts, `samples`
/// 0 or above [`MAX_SAMPLES`], `confidence` not in (0, 1), and the grasp's own errors.
///
/// ```
/// use grasp2d::geometry::contact::Convention;
/// use grasp2d::robust::{grasp::Grasp, sampling::{estimate, Distribution}};
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let g = Grasp { contacts: vec![(3, 0.5), (1, 0.5)], mu: 0.5, lambda: 1.0, convention: Convention::Exact };
/// let d = Distribution::Uniform { contact: vec![0.05, 0.05], mu: [0.5, 0.5] };
/// let e = estimate(&square, &g, &d, 200, 0.95, 7)?;
/// // Sliding 0.05 along opposite sides keeps the pinch well inside its cones: always closure.
/// assert_eq!(e.force_closure, 200);
/// assert!(e.p_interval[0] > 0.9 && e.min_quality > 0.0);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn estimate(
    poly: &Polygon,
    g: &Grasp,
    dist: &Distribution,
    samples: usize,
    confidence: f64,
    seed: u64,
) -> Result<Estimate> {
    g.validate(poly)?;
    check_confidence(confidence)?;
    if samples == 0 || samples > MAX_SAMPLES {
        return Err(Error::invalid(
            "probability.samples",
            format!(
                "must lie in 1..={MAX_SAMPLES}, got {samples} (a width w asks for \
                 ceil(ln(2/alpha)/(2 (w/2)^2)) samples)"
            ),
        ));
    }
    let radii = match dist {
        Distribution::Uniform { contact, .. } | Distribution::Normal { contact, .. } => contact,
    };
    if radii.len() != g.contacts.len() || radii.iter().any(|d| !(d.is_finite() && *d >= 0.0)) {
        return Err(Error::invalid(
            "probability",
            "needs one finite non-negative spread per contact",
        ));
    }
    let bad_mu = |what: &str| Error::invalid("probability.mu", what.to_string());
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let unit = Uniform::new_inclusive(-1.0, 1.0).map_err(|_| bad_mu("uniform"))?;
    let normal = Normal::new(0.0, 1.0).map_err(|_| bad_mu("normal"))?;
    match dist {
        Distribution::Uniform { mu: [lo, hi], .. } => {
            if !(lo.is_finite() && hi.is_finite() && *lo >= 0.0 && lo <= hi) {
                return Err(bad_mu("must be [lo, hi] with 0 <= lo <= hi"));
            }
        }
        Distribution::Normal { mu, .. } => {
            if !(mu.is_finite() && *mu >= 0.0) {
                return Err(bad_mu("its sigma must be finite and non-negative"));
            }
        }
    }
    let (mut fc, mut sum, mut least) = (0usize, 0.0f64, f64::INFINITY);
    let mut moved: Vec<Contact> = g.contacts.clone();
    for _ in 0..samples {
        for (i, &(e, t)) in g.contacts.iter().enumerate() {
            let s = match dist {
                Distribution::Uniform { .. } => radii[i] * unit.sample(&mut rng),
                Distribution::Normal { .. } => radii[i] * normal.sample(&mut rng),
            };
            moved[i] = displaced(poly, e, t, s)?;
        }
        let mu = match dist {
            Distribution::Uniform { mu: [lo, hi], .. } => {
                lo + (hi - lo) * 0.5 * (1.0 + unit.sample(&mut rng))
            }
            Distribution::Normal { mu: s, .. } => (g.mu + s * normal.sample(&mut rng)).max(0.0),
        };
        let q = quality(poly, &moved, mu, g.lambda, g.convention)?;
        if q > 0.0 {
            fc += 1;
        }
        sum += q;
        least = least.min(q);
    }
    let n = samples as f64;
    let mean = sum / n;
    let h = ((2.0 / (1.0 - confidence)).ln() / (2.0 * n)).sqrt();
    Ok(Estimate {
        samples,
        confidence,
        force_closure: fc,
        p_force_closure: fc as f64 / n,
        p_interval: clopper_pearson(fc, samples, confidence)?,
        mean_quality: mean,
        mean_interval: [(mean - h).max(0.0), (mean + h).min(1.0)],
        min_quality: least,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sample_counts_and_intervals() {
        // ln(40)/(2·0.01²) = 18 444.4.
        assert_eq!(samples_for(0.01, 0.95).unwrap(), 18_445);
        assert!(samples_for(0.0, 0.95).is_err() && samples_for(0.1, 1.0).is_err());
        // Clopper–Pearson, known values: 0 of 10 at 95 % is [0, 1 − 0.025^(1/10)].
        let [lo, hi] = clopper_pearson(0, 10, 0.95).unwrap();
        assert_eq!(lo, 0.0);
        assert!((hi - (1.0 - 0.025f64.powf(0.1))).abs() < 1e-9, "{hi}");
        // n of n: [0.025^(1/n), 1].
        let [lo, hi] = clopper_pearson(20, 20, 0.95).unwrap();
        assert!((lo - 0.025f64.powf(1.0 / 20.0)).abs() < 1e-9 && hi == 1.0);
        // 5 of 10: the tabulated [0.1871, 0.8129].
        let [lo, hi] = clopper_pearson(5, 10, 0.95).unwrap();
        assert!(
            (lo - 0.18709).abs() < 1e-4 && (hi - 0.81291).abs() < 1e-4,
            "{lo} {hi}"
        );
    }

    #[test]
    fn estimates_are_seeded_and_bracket_the_nominal() {
        let sq = Polygon::new(vec![[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]], None).unwrap();
        let g = Grasp {
            contacts: vec![(0, 0.3), (2, 0.4), (1, 0.5)],
            mu: 0.5,
            lambda: 1.0,
            convention: crate::geometry::contact::Convention::Exact,
        };
        let d = Distribution::Uniform {
            contact: vec![0.2; 3],
            mu: [0.4, 0.6],
        };
        let a = estimate(&sq, &g, &d, 400, 0.95, 7).unwrap();
        let b = estimate(&sq, &g, &d, 400, 0.95, 7).unwrap();
        assert_eq!(a, b);
        let c = estimate(&sq, &g, &d, 400, 0.95, 8).unwrap();
        assert_ne!(a.mean_quality, c.mean_quality);
        assert!(a.p_interval[0] <= a.p_force_closure && a.p_force_closure <= a.p_interval[1]);
        assert!(a.mean_interval[0] <= a.mean_quality && a.mean_quality <= a.mean_interval[1]);
        // No spread: every sample is the nominal grasp.
        let z = Distribution::Normal {
            contact: vec![0.0; 3],
            mu: 0.0,
        };
        let e = estimate(&sq, &g, &z, 50, 0.95, 1).unwrap();
        let q = quality(&sq, &g.contacts, 0.5, 1.0, g.convention).unwrap();
        assert_eq!(e.mean_quality, q);
        assert_eq!(e.min_quality, q);
        assert!(estimate(&sq, &g, &d, 0, 0.95, 1).is_err());
    }
}
