//! Deserialisation of the internally tagged spec enums (`path`, obstacles,
//! motions) with the exact field path in errors.
//!
//! serde's derive for an internally tagged enum buffers the object and then
//! deserialises the variant from the buffer, out of sight of
//! `serde_path_to_error`: a wrong type at `path.from` was reported at
//! `path`. Here the object is read as a JSON map, its tag taken out, and the
//! rest deserialised as the externally tagged mirror of the enum (a serde
//! `remote` definition, checked against the real enum by the compiler) with
//! its own path tracker. The inner path travels to [`split_path`] at the
//! start of the error message, between two [`MARK`]s; nested tagged enums
//! (an obstacle's motion) extend it.

use serde::de::{DeserializeOwned, Deserializer, Error};
use serde::Deserialize;
use serde_json::{Map, Value};
use serde_path_to_error::Segment;

/// Delimits the inner field path at the start of an error message.
const MARK: char = '\u{1f}';

fn marked(path: &str, message: &str) -> String {
    format!("{MARK}{path}{MARK}{message}")
}

/// Split an error message into the inner field path it carries (empty if
/// none) and the message proper.
pub(crate) fn split_path(message: &str) -> (&str, &str) {
    message
        .strip_prefix(MARK)
        .and_then(|rest| rest.split_once(MARK))
        .unwrap_or(("", message))
}

/// `outer` joined with `inner` (`inner` a key path or an index `[i]...`).
pub(crate) fn join(outer: &str, inner: &str) -> String {
    match (outer.is_empty(), inner.is_empty()) {
        (_, true) => outer.to_string(),
        (true, false) => inner.to_string(),
        (false, false) if inner.starts_with('[') => format!("{outer}{inner}"),
        (false, false) => format!("{outer}.{inner}"),
    }
}

/// Deserialise `W` (a wrapper around the externally tagged mirror of an
/// enum) from an object whose variant is named by its `tag` key.
pub(crate) fn deserialize<'de, D, W>(
    deserializer: D,
    tag: &'static str,
    variants: &'static [&'static str],
) -> Result<W, D::Error>
where
    D: Deserializer<'de>,
    W: DeserializeOwned,
{
    let mut map = Map::<String, Value>::deserialize(deserializer)?;
    let name = match map.remove(tag) {
        None => return Err(D::Error::missing_field(tag)),
        Some(Value::String(name)) => name,
        Some(other) => {
            let e = D::Error::invalid_type(unexpected(&other), &"a variant name (a string)");
            return Err(D::Error::custom(marked(tag, &e.to_string())));
        }
    };
    if !variants.contains(&name.as_str()) {
        let e = D::Error::unknown_variant(&name, variants);
        return Err(D::Error::custom(marked(tag, &e.to_string())));
    }
    let external = Value::Object(Map::from_iter([(name, Value::Object(map))]));
    serde_path_to_error::deserialize::<_, W>(external).map_err(|e| {
        // The first segment is the variant the mirror was given.
        let mut path = String::new();
        for segment in e.path().iter().skip(1) {
            match segment {
                Segment::Seq { index } => path.push_str(&format!("[{index}]")),
                Segment::Map { key } | Segment::Enum { variant: key } => {
                    path = join(&path, key);
                }
                Segment::Unknown => path = join(&path, "?"),
            }
        }
        let message = e.into_inner().to_string();
        let (nested, message) = split_path(&message);
        D::Error::custom(marked(&join(&path, nested), message))
    })
}

