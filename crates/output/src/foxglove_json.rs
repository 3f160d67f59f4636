//! Foxglove's well-known schemas in their JSON encoding, written by hand for the subset
//! we log (frame transforms and scene entities made of cubes, spheres and cylinders).
//!
//! Foxglove recognises a channel by its schema *name* (`foxglove.FrameTransforms`, ...)
//! with schema encoding `jsonschema` and message encoding `json`; the schema text only
//! describes the fields for its message-path completion. Field names and shapes follow
//! the published definitions (docs.foxglove.dev, "Message schemas"): times are
//! `{sec, nsec}`, vectors `{x, y, z}`, quaternions `{x, y, z, w}`, colours `{r, g, b, a}`
//! in 0..1, and a `SceneEntity` lists every primitive array even when empty.

use serde::Serialize;
use serde_json::{Value, json};

pub const FRAME_TRANSFORMS: &str = "foxglove.FrameTransforms";
pub const SCENE_UPDATE: &str = "foxglove.SceneUpdate";

#[derive(Debug, Clone, Copy, Serialize, PartialEq, Eq)]
pub struct Time {
    pub sec: u32,
    pub nsec: u32,
}

impl Time {
    pub fn from_ns(ns: u64) -> Time {
        Time {
            // u32 seconds cover 136 years of timeline; our timelines are minutes long.
            sec: (ns / 1_000_000_000) as u32,
            nsec: (ns % 1_000_000_000) as u32,
        }
    }
}

#[derive(Debug, Clone, Copy, Serialize)]
pub struct Vector3 {
    pub x: f64,
    pub y: f64,
    pub z: f64,
}

#[derive(Debug, Clone, Copy, Serialize)]
pub struct Quaternion {
    pub x: f64,
    pub y: f64,
    pub z: f64,
    pub w: f64,
}

impl Quaternion {
    pub const IDENTITY: Quaternion = Quaternion {
        x: 0.0,
        y: 0.0,
        z: 0.0,
        w: 1.0,
    };
}

#[derive(Debug, Clone, Copy, Serialize)]
pub struct Color {
    pub r: f64,
    pub g: f64,
    pub b: f64,
    pub a: f64,
}

#[derive(Debug, Clone, Copy, Serialize)]
pub struct Pose {
    pub position: Vector3,
    pub orientation: Quaternion,
}

#[derive(Debug, Serialize)]
pub struct FrameTransform<'a> {
    pub timestamp: Time,
    pub parent_frame_id: &'a str,
    pub child_frame_id: &'a str,
    pub translation: Vector3,
    pub rotation: Quaternion,
}

#[derive(Debug, Serialize)]
pub struct FrameTransforms<'a> {
    pub transforms: Vec<FrameTransform<'a>>,
}

#[derive(Debug, Serialize)]
pub struct CubePrimitive {
    pub pose: Pose,
    pub size: Vector3,
    pub color: Color,
}

#[derive(Debug, Serialize)]
pub struct SpherePrimitive {
    pub pose: Pose,
    pub size: Vector3,
    pub color: Color,
}

#[derive(Debug, Serialize)]
pub struct CylinderPrimitive {
    pub pose: Pose,
    pub size: Vector3,
    pub bottom_scale: f64,
    pub top_scale: f64,
    pub color: Color,
}

#[derive(Debug, Serialize)]
pub struct KeyValuePair<'a> {
    pub key: &'a str,
    pub value: &'a str,
}

#[derive(Debug, Serialize)]
pub struct Duration {
    pub sec: i32,
    pub nsec: u32,
}

/// Arrays of primitives we never emit; serialised as `[]`.
type Unused = [(); 0];

#[derive(Debug, Serialize)]
pub struct SceneEntity<'a> {
    pub timestamp: Time,
    pub frame_id: &'a str,
    pub id: &'a str,
    pub lifetime: Duration,
    pub frame_locked: bool,
    pub metadata: Vec<KeyValuePair<'a>>,
    pub arrows: Unused,
    pub cubes: Vec<CubePrimitive>,
    pub spheres: Vec<SpherePrimitive>,
    pub cylinders: Vec<CylinderPrimitive>,
    pub lines: Unused,
    pub triangles: Unused,
    pub texts: Unused,
    pub models: Unused,
}

/// `SceneEntityDeletionType::MATCHING_ID`.
pub const DELETE_MATCHING_ID: u8 = 0;

#[derive(Debug, Serialize)]
pub struct SceneEntityDeletion<'a> {
    pub timestamp: Time,
    #[serde(rename = "type")]
    pub kind: u8,
    pub id: &'a str,
}

#[derive(Debug, Serialize)]
pub struct SceneUpdate<'a> {
    pub deletions: Vec<SceneEntityDeletion<'a>>,
    pub entities: Vec<SceneEntity<'a>>,
}

fn time_schema(description: &str) -> Value {
    json!({
        "type": "object", "title": "time", "description": description,
        "properties": {
            "sec": {"type": "integer", "minimum": 0},
            "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999}
        }
    })
}

