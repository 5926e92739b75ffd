//! The bounds on the work one drawing may cause, each named in the refusal that enforces it,
//! and the checks on the XML that run before usvg builds its tree (which would otherwise
//! spend exponential time and memory on `<use>` elements that reference each other).

use std::collections::HashMap;

use usvg::roxmltree::{Document, Node, NodeId, ParsingOptions};

use crate::Refusal;

/// The largest SVG text read, in bytes.
pub const MAX_BYTES: usize = 32 << 20;

/// The most XML nodes (elements, text, comments) a document may have.
pub const MAX_NODES: u32 = 1_000_000;

/// The most elements the document may expand to once every `<use>` is replaced by what it
/// references (a `<use>` of a group of ten `<use>`s of … grows exponentially with depth).
pub const MAX_USE_EXPANSION: u64 = 200_000;

/// The longest chain of `<use>` elements referencing content holding a `<use>`, and so on.
pub const MAX_USE_DEPTH: u32 = 32;

/// The most vertices the flattened drawing may have (every filled shape, every curve).
pub const MAX_VERTICES: usize = 2_000_000;

/// The default flattening tolerance, relative to the drawing's extent (the larger side of
/// the bounding box of its filled shapes' control points).
pub const FLATTEN_RELATIVE: f64 = 1e-4;

/// The smallest flattening tolerance accepted, relative to the drawing's extent: usvg keeps
/// coordinates in single precision (about 6e-8 of the extent), so a finer tolerance only
/// adds vertices.
pub const MIN_TOLERANCE_RELATIVE: f64 = 1e-7;

/// The XML of `text`, within [`MAX_BYTES`] and [`MAX_NODES`].
pub(crate) fn parse_xml(text: &str) -> Result<Document<'_>, Refusal> {
    if text.len() > MAX_BYTES {
        return Err(Refusal::file(format!(
            "has {} bytes, above the limit of {MAX_BYTES} (MAX_BYTES)",
            text.len()
        )));
    }
    let options = ParsingOptions {
        allow_dtd: true,
        nodes_limit: MAX_NODES,
        ..ParsingOptions::default()
    };
    Document::parse_with_options(text, options).map_err(|e| match e {
        usvg::roxmltree::Error::NodesLimitReached => Refusal::file(format!(
            "has more than {MAX_NODES} XML nodes (the limit MAX_NODES)"
        )),
        other => Refusal::file(format!("is not well-formed XML ({other})")),
    })
}

/// Largest magnitude of a number in a geometry attribute: grasp2d's own limit on input numbers
/// (`grasp2d::error::MAX_MAGNITUDE`). Past it usvg, which works in single precision, turns
/// coordinates infinite, and its path parser then spins on an arc (a 284-byte file ran for
/// minutes and gigabytes, found by the `svg_outline` fuzz target).
pub const MAX_NUMBER: f64 = 1e12;

/// The attributes whose numbers are geometry (coordinates, sizes, transforms).
const GEOMETRY_ATTRIBUTES: &[&str] = &[
    "d",
    "points",
    "x",
    "y",
    "x1",
    "y1",
    "x2",
    "y2",
    "cx",
    "cy",
    "r",
    "rx",
    "ry",
    "width",
    "height",
    "transform",
    "viewBox",
    "stroke-width",
    "font-size",
    "transform-origin",
];

/// Refuses a geometry attribute holding a number beyond [`MAX_NUMBER`], naming it.
pub(crate) fn check_numbers(doc: &Document<'_>) -> Result<(), Refusal> {
    for node in doc.descendants().filter(|n| n.is_element()) {
        for a in node.attributes() {
            if !GEOMETRY_ATTRIBUTES.contains(&a.name()) {
                continue;
            }
            if let Some(v) = largest_number(a.value()) {
                if v > MAX_NUMBER {
                    return Err(Refusal::file(format!(
                        "the {} of a <{}> holds a number of magnitude {v:.3e}, above the limit \
                         of {MAX_NUMBER:e} (MAX_NUMBER): use smaller units",
                        a.name(),
                        node.tag_name().name()
                    )));
                }
            }
        }
    }
    Ok(())
}

