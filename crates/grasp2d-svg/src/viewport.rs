//! The map from the root's user units (its `viewBox`) to the renderer's pixels (its width and
//! height), in double precision: usvg folds it into the tree's root transform, and the
//! importer undoes it so that the object comes out in the file's own coordinates.

use usvg::roxmltree::Node;

/// An affine map `x' = a x + c y + e`, `y' = b x + d y + f` (SVG's matrix order).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Affine {
    pub a: f64,
    pub b: f64,
    pub c: f64,
    pub d: f64,
    pub e: f64,
    pub f: f64,
}

impl Affine {
    pub const IDENTITY: Affine = Affine {
        a: 1.0,
        b: 0.0,
        c: 0.0,
        d: 1.0,
        e: 0.0,
        f: 0.0,
    };

    /// usvg's (tiny-skia's) transform: `x' = sx x + kx y + tx`, `y' = ky x + sy y + ty`.
    pub fn from_usvg(t: usvg::Transform) -> Affine {
        Affine {
            a: f64::from(t.sx),
            b: f64::from(t.ky),
            c: f64::from(t.kx),
            d: f64::from(t.sy),
            e: f64::from(t.tx),
            f: f64::from(t.ty),
        }
    }

    /// `self ∘ inner`: `inner` first, then `self`.
    pub fn then_after(&self, inner: &Affine) -> Affine {
        let s = self;
        Affine {
            a: s.a * inner.a + s.c * inner.b,
            b: s.b * inner.a + s.d * inner.b,
            c: s.a * inner.c + s.c * inner.d,
            d: s.b * inner.c + s.d * inner.d,
            e: s.a * inner.e + s.c * inner.f + s.e,
            f: s.b * inner.e + s.d * inner.f + s.f,
        }
    }

    pub fn apply(&self, p: [f64; 2]) -> [f64; 2] {
        [
            self.a * p[0] + self.c * p[1] + self.e,
            self.b * p[0] + self.d * p[1] + self.f,
        ]
    }

    /// The inverse map, `None` when the determinant is zero or not finite.
    pub fn invert(&self) -> Option<Affine> {
        let det = self.a * self.d - self.b * self.c;
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        let inv = Affine {
            a: self.d / det,
            b: -self.b / det,
            c: -self.c / det,
            d: self.a / det,
            e: (self.c * self.f - self.d * self.e) / det,
            f: (self.b * self.e - self.a * self.f) / det,
        };
        [inv.a, inv.b, inv.c, inv.d, inv.e, inv.f]
            .iter()
            .all(|v| v.is_finite())
            .then_some(inv)
    }

    /// The largest factor by which the map stretches a length.
    pub fn max_scale(&self) -> f64 {
        let (a, b, c, d) = (self.a, self.b, self.c, self.d);
        // The largest singular value of [[a, c], [b, d]].
        let s = a * a + b * b + c * c + d * d;
        let det = a * d - b * c;
        ((s + ((s * s - 4.0 * det * det).max(0.0)).sqrt()) / 2.0).sqrt()
    }

    pub fn to_svg_matrix(self) -> [f64; 6] {
        [self.a, self.b, self.c, self.d, self.e, self.f]
    }
}

/// The root's viewBox mapped onto its viewport of `size` pixels, as SVG (and usvg) place it:
/// scaled by width / viewBox width and height / viewBox height, equally for every
/// `preserveAspectRatio` but `none` (the smaller for `meet`, the larger for `slice`), then
/// aligned; the identity when the root has no valid viewBox.
pub(crate) fn transform(root: &Node, size: usvg::Size) -> Affine {
    let Some(vb) = root
        .attribute("viewBox")
        .and_then(|s| s.parse::<svgtypes::ViewBox>().ok())
        .filter(|vb| vb.w > 0.0 && vb.h > 0.0 && vb.w.is_finite() && vb.h.is_finite())
    else {
        return Affine::IDENTITY;
    };
    let aspect: svgtypes::AspectRatio = root
        .attribute("preserveAspectRatio")
        .and_then(|s| s.parse().ok())
        .unwrap_or_default();
    // usvg keeps the viewBox in single precision: the same numbers here.
    let (vx, vy) = (f64::from(vb.x as f32), f64::from(vb.y as f32));
    let (vw, vh) = (f64::from(vb.w as f32), f64::from(vb.h as f32));
    let (width, height) = (f64::from(size.width()), f64::from(size.height()));
    let (mut sx, mut sy) = (width / vw, height / vh);
    use svgtypes::Align;
    if aspect.align != Align::None {
        let s = if aspect.slice { sx.max(sy) } else { sx.min(sy) };
        (sx, sy) = (s, s);
    }
    let (x, y) = (-vx * sx, -vy * sy);
    let (w, h) = (width - vw * sx, height - vh * sy);
    let (fx, fy) = match aspect.align {
        Align::None | Align::XMinYMin => (0.0, 0.0),
        Align::XMidYMin => (0.5, 0.0),
        Align::XMaxYMin => (1.0, 0.0),
        Align::XMinYMid => (0.0, 0.5),
        Align::XMidYMid => (0.5, 0.5),
        Align::XMaxYMid => (1.0, 0.5),
        Align::XMinYMax => (0.0, 1.0),
        Align::XMidYMax => (0.5, 1.0),
        Align::XMaxYMax => (1.0, 1.0),
    };
    Affine {
        a: sx,
        b: 0.0,
        c: 0.0,
        d: sy,
        e: x + fx * w,
        f: y + fy * h,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compose_and_invert() {
        let t = Affine {
            a: 2.0,
            b: 1.0,
            c: -0.5,
            d: 3.0,
            e: 4.0,
            f: -1.0,
        };
        let inv = t.invert().unwrap();
        for p in [[0.0, 0.0], [1.5, -2.0], [10.0, 7.0]] {
            let q = inv.apply(t.apply(p));
            assert!((q[0] - p[0]).abs() < 1e-12 && (q[1] - p[1]).abs() < 1e-12);
            let r = t.then_after(&inv).apply(p);
            assert!((r[0] - p[0]).abs() < 1e-12 && (r[1] - p[1]).abs() < 1e-12);
        }
        // max_scale against the stretch of many directions, measured.
        let mut best: f64 = 0.0;
        for k in 0..3600 {
            let a = f64::from(k) * std::f64::consts::PI / 1800.0;
            let v = [a.cos(), a.sin()];
            let w = [t.a * v[0] + t.c * v[1], t.b * v[0] + t.d * v[1]];
            best = best.max(w[0].hypot(w[1]));
        }
        assert!((t.max_scale() - best).abs() < 1e-5 * best);
    }
}
