//! The SVG importer (crates/grasp2d-svg) on arbitrary text: an outline or a refusal, never a
//! panic (the command line's exit 1), with strokes read and not, within its limits.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        for stroke in [false, true] {
            let options = grasp2d_svg::Options {
                tolerance: None,
                stroke,
            };
            if let Ok(o) = grasp2d_svg::outline(text, &options) {
                assert!(o.exterior.len() >= 3);
                assert!(o.exterior.iter().flatten().all(|v| v.is_finite()));
            }
        }
    }
});
