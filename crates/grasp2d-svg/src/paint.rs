//! What a renderer fills, as polygons: the walk over usvg's tree. Each visible path with a
//! fill is flattened and resolved by its own fill rule; the shapes of a group are united
//! (stacked shapes are one silhouette), a group's clip path is intersected with them, and
//! the result of the whole drawing is split into its connected parts. The boolean operations
//! are i_overlay's (integer snapping over the operands' bounding box, about 1e-9 of it).

use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::core::solver::Solver;
use i_overlay::float::overlay::{FloatOverlay, OverlayOptions};

use crate::flatten;
use crate::limits::{FLATTEN_RELATIVE, MAX_NUMBER, MAX_VERTICES, MIN_TOLERANCE_RELATIVE};
use crate::viewport::Affine;
use crate::{Options, Outline, Refusal};

type Ring = Vec<[f64; 2]>;
/// Shapes as i_overlay gives them: each an outer ring (counter-clockwise in the numbers)
/// followed by its holes (clockwise).
type Shapes = Vec<Vec<Ring>>;

/// `contours` (each shape's rings, any orientation) resolved by `rule`, as shapes.
fn resolve(contours: &[Ring], rule: FillRule) -> Shapes {
    if contours.is_empty() {
        return Vec::new();
    }
    FloatOverlay::from_subj_custom(
        contours,
        OverlayOptions::<f64, i32>::ogc(),
        Solver::default(),
    )
    .overlay(OverlayRule::Subject, rule)
}

/// The intersection of two resolved regions.
fn intersect(a: &[Ring], b: &[Ring]) -> Vec<Ring> {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    FloatOverlay::from_subj_and_clip_custom(
        a,
        b,
        OverlayOptions::<f64, i32>::ogc(),
        Solver::default(),
    )
    .overlay(OverlayRule::Intersect, FillRule::NonZero)
    .into_iter()
    .flatten()
    .collect()
}

struct Walk<'w> {
    /// The flattened rings of the filled paths drawn (not those of clip paths), for
    /// [`crate::anchor`].
    inputs: Vec<Ring>,
    tol: f64,
    stroke: bool,
    budget: usize,
    warnings: &'w mut Vec<String>,
    filters_warned: bool,
    stroked_only: usize,
}

impl Walk<'_> {
    /// The filled region of group `g` drawn under `parent` (resolved rings: counter-clockwise
    /// outer rings, clockwise holes, so that their non-zero union is the union of the parts).
    fn group(
        &mut self,
        g: &usvg::Group,
        parent: &Affine,
        in_clip: bool,
    ) -> Result<Vec<Ring>, Refusal> {
        if g.opacity().get() == 0.0 && !in_clip {
            return Ok(Vec::new());
        }
        if let Some(mask) = g.mask() {
            return Err(Refusal::file(format!(
                "uses a <mask> (id \"{}\"), which is not read: what a mask hides depends on \
                 colours; draw the object without it or with a clip-path",
                mask.id()
            )));
        }
        if !g.filters().is_empty() && !self.filters_warned {
            self.filters_warned = true;
            self.warnings.push(
                "filters are not read: a filtered group is taken as drawn without its filter"
                    .to_string(),
            );
        }
        let map = parent.then_after(&Affine::from_usvg(g.transform()));
        let mut acc: Vec<Ring> = Vec::new();
        for child in g.children() {
            match child {
                usvg::Node::Group(c) => acc.extend(self.group(c, &map, in_clip)?),
                usvg::Node::Path(p) => acc.extend(self.path(p, &map, in_clip)?),
                // Warned about from the XML (limits::unread_elements).
                usvg::Node::Image(_) | usvg::Node::Text(_) => {}
            }
        }
        if let Some(clip) = g.clip_path() {
            let region = self.clip(clip, &map)?;
            acc = intersect(&acc, &region);
        }
        Ok(acc)
    }

    /// The region a clip path lets through, for content drawn under `map`.
    fn clip(&mut self, clip: &usvg::ClipPath, map: &Affine) -> Result<Vec<Ring>, Refusal> {
        let inner = map.then_after(&Affine::from_usvg(clip.transform()));
        let own = self.group(clip.root(), &inner, true)?;
        let mut region: Vec<Ring> = resolve(&own, FillRule::NonZero)
            .into_iter()
            .flatten()
            .collect();
        if let Some(nested) = clip.clip_path() {
            let other = self.clip(nested, map)?;
            region = intersect(&region, &other);
        }
        Ok(region)
    }

    fn path(&mut self, p: &usvg::Path, map: &Affine, in_clip: bool) -> Result<Vec<Ring>, Refusal> {
        if !p.is_visible() {
            return Ok(Vec::new());
        }
        let mut out: Vec<Ring> = Vec::new();
        let filled = p.fill().filter(|f| in_clip || f.opacity().get() > 0.0);
        if let Some(fill) = filled {
            let rings = flatten::rings(p.data(), map, self.tol, &mut self.budget)?;
            if !in_clip {
                self.inputs.extend(rings.iter().cloned());
            }
            let rule = match fill.rule() {
                usvg::FillRule::EvenOdd => FillRule::EvenOdd,
                usvg::FillRule::NonZero => FillRule::NonZero,
            };
            out.extend(resolve(&rings, rule).into_iter().flatten());
        }
        let stroke = p.stroke().filter(|s| !in_clip && s.opacity().get() > 0.0);
        if let Some(s) = stroke {
            if self.stroke {
                // tiny-skia's stroker approximates the offset curves within about
                // 1/(4·scale) of the path's own units: enough for the tolerance at this scale.
                let scale = (map.max_scale() / self.tol).clamp(1.0, 1e6) as f32;
                if let Some(outline) = p.data().stroke(&s.to_tiny_skia(), scale) {
                    let rings = flatten::rings(&outline, map, self.tol, &mut self.budget)?;
                    out.extend(resolve(&rings, FillRule::NonZero).into_iter().flatten());
                }
            } else if filled.is_none() {
                self.stroked_only += 1;
            }
        }
        Ok(out)
    }
}

