//! The `polygon` field of every polygon-form document, in any of its forms, cleaned; and
//! contacts on it given as `{"edge", "t"}` or as `{"point"}`.
//!
//! `polygon` is one of:
//! - an array of `[x, y]` (a closing repeat of the first vertex is dropped);
//! - a WKT string, `"POLYGON ((x y, …))"` (or a `MULTIPOLYGON` of one polygon), read by the
//!   `wkt` crate; z and m values are ignored;
//! - a GeoJSON Polygon `{"type": "Polygon", "coordinates": [[[x, y], …]]}`, or a Feature or a
//!   MultiPolygon holding one (a third coordinate, the altitude, is ignored);
//! - `{"exterior": [[x, y], …], "holes"?: [[[x, y], …], …], "source"?: {…}}`; `source` (an
//!   object, what a file importer says about the reading: format, units, transform,
//!   warnings) changes nothing here and is repeated in the `polygon` answer;
//! - the answer of `grasp2d polygon` (an object with `polygon` and `edges`): its cleaned
//!   rings, and its `center_of_mass` unless the document gives one.
//!
//! Holes are a WKT or GeoJSON polygon's interior rings, or `"holes"`: each is cleaned as the
//! exterior is, and errors about it name `polygon.holes[k]` (the k-th interior ring) whatever
//! the form. `{"file": PATH}` is read by the Python package and the command line, which hand
//! this crate what the file holds; here it is an error (this crate reads no files).
//!
//! The vertices are then cleaned by [`grasp2d::geometry::outline::clean`] (closing repeats,
//! collinear edges merged, `"simplify": tol` if given) and built into a [`Polygon`] (with
//! [`Polygon::with_holes`]); edge indices in the document and the answer are those of the
//! cleaned polygon — the exterior's edges, then each hole's (docs/conventions.md, "Holes") —
//! which `grasp2d polygon` lists with the input vertices along each edge.

use crate::fields::{as_number, join, number, object, only_keys, optional_number, point, shown};
use grasp2d::error::{Error, Result};
use grasp2d::geometry::fingertip::Fingertip;
use grasp2d::geometry::obstacles::Obstacles;
use grasp2d::geometry::outline::{clean, Cleaned};
use grasp2d::geometry::polygon::{Edge, Point};
use grasp2d::Polygon;
use serde_json::{json, Map, Value};

/// The keys of a document that describe its polygon (each command adds its own).
pub const POLYGON_KEYS: &[&str] = &["polygon", "center_of_mass", "simplify"];

/// A document's polygon, cleaned, and how it was cleaned.
#[derive(Debug, Clone)]
pub struct Outline {
    /// The polygon built from the cleaned vertices.
    pub polygon: Polygon,
    /// The cleaning of the exterior: which input vertex each polygon vertex is.
    pub cleaned: Cleaned,
    /// The cleaning of each hole, in order.
    pub holes: Vec<Cleaned>,
    /// Largest distance of a contact point from its edge (`snap_tolerance`), if given.
    pub snap_tolerance: Option<f64>,
    /// The `source` of an `{"exterior", …}` polygon (what its file importer reported).
    pub source: Option<Value>,
}

fn kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

/// Deepest parenthesis nesting of a WKT polygon read (a MULTIPOLYGON needs 3).
pub const MAX_WKT_DEPTH: usize = 8;

/// The rings of a `polygon`, uncleaned: the exterior, then the holes.
pub type Rings = (Vec<Point>, Vec<Vec<Point>>);

/// A list of `[x, y]` points (GeoJSON positions may have a third coordinate, ignored).
fn points(v: &Value, path: &str, geojson: bool) -> Result<Vec<Point>> {
    let list = v.as_array().ok_or_else(|| {
        Error::invalid(
            path,
            format!("must be an array of [x, y] points, got {}", kind(v)),
        )
    })?;
    list.iter()
        .enumerate()
        .map(|(i, p)| {
            let field = format!("{path}[{i}]");
            match p.as_array() {
                Some(a) if geojson && a.len() == 3 => Ok([
                    as_number(&a[0], &format!("{field}[0]"))?,
                    as_number(&a[1], &format!("{field}[1]"))?,
                ]),
                _ => point(p, &field),
            }
        })
        .collect()
}