fn unexpected(value: &Value) -> serde::de::Unexpected<'_> {
    use serde::de::Unexpected;
    match value {
        Value::Null => Unexpected::Unit,
        Value::Bool(b) => Unexpected::Bool(*b),
        Value::Number(n) => match (n.as_u64(), n.as_i64(), n.as_f64()) {
            (Some(u), _, _) => Unexpected::Unsigned(u),
            (None, Some(i), _) => Unexpected::Signed(i),
            (None, None, Some(f)) => Unexpected::Float(f),
            (None, None, None) => Unexpected::Other("number"),
        },
        Value::String(s) => Unexpected::Str(s),
        Value::Array(_) => Unexpected::Seq,
        Value::Object(_) => Unexpected::Map,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::task::{SpecErrorKind, TaskSpec};

    /// The study spec with one edit, parsed: the error's field and message.
    fn reject(edit: impl FnOnce(&mut Value)) -> (String, String) {
        let mut v: Value = serde_json::from_str(crate::task::scenario("study").unwrap()).unwrap();
        edit(&mut v);
        let e = TaskSpec::from_json(&v.to_string()).unwrap_err();
        assert_eq!(e.kind, SpecErrorKind::Invalid, "{e}");
        (e.field, e.message)
    }

    /// Errors inside the tagged enums name the full field path, nested
    /// enums included; errors of the object itself name the object.
    #[test]
    fn errors_inside_tagged_enums_name_the_full_field() {
        let sine =
            serde_json::json!({"type": "sine", "axis": [0, 1, 0], "amplitude": "a", "period": 8});
        type Edit = Box<dyn FnOnce(&mut Value)>;
        let cases: Vec<(Edit, &str, &str)> = vec![
            (
                Box::new(|v| v["path"]["from"] = "x".into()),
                "path.from",
                "invalid type",
            ),
            (
                Box::new(|v| {
                    v["path"] =
                        serde_json::json!({"type": "polyline", "points": [[0, 0, 0], [1, "a", 0]]})
                }),
                "path.points[1][1]",
                "invalid type",
            ),
            (
                Box::new(|v| v["path"]["type"] = "spiral".into()),
                "path.type",
                "unknown variant `spiral`",
            ),
            (
                Box::new(|v| v["path"]["type"] = 7.into()),
                "path.type",
                "integer `7`",
            ),
            (
                Box::new(|v| v["path"]["bogus"] = 1.into()),
                "path.bogus",
                "unknown field `bogus`",
            ),
            (
                Box::new(|v| v["path"].as_object_mut().unwrap().clear()),
                "path.type",
                "missing field `type`",
            ),
            (Box::new(|v| v["path"] = 5.into()), "path", "expected a map"),
            (
                Box::new(|v| v["obstacles"][0]["radius"] = "big".into()),
                "obstacles[0].radius",
                "invalid type",
            ),
            (
                Box::new(move |v| v["obstacles"][1]["motion"] = sine),
                "obstacles[1].motion.amplitude",
                "invalid type",
            ),
            (
                Box::new(|v| v["obstacles"][1]["shape"] = Value::Null),
                "obstacles[1].shape",
                "null",
            ),
        ];
        for (edit, field, message) in cases {
            let (f, m) = reject(edit);
            assert_eq!(f, field, "{m}");
            assert!(m.contains(message), "{field}: {m}");
            assert!(!m.contains(MARK), "{m:?}");
        }
    }

    /// The mirrors keep the defaults: the parsed study equals its
    /// serialisation parsed again, and omitted defaults are filled in.
    #[test]
    fn mirrors_parse_what_the_enums_serialise() {
        for (name, text) in crate::task::SCENARIOS {
            let spec = TaskSpec::from_json(text).unwrap();
            let again = TaskSpec::from_json(&serde_json::to_string(&spec).unwrap()).unwrap();
            assert_eq!(spec, again, "{name}");
        }
        let mut v: Value = serde_json::from_str(crate::task::scenario("study").unwrap()).unwrap();
        v["obstacles"][0].as_object_mut().unwrap().remove("axis");
        let spec = TaskSpec::from_json(&v.to_string()).unwrap();
        let crate::task::spec::ObstacleSpec::Cylinder { axis, motion, .. } = &spec.obstacles[0]
        else {
            panic!("a cylinder");
        };
        assert_eq!((*axis, motion), ([0.0, 0.0, 1.0], &None));
    }

    #[test]
    fn paths_are_joined_and_split() {
        assert_eq!(join("path", "from"), "path.from");
        assert_eq!(join("path", "points[2]"), "path.points[2]");
        assert_eq!(
            join("obstacles[1]", "motion.amplitude"),
            "obstacles[1].motion.amplitude"
        );
        assert_eq!(join("", "from"), "from");
        assert_eq!(join("path", ""), "path");
        assert_eq!(split_path(&marked("from", "bad")), ("from", "bad"));
        assert_eq!(split_path("plain"), ("", "plain"));
    }
}