/// The bounding box of the control points of the visible filled (and, with strokes read,
/// stroked) paths: the drawing's extent, for the default tolerance; and in `far` the largest
/// magnitude of their coordinates (infinite for a point the transforms sent to infinity).
fn extent(g: &usvg::Group, parent: &Affine, stroke: bool, bbox: &mut [f64; 4], far: &mut f64) {
    let map = parent.then_after(&Affine::from_usvg(g.transform()));
    for child in g.children() {
        match child {
            usvg::Node::Group(c) => extent(c, &map, stroke, bbox, far),
            usvg::Node::Path(p) if p.is_visible() && (p.fill().is_some() || stroke) => {
                for q in p.data().points() {
                    let [x, y] = map.apply([f64::from(q.x), f64::from(q.y)]);
                    let m = x.abs().max(y.abs());
                    *far = if m.is_nan() {
                        f64::INFINITY
                    } else {
                        far.max(m)
                    };
                    if x.is_finite() && y.is_finite() {
                        *bbox = [
                            bbox[0].min(x),
                            bbox[1].min(y),
                            bbox[2].max(x),
                            bbox[3].max(y),
                        ];
                    }
                }
            }
            _ => {}
        }
    }
}

/// The drawing's filled area in user units (`from_viewport` maps usvg's pixels back to
/// them), as its connected parts, and the tolerance used.
pub(crate) fn filled_area(
    tree: &usvg::Tree,
    from_viewport: &Affine,
    viewport: Option<[[f64; 2]; 4]>,
    options: &Options,
    warnings: &mut Vec<String>,
) -> Result<(Shapes, f64), Refusal> {
    let mut bbox = [
        f64::INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NEG_INFINITY,
    ];
    let mut far = 0.0_f64;
    extent(
        tree.root(),
        from_viewport,
        options.stroke,
        &mut bbox,
        &mut far,
    );
    if far > MAX_NUMBER {
        // Each attribute is within MAX_NUMBER, but nested transforms multiply: past it the
        // boolean operations' integer grid cannot hold the drawing (and usvg's single
        // precision overflows at 3.4e38).
        return Err(Refusal::file(format!(
            "its transforms place shapes at coordinates of magnitude {far:.3e} (user units),              above the limit of {MAX_NUMBER:e} (MAX_NUMBER): use smaller units or scales"
        )));
    }
    let size = (bbox[2] - bbox[0]).max(bbox[3] - bbox[1]);
    let no_fill = "draws no filled area (no visible shape with a fill)";
    if !(size.is_finite() && size > 0.0) {
        return Err(Refusal::file(no_fill));
    }
    let tol = options.tolerance.unwrap_or(FLATTEN_RELATIVE * size);
    if tol < MIN_TOLERANCE_RELATIVE * size {
        return Err(Refusal {
            field: Some("tolerance"),
            reason: format!(
                "{tol:.3e} is below the floor of {MIN_TOLERANCE_RELATIVE:e} × the drawing's \
                 extent ({size:.6e}): coordinates are single precision"
            ),
        });
    }
    let mut walk = Walk {
        inputs: Vec::new(),
        tol,
        stroke: options.stroke,
        budget: MAX_VERTICES,
        warnings,
        filters_warned: false,
        stroked_only: 0,
    };
    let mut region = walk.group(tree.root(), from_viewport, false)?;
    let stroked_only = walk.stroked_only;
    let inputs = std::mem::take(&mut walk.inputs);
    drop(walk);
    if let Some(view) = viewport {
        // What falls outside the root viewport is not drawn.
        let whole: f64 = resolve(&region, FillRule::NonZero)
            .iter()
            .map(|s| shape_area(s))
            .sum();
        region = intersect(&region, &[view.to_vec()]);
        let kept: f64 = region.iter().map(|r| ring_area(r)).sum();
        if whole - kept > 1e-9 * whole {
            warnings.push(format!(
                "the drawing extends beyond its viewport; the part outside (area {:.6e}) is \
                 left out, as a renderer shows it",
                whole - kept
            ));
        }
    }
    let shapes = resolve(&region, FillRule::NonZero);
    if shapes.is_empty() {
        let hint = if stroked_only > 0 {
            format!(
                "; {stroked_only} shape{} only stroked: give \"stroke\": true to read strokes",
                if stroked_only == 1 { " is" } else { "s are" }
            )
        } else {
            String::new()
        };
        return Err(Refusal::file(format!("{no_fill}{hint}")));
    }
    if stroked_only > 0 {
        warnings.push(format!(
            "{stroked_only} shape{} with a stroke and no fill not read (strokes are not part \
             of the object unless \"stroke\": true)",
            if stroked_only == 1 { "" } else { "s" }
        ));
    }
    let eps = 1e-9 * size;
    let shapes = shapes
        .into_iter()
        .map(|shape| {
            shape
                .into_iter()
                .map(|ring| crate::anchor::anchored(ring, &inputs, eps))
                .collect()
        })
        .collect();
    Ok((shapes, tol))
}

