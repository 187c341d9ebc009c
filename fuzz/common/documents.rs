//! Bytes into the document readers: the first byte picks the reader, the
//! rest is its text.
//! - `u`: a URDF, built into a robot (no meshes, few samples);
//! - `s`: an SRDF, parsed;
//! - `y`: a MoveIt PlanningScene as YAML;
//! - `r`: a MotionPlanRequest as YAML;
//! - `j`: JSON, through the depth check and the task-spec parser.
//!
//! Nothing may panic or overflow the stack; a document past the depth
//! limit is refused before its parser sees it, and every refusal names the
//! document or a field in it.

use nullpath::depth;
use nullpath::robot::{AcmOptions, NoMeshes, Robot, RobotDescription};
use nullpath::task::moveit::{parse_yaml, MotionPlanRequest, PlanningScene};

/// What a document came to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) enum Outcome {
    /// Not UTF-8, empty, or an unknown selector.
    Skipped,
    /// Refused for its nesting depth.
    TooDeep,
    /// Refused otherwise (malformed or invalid).
    Refused,
    /// Read.
    Read,
}

pub(crate) fn documents(data: &[u8]) -> Outcome {
    let Some((&kind, rest)) = data.split_first() else {
        return Outcome::Skipped;
    };
    let Ok(text) = std::str::from_utf8(rest) else {
        return Outcome::Skipped;
    };
    match kind {
        b'u' | b's' => {
            let deep = depth::check_xml(text, depth::MAX_XML_DEPTH).is_err();
            let read = if kind == b'u' {
                let desc = RobotDescription {
                    urdf: text,
                    base_link: None,
                    tip_link: None,
                    srdf: None,
                    capsules_json: None,
                    fit: Default::default(),
                    acm: AcmOptions {
                        samples: 16,
                        seed: 1,
                    },
                    cancel: None,
                };
                Robot::load(&desc, &NoMeshes)
                    .map(|_| ())
                    .map_err(|e| e.to_string())
            } else {
                nullpath::robot::srdf::parse_srdf(text)
                    .map(|_| ())
                    .map_err(|e| e.to_string())
            };
            match read {
                Ok(()) => {
                    assert!(!deep, "a document past the depth limit was read");
                    Outcome::Read
                }
                Err(m) if m.contains("nested deeper") => Outcome::TooDeep,
                Err(_) => Outcome::Refused,
            }
        }
        b'y' | b'r' => {
            let read = if kind == b'y' {
                parse_yaml::<PlanningScene>(text, "scene").map(|_| ())
            } else {
                parse_yaml::<MotionPlanRequest>(text, "request").map(|_| ())
            };
            match read {
                Ok(()) => Outcome::Read,
                Err(e) => {
                    assert!(!e.field.is_empty(), "no document named: {e:?}");
                    if e.message.contains("nested deeper") {
                        Outcome::TooDeep
                    } else {
                        Outcome::Refused
                    }
                }
            }
        }
        b'j' => {
            if depth::check_json(text, depth::MAX_JSON_DEPTH).is_err() {
                return Outcome::TooDeep;
            }
            match nullpath::task::TaskSpec::from_json(text) {
                Ok(_) => Outcome::Read,
                Err(_) => Outcome::Refused,
            }
        }
        _ => Outcome::Skipped,
    }
}