/// The rings of a GeoJSON Polygon's `coordinates`: the outer one, then the interior ones.
fn geojson_rings(coords: &Value, path: &str) -> Result<Rings> {
    let rings = coords.as_array().ok_or_else(|| {
        Error::invalid(
            path,
            format!("must be an array of linear rings, got {}", kind(coords)),
        )
    })?;
    if rings.is_empty() {
        return Err(Error::invalid(
            path,
            "is empty: a Polygon needs its outer ring",
        ));
    }
    let exterior = points(&rings[0], &format!("{path}[0]"), true)?;
    let holes = rings[1..]
        .iter()
        .enumerate()
        .map(|(k, r)| points(r, &format!("{path}[{}]", k + 1), true))
        .collect::<Result<_>>()?;
    Ok((exterior, holes))
}

/// A GeoJSON object (`"type"` given): a Polygon, or a Feature or MultiPolygon of one.
fn geojson(map: &Map<String, Value>, path: &str) -> Result<Rings> {
    let ty = map
        .get("type")
        .and_then(Value::as_str)
        .ok_or_else(|| Error::invalid(join(path, "type"), "must be a string (a GeoJSON type)"))?;
    match ty {
        "Polygon" => {
            only_keys(map, &["type", "coordinates", "bbox"], path)?;
            let coords = map
                .get("coordinates")
                .ok_or_else(|| Error::invalid(join(path, "coordinates"), "is missing"))?;
            geojson_rings(coords, &join(path, "coordinates"))
        }
        "MultiPolygon" => {
            only_keys(map, &["type", "coordinates", "bbox"], path)?;
            let field = join(path, "coordinates");
            let polys = map
                .get("coordinates")
                .and_then(Value::as_array)
                .ok_or_else(|| Error::invalid(&field, "must be an array of polygons"))?;
            if polys.len() != 1 {
                return Err(Error::invalid(
                    &field,
                    format!(
                        "holds {} polygons; give one polygon (one object)",
                        polys.len()
                    ),
                ));
            }
            geojson_rings(&polys[0], &format!("{field}[0]"))
        }
        "Feature" => {
            only_keys(map, &["type", "geometry", "properties", "id", "bbox"], path)?;
            let field = join(path, "geometry");
            let g = map
                .get("geometry")
                .ok_or_else(|| Error::invalid(&field, "is missing"))?;
            geojson(object(g, &field)?, &field)
        }
        other => Err(Error::invalid(
            join(path, "type"),
            format!(
                "is the GeoJSON type {}; expected \"Polygon\" (or a Feature or a MultiPolygon of one polygon)",
                shown(&Value::from(other))
            ),
        )),
    }
}

