//! The gripper fields of `check` and `synthesize` (issue 22, docs/gripper.md).
//!
//! `"gripper": {"type": "parallel-jaw", "max_opening": w, "min_opening"?: 0, "pad_width"?: 0}`
//! (0: point pads; a finite pad is evaluated by `check` at a pose and refused by the searches;
//! `finger_width` and `finger_length` are refused: not modelled yet), `"jaw": {"angle": a, "offset": o}` for `check` (the closing direction
//! u = (cos a, sin a) and the closing line {p : ⟨p, u⊥⟩ = o}, u⊥ = (−sin a, cos a), in the
//! polygon's coordinates), `"obstacles": [[[x, y], …], …]` (rings the jaws' approach must
//! not meet, nor the fingers' coming along the contact normal; [`grasp2d::geometry::obstacles`]), `"finger": {"radius": r}` (a round fingertip for
//! the point-finger contacts of `check` and `synthesize`: [`grasp2d::geometry::fingertip`]), and
//! the answers' `jaw`, `opening` and `min_mu` fields.

use crate::fields::{number, object, only_keys, optional_number, out, point, shown};
use grasp2d::error::{Error, Result};
use grasp2d::geometry::fingertip::Fingertip;
use grasp2d::gripper::{JawGrasp, JawPose, Obstacles, ParallelJaw};
use grasp2d::synthesis::Contact;
use serde_json::{json, Map, Value};

const GRIPPER_KEYS: &[&str] = &[
    "type",
    "max_opening",
    "min_opening",
    "pad_width",
    "finger_width",
    "finger_length",
];

/// The optional `gripper` of a document.
pub fn read_gripper(map: &Map<String, Value>) -> Result<Option<ParallelJaw>> {
    let Some(v) = map.get("gripper").filter(|v| !v.is_null()) else {
        return Ok(None);
    };
    let g = object(v, "gripper")?;
    only_keys(g, GRIPPER_KEYS, "gripper")?;
    match g.get("type") {
        Some(Value::String(s)) if s == "parallel-jaw" => {}
        None => {
            return Err(Error::invalid(
                "gripper.type",
                "is required: \"parallel-jaw\"",
            ))
        }
        Some(v) => {
            return Err(Error::invalid(
                "gripper.type",
                format!(
                    "must be \"parallel-jaw\" (the only gripper so far), got {}",
                    shown(v)
                ),
            ))
        }
    }
    let jaw = ParallelJaw {
        max_opening: number(g, "max_opening", "gripper")?,
        min_opening: optional_number(g, "min_opening", "gripper")?.unwrap_or(0.0),
        pad_width: optional_number(g, "pad_width", "gripper")?.unwrap_or(0.0),
    };
    for key in ["finger_width", "finger_length"] {
        if g.get(key).is_some_and(|v| !v.is_null()) {
            return Err(Error::invalid(
                format!("gripper.{key}"),
                "the fingers' bodies are not modelled yet (no collision test): leave it out",
            ));
        }
    }
    jaw.validate()?;
    Ok(Some(jaw))
}

/// The optional `obstacles`: `[[[x, y], …], …]`, rings of at least two points that the jaws'
/// approach, or the fingers' along the contact normal, must not meet.
pub fn read_obstacles(map: &Map<String, Value>) -> Result<Obstacles> {
    let Some(v) = map.get("obstacles").filter(|v| !v.is_null()) else {
        return Ok(Obstacles::none());
    };
    let list = v.as_array().ok_or_else(|| {
        Error::invalid(
            "obstacles",
            format!("must be a list of rings, got {}", shown(v)),
        )
    })?;
    let mut rings = Vec::with_capacity(list.len());
    for (k, r) in list.iter().enumerate() {
        let path = format!("obstacles[{k}]");
        let pts = r.as_array().ok_or_else(|| {
            Error::invalid(
                &path,
                format!("must be a ring [[x, y], …], got {}", shown(r)),
            )
        })?;
        rings.push(
            pts.iter()
                .enumerate()
                .map(|(j, p)| point(p, &format!("{path}[{j}]")))
                .collect::<Result<Vec<_>>>()?,
        );
    }
    Obstacles::new(rings)
}

/// The optional `finger`: `{"radius": r}`, a round fingertip of radius r ≥ 0 in the polygon's
/// units (0: a point finger). Refused beside a `gripper`, whose jaws have pads instead.
pub fn read_fingertip(map: &Map<String, Value>) -> Result<Option<Fingertip>> {
    let Some(v) = map.get("finger").filter(|v| !v.is_null()) else {
        return Ok(None);
    };
    if map.get("gripper").is_some_and(|g| !g.is_null()) {
        return Err(Error::invalid(
            "finger",
            "is a fingertip for point-finger contacts; a gripper's jaws have pads instead (gripper.pad_width)",
        ));
    }
    let f = object(v, "finger")?;
    only_keys(f, &["radius"], "finger")?;
    Fingertip::new(number(f, "radius", "finger")?).map(Some)
}

/// The `jaw` pose of a `check` document.
pub fn read_jaw(map: &Map<String, Value>) -> Result<JawPose> {
    let j = object(map.get("jaw").unwrap_or(&Value::Null), "jaw")?;
    only_keys(j, &["angle", "offset"], "jaw")?;
    Ok(JawPose {
        angle: number(j, "angle", "jaw")?,
        offset: number(j, "offset", "jaw")?,
    })
}

/// A contact as `synthesize` writes it.
pub fn contact(c: &Contact) -> Value {
    json!({"edge": c.edge, "t": out(c.t), "point": [out(c.point[0]), out(c.point[1])], "tau": out(c.tau), "reachable": c.reachable})
}

/// `min_mu` for output: a number, or `null` when no friction holds the grasp.
pub fn min_mu_value(m: Option<f64>) -> Value {
    m.map_or(Value::Null, out)
}

/// The `jaw` object of an answer: the pose, the opening and the contacts' least friction.
pub fn jaw_value(g: &JawGrasp) -> Value {
    json!({
        "angle": out(g.pose.angle),
        "offset": out(g.pose.offset),
        "opening": g.opening.map_or(Value::Null, out),
        "min_mu": min_mu_value(g.min_mu),
    })
}
