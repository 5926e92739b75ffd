//! The object an SVG drawing shows: the area a renderer fills, as one polygon with holes.
//!
//! grasp2d analyses the object a file draws, so the importer must read the file the way a
//! renderer does. The SVG rules that decide what is filled (CSS, `<use>` and `<symbol>` with
//! their viewBox, nested `<svg>` viewports, units such as `em`, `ex`, `%` and `mm`,
//! `transform-origin`, `display`, `visibility`, the attribute rules of `rect` and `ellipse`,
//! `clip-path`) are taken from usvg, the tree resvg renders from, instead of being written
//! again here. What this crate adds is the geometry of the fill:
//!
//! * every visible shape with a fill is its path, curves flattened within the tolerance
//!   ([`flatten`]), resolved by its own `fill-rule` (even-odd or non-zero) with i_overlay;
//! * shapes drawn over each other are united (the object's silhouette: paint order does
//!   not matter for it), and a group's `clip-path` is intersected with it (`paint.rs`);
//! * strokes are not part of the object unless [`Options::stroke`] asks for them (then each
//!   stroke is outlined with its width, joins and caps, and filled);
//! * `<mask>` is refused (what it hides depends on colours); `<text>`, `<image>` and
//!   filters are not read and a warning says so.
//!
//! What falls outside the root viewport is not drawn, so it is cut off (with a warning) when
//! the file sets that viewport (a `viewBox`, `width` or `height`); a file with none of them
//! has no definite viewport and is not cut. The answer is the largest connected part of the
//! filled area ([`Outline`]); when there are several, [`Outline::parts`] and a warning say so. Its coordinates are the root's user
//! units (the outermost `viewBox`'s, y down), not the renderer's pixels;
//! [`Outline::viewport_transform`] maps them to those pixels. usvg works in single precision,
//! so coordinates carry a relative error of about 6e-8 of the drawing's extent, well below
//! the default flattening tolerance (1e-4 of it).
//!
//! Every input is bounded ([`limits`]): bytes, XML nodes, the elements `<use>` expands to,
//! flattened vertices and the tolerance's floor; each refusal names its limit.

mod anchor;
pub mod flatten;
pub mod limits;
mod paint;
mod viewport;

use std::fmt;

pub use limits::{
    FLATTEN_RELATIVE, MAX_BYTES, MAX_NODES, MAX_USE_EXPANSION, MAX_VERTICES, MIN_TOLERANCE_RELATIVE,
};

/// What the coordinates of an [`Outline`] are, as the `polygon` form's `source.units` says it.
pub const UNITS: &str = "the root's user units (its viewBox), y down";

/// A ring of points (no repeated closing vertex).
pub type Ring = Vec<[f64; 2]>;

/// A part of the filled area: its exterior and its holes.
pub type Part = (Ring, Vec<Ring>);

/// How to read a drawing.
#[derive(Clone, Debug, Default)]
pub struct Options {
    /// The flattening tolerance of curves in the root's user units: every point of a curve
    /// is within it of the polygon. `None`: [`FLATTEN_RELATIVE`] × the drawing's extent.
    pub tolerance: Option<f64>,
    /// Strokes are part of the object too (outlined with their width, joins and caps).
    pub stroke: bool,
}

/// The filled area's largest connected part.
#[derive(Clone, Debug, PartialEq)]
pub struct Outline {
    /// The outer boundary, counter-clockwise in the y-down user units (no repeated closing
    /// vertex).
    pub exterior: Vec<[f64; 2]>,
    /// The holes, each a ring strictly inside the exterior.
    pub holes: Vec<Vec<[f64; 2]>>,
    /// The affine map `[a, b, c, d, e, f]` from the root's user units to the renderer's
    /// pixels: `x' = a x + c y + e`, `y' = b x + d y + f` (SVG's matrix order).
    pub viewport_transform: [f64; 6],
    /// The flattening tolerance used, in user units.
    pub tolerance: f64,
    /// The number of disjoint filled parts found (1 for one object).
    pub parts: usize,
    /// The area of the part kept and of all parts, in square user units.
    pub area: f64,
    /// The filled area of every part.
    pub total_area: f64,
    /// The other parts (exterior and holes each), when the fill has several: left out of the
    /// object, kept for a caller that wants to show or check them.
    pub others: Vec<Part>,
    /// What was read differently from a renderer, or left out, one sentence each.
    pub warnings: Vec<String>,
}