/// The largest magnitude among the decimal numbers of `text` (path data, lists, transforms),
/// infinity for one too long for a double; None when it has none.
fn largest_number(text: &str) -> Option<f64> {
    let b = text.as_bytes();
    let mut most: Option<f64> = None;
    let mut i = 0;
    while i < b.len() {
        if b[i].is_ascii_digit() || (b[i] == b'.' && b.get(i + 1).is_some_and(u8::is_ascii_digit)) {
            let start = i;
            while i < b.len() && (b[i].is_ascii_digit() || b[i] == b'.') {
                i += 1;
            }
            if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
                let mut j = i + 1;
                if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
                    j += 1;
                }
                if j < b.len() && b[j].is_ascii_digit() {
                    i = j;
                    while i < b.len() && b[i].is_ascii_digit() {
                        i += 1;
                    }
                }
            }
            // A second '.' starts the next number in path data ("1.5.5" is 1.5 and .5).
            let token = &text[start..i];
            let first = match token.find('.') {
                Some(d) => match token[d + 1..].find('.') {
                    Some(e) => &token[..d + 1 + e],
                    None => token,
                },
                None => token,
            };
            let v = first.parse::<f64>().map_or(f64::INFINITY, f64::abs);
            most = Some(most.map_or(v, |m: f64| m.max(v)));
            if first.len() < token.len() {
                i = start + first.len();
            }
        } else {
            i += 1;
        }
    }
    most
}

fn href<'a>(node: &Node<'a, '_>) -> Option<&'a str> {
    node.attribute(("http://www.w3.org/1999/xlink", "href"))
        .or_else(|| node.attribute("href"))
        .and_then(|h| h.trim().strip_prefix('#'))
}

/// Refuses a document whose `<use>` elements expand past [`MAX_USE_EXPANSION`] elements or
/// chain deeper than [`MAX_USE_DEPTH`]: the expanded size of every element, computed once
/// (post-order, an explicit stack: no recursion however deep the XML), a `<use>` counting
/// what it references; a reference cycle counts nothing (usvg drops it).
pub(crate) fn check_use(doc: &Document) -> Result<(), Refusal> {
    let mut ids: HashMap<&str, Node> = HashMap::new();
    for n in doc.descendants().filter(Node::is_element) {
        if let Some(id) = n.attribute("id") {
            ids.entry(id).or_insert(n);
        }
    }
    let target = |n: &Node| -> Option<Node> {
        (n.tag_name().name() == "use")
            .then(|| href(n).and_then(|id| ids.get(id).copied()))
            .flatten()
    };
    // (expanded elements, depth of the <use> chain) of each finished element.
    let mut done: HashMap<NodeId, (u64, u32)> = HashMap::new();
    let mut open: HashMap<NodeId, ()> = HashMap::new();
    let mut stack: Vec<(Node, bool)> = vec![(doc.root_element(), false)];
    while let Some((n, finished)) = stack.pop() {
        if done.contains_key(&n.id()) {
            continue;
        }
        if !finished {
            if open.contains_key(&n.id()) {
                continue; // a reference cycle: counted as nothing
            }
            open.insert(n.id(), ());
            stack.push((n, true));
            stack.extend(n.children().filter(Node::is_element).map(|c| (c, false)));
            if let Some(t) = target(&n) {
                stack.push((t, false));
            }
            continue;
        }
        let mut size: u64 = 1;
        let mut depth: u32 = 0;
        for c in n.children().filter(Node::is_element) {
            let (s, d) = done.get(&c.id()).copied().unwrap_or((0, 0));
            size = size.saturating_add(s);
            depth = depth.max(d);
        }
        if let Some(t) = target(&n) {
            let (s, d) = done.get(&t.id()).copied().unwrap_or((0, 0));
            size = size.saturating_add(s);
            depth = depth.max(d.saturating_add(1));
        }
        if size > MAX_USE_EXPANSION {
            return Err(Refusal::file(format!(
                "its <use> references expand to more than {MAX_USE_EXPANSION} elements \
                 (the limit MAX_USE_EXPANSION)"
            )));
        }
        if depth > MAX_USE_DEPTH {
            return Err(Refusal::file(format!(
                "its <use> references chain more than {MAX_USE_DEPTH} deep \
                 (the limit MAX_USE_DEPTH)"
            )));
        }
        open.remove(&n.id());
        done.insert(n.id(), (size, depth));
    }
    Ok(())
}

/// A warning for each kind of element that draws but is not read as part of the object.
pub(crate) fn unread_elements(doc: &Document) -> Vec<String> {
    let mut out = Vec::new();
    for (tag, why) in [
        (
            "text",
            "text is not part of the object (convert it to paths)",
        ),
        ("image", "raster images are not part of the object"),
        ("foreignObject", "foreign content is not part of the object"),
    ] {
        let n = doc
            .descendants()
            .filter(|n| n.is_element() && n.tag_name().name() == tag)
            .count();
        if n > 0 {
            let s = if n == 1 { "" } else { "s" };
            out.push(format!("{n} <{tag}> element{s} not read: {why}"));
        }
    }
    out
}
