//! The Ferrari–Canny quality (paper 000, eq. 1–2) on raw f64s.
//!
//! The bytes are read as little-endian f64 triples (any bit pattern: NaN, inf,
//! subnormals, ±0). Properties: no panic; `Err` exactly when some component is not
//! finite, and then it names that wrench; otherwise 0 ≤ Q ≤ max |component|, and for
//! four wrenches `tetrahedron_quality` agrees with `quality` bit for bit. The exact decision
//! (`metrics::exact::decide`) never fails on finite input, has `force_closure` exactly when
//! its Q > 0, agrees with the cofactor signs on four wrenches, and is force closure whenever
//! `quality` is positive. The fast path of `check` and `check_batch`
//! (`metrics::exact_small::verdict`) gives decide's decision and `uncertain`, and its Q to
//! within 10⁻¹¹ (relative).
#![no_main]

use grasp2d::fourth_finger::force_space::q_f;
use grasp2d::metrics::closure::cofactor_sign;
use grasp2d::metrics::exact::decide;
use grasp2d::metrics::exact_small::verdict;
use grasp2d::metrics::quality::{quality, tetrahedron_faces, tetrahedron_quality};
use grasp2d::error::MAX_MAGNITUDE;
use grasp2d::{Error, Wrench};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let floats: Vec<f64> = data
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes([c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]]))
        .collect();
    let wrenches: Vec<Wrench> = floats.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
    let first_bad = wrenches
        .iter()
        .position(|w| !w.iter().all(|x| x.is_finite()));
    match (quality(&wrenches), first_bad) {
        (Ok(q), None) => {
            let m = wrenches
                .iter()
                .flatten()
                .fold(0.0f64, |m, x| m.max(x.abs()));
            assert!(
                q.is_finite() && q >= 0.0 && q <= m,
                "Q = {q}, max |x| = {m}"
            );
            if !wrenches.is_empty() && wrenches.len() <= 10_000 {
                match decide(&wrenches) {
                    Ok(d) => {
                        assert_eq!(d.force_closure, d.quality > 0.0, "{d:?}");
                        assert!(d.quality <= m && d.quality.is_finite(), "{d:?}");
                        assert!(q == 0.0 || d.force_closure, "quality {q} but {d:?}");
                        if let Ok(t) = <[Wrench; 4]>::try_from(wrenches.as_slice()) {
                            assert_eq!(cofactor_sign(&t) != 0, d.force_closure, "{d:?}");
                        }
                        let v = verdict(&wrenches).expect("verdict fails where decide does not");
                        assert_eq!(v.force_closure, d.force_closure, "{v:?} {d:?}");
                        assert_eq!(v.uncertain, d.uncertain, "{v:?} {d:?}");
                        assert!(
                            (v.quality - d.quality).abs() <= 1e-11 * d.quality,
                            "{v:?} {d:?}"
                        );
                    }
                    // The documented input limit |x| ≤ MAX_MAGNITUDE (quality has none).
                    Err(Error::InvalidInput { .. }) if m > MAX_MAGNITUDE => {}
                    Err(e) => panic!("decide: {e}"),
                }
            }
            if let Ok(t) = <[Wrench; 4]>::try_from(wrenches.as_slice()) {
                assert_eq!(tetrahedron_quality(&t).to_bits(), q.to_bits());
                let faces = tetrahedron_faces(&t);
                assert!(faces.iter().all(|d| *d >= 0.0 && !d.is_nan()));
                if q > 0.0 {
                    assert_eq!(faces.iter().copied().fold(m, f64::min), q);
                }
            }
        }
        (Err(e), Some(i)) => {
            let msg = e.to_string();
            assert!(msg.starts_with(&format!("wrenches[{i}]")), "{msg}");
        }
        (r, bad) => panic!("quality returned {r:?} with first non-finite wrench {bad:?}"),
    }
    let force_bound = q_f(&floats);
    assert!((0.0..=1.0).contains(&force_bound), "Q_f = {force_bound}");
});