fn xyz_schema(description: &str) -> Value {
    json!({
        "title": "foxglove.Vector3", "type": "object", "description": description,
        "properties": {"x": {"type": "number"}, "y": {"type": "number"}, "z": {"type": "number"}},
        "required": ["x", "y", "z"]
    })
}

fn quaternion_schema(description: &str) -> Value {
    json!({
        "title": "foxglove.Quaternion", "type": "object", "description": description,
        "properties": {
            "x": {"type": "number"}, "y": {"type": "number"},
            "z": {"type": "number"}, "w": {"type": "number"}
        },
        "required": ["x", "y", "z", "w"]
    })
}

fn pose_schema() -> Value {
    json!({
        "title": "foxglove.Pose", "type": "object",
        "properties": {
            "position": xyz_schema("Position in the entity's frame"),
            "orientation": quaternion_schema("Orientation in the entity's frame")
        },
        "required": ["position", "orientation"]
    })
}

fn color_schema() -> Value {
    json!({
        "title": "foxglove.Color", "type": "object",
        "properties": {
            "r": {"type": "number"}, "g": {"type": "number"},
            "b": {"type": "number"}, "a": {"type": "number"}
        },
        "required": ["r", "g", "b", "a"]
    })
}

fn primitive_array(title: &str, extra: &[(&str, Value)]) -> Value {
    let mut properties = serde_json::Map::new();
    properties.insert("pose".into(), pose_schema());
    properties.insert("size".into(), xyz_schema("Size along each axis"));
    properties.insert("color".into(), color_schema());
    let mut required = vec![json!("pose"), json!("size"), json!("color")];
    for (name, schema) in extra {
        properties.insert((*name).into(), schema.clone());
        required.push(json!(name));
    }
    json!({
        "type": "array",
        "items": {"title": title, "type": "object", "properties": properties, "required": required}
    })
}

pub fn frame_transforms_schema() -> Vec<u8> {
    let schema = json!({
        "title": FRAME_TRANSFORMS,
        "description": "An array of FrameTransform messages",
        "type": "object",
        "properties": {
            "transforms": {
                "type": "array",
                "items": {
                    "title": "foxglove.FrameTransform",
                    "type": "object",
                    "properties": {
                        "timestamp": time_schema("Timestamp of transform"),
                        "parent_frame_id": {"type": "string"},
                        "child_frame_id": {"type": "string"},
                        "translation": xyz_schema("Child frame origin in the parent frame"),
                        "rotation": quaternion_schema("Child frame orientation in the parent frame")
                    },
                    "required": ["timestamp", "parent_frame_id", "child_frame_id", "translation", "rotation"]
                }
            }
        },
        "required": ["transforms"]
    });
    serde_json::to_vec(&schema).expect("a json! value always serialises")
}

pub fn scene_update_schema() -> Vec<u8> {
    let any_array = json!({"type": "array", "items": {"type": "object"}});
    let schema = json!({
        "title": SCENE_UPDATE,
        "description": "An update to the entities displayed in a 3D scene",
        "type": "object",
        "properties": {
            "deletions": {
                "type": "array",
                "items": {
                    "title": "foxglove.SceneEntityDeletion",
                    "type": "object",
                    "properties": {
                        "timestamp": time_schema("Only matching entities earlier than this are deleted"),
                        "type": {"oneOf": [
                            {"title": "MATCHING_ID", "const": 0},
                            {"title": "ALL", "const": 1}
                        ]},
                        "id": {"type": "string"}
                    },
                    "required": ["timestamp", "type", "id"]
                }
            },
            "entities": {
                "type": "array",
                "items": {
                    "title": "foxglove.SceneEntity",
                    "type": "object",
                    "properties": {
                        "timestamp": time_schema("Timestamp of the entity"),
                        "frame_id": {"type": "string"},
                        "id": {"type": "string"},
                        "lifetime": {
                            "type": "object", "title": "duration",
                            "properties": {
                                "sec": {"type": "integer"},
                                "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999}
                            }
                        },
                        "frame_locked": {"type": "boolean"},
                        "metadata": {
                            "type": "array",
                            "items": {
                                "title": "foxglove.KeyValuePair", "type": "object",
                                "properties": {"key": {"type": "string"}, "value": {"type": "string"}},
                                "required": ["key", "value"]
                            }
                        },
                        "arrows": any_array,
                        "cubes": primitive_array("foxglove.CubePrimitive", &[]),
                        "spheres": primitive_array("foxglove.SpherePrimitive", &[]),
                        "cylinders": primitive_array("foxglove.CylinderPrimitive", &[
                            ("bottom_scale", json!({"type": "number"})),
                            ("top_scale", json!({"type": "number"}))
                        ]),
                        "lines": any_array,
                        "triangles": any_array,
                        "texts": any_array,
                        "models": any_array
                    },
                    "required": ["timestamp", "frame_id", "id", "lifetime", "frame_locked", "metadata",
                                 "arrows", "cubes", "spheres", "cylinders", "lines", "triangles",
                                 "texts", "models"]
                }
            }
        },
        "required": ["deletions", "entities"]
    });
    serde_json::to_vec(&schema).expect("a json! value always serialises")
}