/// A WKT string: a POLYGON, or a MULTIPOLYGON of one polygon.
fn wkt(text: &str, path: &str) -> Result<Rings> {
    use wkt::Wkt;
    // The wkt parser recurses per parenthesis (GEOMETRYCOLLECTION in GEOMETRYCOLLECTION …):
    // a polygon needs 2 levels, a multipolygon 3, so anything deeper is refused before it
    // can exhaust the stack.
    let mut depth = 0usize;
    for c in text.chars() {
        match c {
            '(' => {
                depth += 1;
                if depth > MAX_WKT_DEPTH {
                    return Err(Error::invalid(
                        path,
                        format!("is WKT nested more than {MAX_WKT_DEPTH} parentheses deep; expected a POLYGON"),
                    ));
                }
            }
            ')' => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    let end = wkt_end(text);
    let rest = text[end..].trim();
    if !rest.is_empty() {
        let shown: String = rest.chars().take(24).collect();
        let more = if rest.chars().count() > 24 { "…" } else { "" };
        return Err(Error::invalid(
            path,
            format!(
                "has text after the end of its WKT geometry (\"{shown}{more}\"); give one \
                 POLYGON (GEOS refuses it too: \"Unexpected text after end of geometry\")"
            ),
        ));
    }
    let geometry: Wkt<f64> = text.trim().parse().map_err(|e| {
        Error::invalid(
            path,
            format!(
                "is a string but not valid WKT ({e}); expected \"POLYGON ((x y, …))\", an array of [x, y], a GeoJSON Polygon or {{\"exterior\": […]}}"
            ),
        )
    })?;
    let polygon = match geometry {
        Wkt::Polygon(p) => p,
        Wkt::MultiPolygon(m) => {
            let (mut polys, _) = m.into_inner();
            if polys.is_empty() {
                return Err(Error::invalid(
                    path,
                    "is an empty WKT MULTIPOLYGON (EMPTY): there is no object to grasp",
                ));
            }
            if polys.len() != 1 {
                return Err(Error::invalid(
                    path,
                    format!(
                        "is a WKT MULTIPOLYGON of {} polygons; give one polygon",
                        polys.len()
                    ),
                ));
            }
            polys.remove(0)
        }
        other => {
            let name = format!("{other}");
            let name = name.split(['(', ' ']).next().unwrap_or("").to_string();
            return Err(Error::invalid(
                path,
                format!("is a WKT {name}; expected a POLYGON"),
            ));
        }
    };
    let ring = |r: &wkt::types::LineString<f64>| -> Vec<Point> {
        r.coords().iter().map(|c| [c.x, c.y]).collect()
    };
    let rings = polygon.rings();
    match rings.split_first() {
        None => Err(Error::invalid(
            path,
            "is an empty WKT POLYGON (EMPTY): there is no object to grasp",
        )),
        Some((ext, _)) if ext.coords().is_empty() => Err(Error::invalid(
            path,
            "is a WKT POLYGON whose exterior ring is EMPTY: there is no object to grasp",
        )),
        // An EMPTY interior ring bounds nothing: no hole, as GEOS reads it (the area is the
        // exterior's); the holes are numbered without it.
        Some((ext, holes)) => Ok((
            ring(ext),
            holes
                .iter()
                .filter(|h| !h.coords().is_empty())
                .map(ring)
                .collect(),
        )),
    }
}

/// The byte index just past the geometry at the start of the WKT `text`: past the word EMPTY
/// when it comes before any parenthesis, else past the parenthesis that closes the first one
/// (the end of the text when it never closes: the parser then says what is missing).
fn wkt_end(text: &str) -> usize {
    let open = text.find('(');
    let upper = text.to_ascii_uppercase();
    if let Some(e) = upper.find("EMPTY") {
        if open.is_none_or(|o| e < o) {
            return e + "EMPTY".len();
        }
    }
    let Some(open) = open else {
        return text.len();
    };
    let mut depth = 0usize;
    for (i, c) in text[open..].char_indices() {
        match c {
            '(' => depth += 1,
            ')' => {
                depth = depth.saturating_sub(1);
                if depth == 0 {
                    return open + i + 1;
                }
            }
            _ => {}
        }
    }
    text.len()
}

/// The rings of `polygon` in any of its forms (see the module docs), uncleaned.
pub fn vertices(v: &Value, path: &str) -> Result<Rings> {
    match v {
        Value::Array(_) => Ok((points(v, path, false)?, Vec::new())),
        Value::String(s) => wkt(s, path),
        Value::Object(map) => {
            if map.contains_key("type") {
                return geojson(map, path);
            }
            if let Some(answer) = polygon_answer(map) {
                return answer_rings(answer, path);
            }
            if map.contains_key("file") {
                return Err(Error::invalid(
                    join(path, "file"),
                    "files are read by the grasp2d command line and Python package; this \
                     front end takes the polygon itself (an array of [x, y], WKT or GeoJSON)",
                ));
            }
            only_keys(map, &["exterior", "holes", "source"], path)?;
            if let Some(src) = map.get("source") {
                if !src.is_object() {
                    return Err(Error::invalid(
                        join(path, "source"),
                        format!("must be an object (what the importer reported), got {}", kind(src)),
                    ));
                }
            }
            let holes = hole_rings(map, path)?;
            let ext = map
                .get("exterior")
                .ok_or_else(|| Error::invalid(join(path, "exterior"), "is missing"))?;
            Ok((points(ext, &join(path, "exterior"), false)?, holes))
        }
        other => Err(Error::invalid(
            path,
            format!(
                "must be an array of [x, y], a WKT string, a GeoJSON Polygon or {{\"exterior\": […]}}, got {}",
                kind(other)
            ),
        )),
    }
}

/// `map` when it is the answer of `grasp2d polygon` (its `polygon` and `edges` keys), which
/// any command takes back as its polygon: `grasp2d polygon part.svg > part.json` and then
/// `{"polygon": <part.json>}` (its other keys are what the answer reports about it).
pub fn polygon_answer(map: &Map<String, Value>) -> Option<&Map<String, Value>> {
    (map.contains_key("polygon") && map.contains_key("edges")).then_some(map)
}

/// The rings of a `grasp2d polygon` answer: its cleaned `polygon` and `holes` (cleaning them
/// again changes nothing, so the edge numbers stay the answer's).
fn answer_rings(answer: &Map<String, Value>, path: &str) -> Result<Rings> {
    let ext = points(&answer["polygon"], &join(path, "polygon"), false)?;
    Ok((ext, hole_rings(answer, path)?))
}

/// The `holes` of `{"exterior", "holes"}` or of a `grasp2d polygon` answer: an array of rings,
/// each named `holes[k]` in its errors; none when absent or null.
fn hole_rings(map: &Map<String, Value>, path: &str) -> Result<Vec<Vec<Point>>> {
    let field = join(path, "holes");
    match map.get("holes") {
        None | Some(Value::Null) => Ok(Vec::new()),
        Some(Value::Array(a)) => a
            .iter()
            .enumerate()
            .map(|(k, r)| points(r, &format!("{field}[{k}]"), false))
            .collect(),
        Some(other) => Err(Error::invalid(
            field,
            format!(
                "must be an array of rings (arrays of [x, y]), got {}",
                kind(other)
            ),
        )),
    }
}

/// The polygon of a document (`polygon`, `center_of_mass`, `simplify`, and
/// `snap_tolerance` when the document has contacts), cleaned and validated.
pub fn read(map: &Map<String, Value>, path: &str) -> Result<Outline> {
    let p = join(path, "polygon");
    let raw = map
        .get("polygon")
        .ok_or_else(|| Error::invalid(&p, "is missing"))?;
    let (input, hole_inputs) = vertices(raw, &p)?;
    let simplify = optional_number(map, "simplify", path)?;
    let cleaned = clean(&input, simplify).map_err(|e| rename(e, path, None, &[]))?;
    let holes = hole_inputs
        .iter()
        .enumerate()
        .map(|(k, h)| {
            clean(h, simplify).map_err(|e| {
                let e = match e {
                    Error::InvalidInput { field, reason } => Error::InvalidInput {
                        field: match field.strip_prefix("polygon[") {
                            Some(rest) => format!("polygon.holes[{k}][{rest}"),
                            None => field,
                        },
                        reason,
                    },
                    e => e,
                };
                rename(e, path, None, &[])
            })
        })
        .collect::<Result<Vec<Cleaned>>>()?;
    // The document's centre of mass, else that of a `grasp2d polygon` answer given back.
    let com = match map.get("center_of_mass") {
        None | Some(Value::Null) => match raw.as_object().and_then(polygon_answer) {
            Some(answer) => match answer.get("center_of_mass") {
                None | Some(Value::Null) => None,
                Some(v) => Some(point(v, &join(&p, "center_of_mass"))?),
            },
            None => None,
        },
        Some(v) => Some(point(v, &join(path, "center_of_mass"))?),
    };
    let polygon = Polygon::with_holes(
        cleaned.vertices.clone(),
        holes.iter().map(|h| h.vertices.clone()).collect(),
        com,
    )
    .map_err(|e| rename(e, path, Some(&cleaned), &holes))?;
    let snap_tolerance = match optional_number(map, "snap_tolerance", path)? {
        Some(t) => Some(grasp2d::error::non_negative(
            join(path, "snap_tolerance"),
            t,
        )?),
        None => None,
    };
    let source = raw.as_object().and_then(|m| m.get("source")).cloned();
    Ok(Outline {
        polygon,
        cleaned,
        holes,
        snap_tolerance,
        source,
    })
}

/// The core's errors name `polygon[j]` and `polygon.holes[k][j]` (for [`Polygon::with_holes`],
/// `j` a cleaned vertex) and `simplify`: the vertex is renamed to the input vertex it is (and so
/// is a vertex a reason says it repeats), and the field is put under the document's path.
fn rename(e: Error, path: &str, cleaned: Option<&Cleaned>, holes: &[Cleaned]) -> Error {
    let e = match (e, cleaned) {
        (Error::InvalidInput { field, reason }, Some(c)) => {
            // The ring the field names, and the rest of the field after `[`.
            let (prefix, ring, rest) = match field.strip_prefix("polygon.holes[").and_then(|r| {
                let (k, rest) = r.split_once(']')?;
                let k: usize = k.parse().ok()?;
                Some((k, rest.strip_prefix('[')?))
            }) {
                Some((k, rest)) => (format!("polygon.holes[{k}]"), holes.get(k), rest),
                None => match field.strip_prefix("polygon[") {
                    Some(rest) => ("polygon".to_string(), Some(c), rest),
                    None => (String::new(), None, ""),
                },
            };
            let input_index = |j: &str| {
                j.parse::<usize>()
                    .ok()
                    .and_then(|j| ring.and_then(|c| c.kept.get(j).copied()))
            };
            let renamed = rest
                .split_once(']')
                .and_then(|(j, tail)| Some((input_index(j)?, tail)));
            match renamed {
                Some((i, tail)) => {
                    let reason = match reason
                        .strip_prefix("repeats vertex ")
                        .and_then(|r| r.split_once(' '))
                        .and_then(|(j, rest)| Some((input_index(j)?, rest)))
                    {
                        Some((i, rest)) => format!("repeats vertex {i} {rest}"),
                        None => reason,
                    };
                    Error::InvalidInput {
                        field: format!("{prefix}[{i}]{tail}"),
                        reason,
                    }
                }
                None => Error::InvalidInput { field, reason },
            }
        }
        (e, _) => e,
    };
    if path.is_empty() {
        e
    } else {
        e.within(path)
    }
}

/// One contact on the polygon: `{"edge": i, "t": t}` or `{"point": [x, y]}` (snapped to
/// the nearest edge, within `snap_tolerance`, default [`grasp2d::tolerances::SNAP`] × the
/// polygon's extent). `path` names the contact, e.g. `contacts[2]`.
pub fn contact(outline: &Outline, item: &Value, path: &str) -> Result<(Edge, f64)> {
    let cm = object(item, path)?;
    only_keys(cm, &["edge", "t", "point"], path)?;
    if let Some(p) = cm.get("point") {
        if cm.contains_key("edge") || cm.contains_key("t") {
            return Err(Error::invalid(
                path,
                "give either point or edge and t, not both",
            ));
        }
        let field = join(path, "point");
        let p = point(p, &field)?;
        return outline.polygon.snap(p, outline.snap_tolerance, &field);
    }
    let e = outline
        .polygon
        .edge_checked(crate::fields::index(cm, "edge", path)?, &join(path, "edge"))?;
    let t = e.check_t(number(cm, "t", path)?, &join(path, "t"))?;
    Ok((e, t))
}

/// An edge named by its index `i` or by a point on it, `{"point": [x, y]}` (snapped as a
/// contact is, [`contact`]): `fourth_edge` and the `edges` of `regions`. `path` names it.
pub fn edge_ref(outline: &Outline, item: &Value, path: &str) -> Result<Edge> {
    if let Value::Object(m) = item {
        only_keys(m, &["point"], path)?;
        let field = join(path, "point");
        let p = m
            .get("point")
            .ok_or_else(|| Error::invalid(&field, "is missing"))?;
        let p = point(p, &field)?;
        return Ok(outline.polygon.snap(p, outline.snap_tolerance, &field)?.0);
    }
    match item.as_i64() {
        Some(i) => outline.polygon.edge_checked(i, path),
        None => {
            as_number(item, path)?;
            Err(Error::invalid(
                path,
                format!(
                    "must be an integer edge index (or {{\"point\": [x, y]}}), got {}",
                    shown(item)
                ),
            ))
        }
    }
}

/// A contact in an answer: `{"edge", "t", "point", "reachable"}` (reachable: a finger coming
/// from outside along the inward normal meets the object first there,
/// [`grasp2d::geometry::reach`]).
pub fn contact_answer(poly: &Polygon, edge: &Edge, t: f64) -> Value {
    contact_answer_for(poly, &Fingertip::point(), &Obstacles::none(), edge, t)
}

/// [`contact_answer`] for a fingertip `tip` among `obstacles`: `reachable` says whether it
/// reaches the contact without meeting them ([`grasp2d::geometry::fingertip`]; a point
/// finger's with no obstacles is [`grasp2d::geometry::reach`]'s).
pub fn contact_answer_for(
    poly: &Polygon,
    tip: &Fingertip,
    obstacles: &Obstacles,
    edge: &Edge,
    t: f64,
) -> Value {
    let reachable =
        grasp2d::geometry::fingertip::reachable_among(poly, tip, obstacles, edge.index, t);
    json!({
        "edge": edge.index,
        "t": t,
        "point": edge.point_at(t),
        "reachable": reachable,
    })
}