/// Why a drawing gives no object: a sentence naming the problem (and the limit when one is
/// exceeded); `field` is the option at fault (`"tolerance"`), if any.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Refusal {
    /// The option at fault, `None` for the file itself.
    pub field: Option<&'static str>,
    /// What is wrong.
    pub reason: String,
}

impl Refusal {
    pub(crate) fn file(reason: impl Into<String>) -> Self {
        Refusal {
            field: None,
            reason: reason.into(),
        }
    }
}

impl fmt::Display for Refusal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.field {
            Some(field) => write!(f, "{field}: {}", self.reason),
            None => f.write_str(&self.reason),
        }
    }
}

impl std::error::Error for Refusal {}

/// The object the SVG document `text` draws (see the crate documentation).
///
/// # Errors
/// A [`Refusal`] when the text is not an SVG document, draws no filled area, uses a
/// `<mask>`, exceeds a limit, or when `options.tolerance` is not a positive number above
/// the floor.
pub fn outline(text: &str, options: &Options) -> Result<Outline, Refusal> {
    if let Some(t) = options.tolerance {
        if !(t.is_finite() && t > 0.0) {
            return Err(Refusal {
                field: Some("tolerance"),
                reason: format!("must be a positive number, got {t}"),
            });
        }
    }
    let doc = limits::parse_xml(text)?;
    let root = doc.root_element();
    if root.tag_name().name() != "svg" {
        return Err(Refusal::file(format!(
            "its root element is <{}>, not <svg>",
            root.tag_name().name()
        )));
    }
    limits::check_use(&doc)?;
    limits::check_numbers(&doc)?;
    let mut warnings = limits::unread_elements(&doc);
    let usvg_options = usvg::Options::default();
    let resolvers = usvg::Resolvers {
        // Images are not part of the object: never load one (from disk or a data URL).
        image_href: usvg::ImageHrefResolver {
            resolve_data: Box::new(|_, _, _, _| None),
            resolve_string: Box::new(|_, _, _| None),
        },
    };
    let tree = usvg::Tree::from_xmltree(&doc, &usvg_options, &resolvers).map_err(|e| {
        Refusal::file(match e {
            usvg::Error::InvalidSize => "has no size: its width or height is zero or \
                negative, or it has neither width and height nor a viewBox"
                .to_string(),
            usvg::Error::ElementsLimitReached => {
                "has more than 1000000 elements (usvg's limit)".to_string()
            }
            other => format!("is not a readable SVG ({other})"),
        })
    })?;
    let to_viewport = viewport::transform(&root, tree.size());
    let from_viewport = to_viewport
        .invert()
        .ok_or_else(|| Refusal::file("its viewBox maps the drawing to nothing (a zero scale)"))?;
    // The root viewport clips the drawing when the file sets it (a viewBox, a width or a
    // height); without any, its size is a renderer's default, so nothing is clipped.
    let sized = ["viewBox", "width", "height"]
        .iter()
        .any(|a| root.attribute(*a).is_some());
    let viewport = sized.then(|| {
        let (w, h) = (
            f64::from(tree.size().width()),
            f64::from(tree.size().height()),
        );
        [[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]].map(|p| from_viewport.apply(p))
    });
    let result = paint::filled_area(&tree, &from_viewport, viewport, options, &mut warnings)?;
    let mut out = paint::largest_part(result, &mut warnings)?;
    out.viewport_transform = to_viewport.to_svg_matrix();
    out.warnings = warnings;
    Ok(out)
}