fn ring_area(r: &[[f64; 2]]) -> f64 {
    let n = r.len();
    (0..n)
        .map(|i| {
            let (p, q) = (r[i], r[(i + 1) % n]);
            p[0] * q[1] - p[1] * q[0]
        })
        .sum::<f64>()
        / 2.0
}

/// The area of a shape (its outer ring less its holes).
fn shape_area(s: &[Ring]) -> f64 {
    s.first().map_or(0.0, |o| ring_area(o).abs())
        - s.iter().skip(1).map(|h| ring_area(h).abs()).sum::<f64>()
}

/// The largest part of the filled area (by area), with a warning when there are others.
pub(crate) fn largest_part(
    (shapes, tol): (Shapes, f64),
    warnings: &mut Vec<String>,
) -> Result<Outline, Refusal> {
    let areas: Vec<f64> = shapes.iter().map(|s| shape_area(s)).collect();
    let total: f64 = areas.iter().sum();
    let (k, &best) = areas
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .ok_or_else(|| Refusal::file("draws no filled area"))?;
    if shapes.len() > 1 {
        warnings.push(format!(
            "the drawing fills {} disjoint parts; the largest (area {best:.6e} of {total:.6e} \
             in all) is the object, the others are left out",
            shapes.len()
        ));
    }
    let split = |shape: Vec<Ring>| -> (Ring, Vec<Ring>) {
        let trim = |mut r: Ring| {
            if r.len() > 1 && r.first() == r.last() {
                r.pop();
            }
            r
        };
        let mut rings = shape.into_iter().map(trim);
        let exterior = rings.next().unwrap_or_default();
        (exterior, rings.collect())
    };
    let mut parts: Vec<(Ring, Vec<Ring>)> = shapes.into_iter().map(split).collect();
    let (exterior, holes) = parts.swap_remove(k);
    if exterior
        .iter()
        .chain(holes.iter().flatten())
        .flatten()
        .any(|v| !v.is_finite())
    {
        return Err(Refusal::file(
            "a coordinate is not finite once its transforms are applied",
        ));
    }
    Ok(Outline {
        exterior,
        holes,
        viewport_transform: [1.0, 0.0, 0.0, 1.0, 0.0, 0.0],
        tolerance: tol,
        parts: areas.len(),
        area: best,
        total_area: total,
        others: parts,
        warnings: Vec::new(),
    })
}
