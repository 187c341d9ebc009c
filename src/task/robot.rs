//! The one resolver of a spec's `robot`: a built-in name, a registered id
//! or an inline robot (URDF, optional SRDF, base64 meshes, capsule file).

use std::sync::Arc;

use base64::Engine;

use super::spec::{InlineRobotSpec, RobotSpec};
use super::validate::{SpecError, SpecErrorKind};
use crate::robot::{Robot, RobotError, RobotResolver, RobotSource};

fn join(prefix: &str, field: &str) -> String {
    if prefix.is_empty() {
        field.to_string()
    } else {
        format!("{prefix}.{field}")
    }
}

/// The content of an inline robot, meshes decoded (`prefix`: where the
/// inline robot sits in the document, "" for a whole body).
pub fn robot_source(inline: &InlineRobotSpec, prefix: &str) -> Result<RobotSource, SpecError> {
    let meshes = inline
        .meshes
        .iter()
        .map(|(name, b64)| {
            base64::engine::general_purpose::STANDARD
                .decode(b64.trim())
                .map(|bytes| (name.clone(), bytes))
                .map_err(|e| {
                    SpecError::invalid(
                        join(prefix, &format!("meshes.{name}")),
                        format!("not base64: {e}"),
                    )
                })
        })
        .collect::<Result<_, _>>()?;
    Ok(RobotSource {
        urdf: inline.urdf.clone(),
        srdf: inline.srdf.clone(),
        base_link: Some(inline.base_link.clone()),
        tip_link: Some(inline.tip_link.clone()),
        meshes,
        capsules: inline.capsules.as_ref().map(|v| v.to_string()),
    })
}

/// A robot model error as a spec error naming the field it comes from.
pub fn robot_error(e: RobotError, source: &RobotSource, prefix: &str) -> SpecError {
    let field = match &e {
        RobotError::LinkNotFound { link } if source.base_link.as_deref() == Some(link) => {
            "base_link"
        }
        RobotError::LinkNotFound { link } if source.tip_link.as_deref() == Some(link) => "tip_link",
        RobotError::NoChain { .. } => "tip_link",
        RobotError::Mesh { file, .. } => {
            return SpecError::invalid(join(prefix, &format!("meshes.{file}")), e.to_string())
        }
        RobotError::Srdf { .. } => "srdf",
        RobotError::Capsules { .. } => "capsules",
        _ => "urdf",
    };
    SpecError::invalid(join(prefix, field), e.to_string())
}

/// Build an inline robot; returns its content id too.
pub fn build_inline(inline: &InlineRobotSpec, prefix: &str) -> Result<(String, Robot), SpecError> {
    build_inline_with(inline, prefix, None)
}

/// [`build_inline`], stopping soon after `cancel` is set.
pub fn build_inline_with(
    inline: &InlineRobotSpec,
    prefix: &str,
    cancel: Option<&std::sync::atomic::AtomicBool>,
) -> Result<(String, Robot), SpecError> {
    let source = robot_source(inline, prefix)?;
    let robot = source
        .build_with(cancel)
        .map_err(|e| robot_error(e, &source, prefix))?;
    Ok((source.id(), robot))
}

/// Resolve `robot` (field `robot`): a name or id through `robots` (unknown:
/// a [`SpecErrorKind::NotFound`] error), or an inline robot, built by
/// `robots` (which may keep it: the registry builds the same content once).
pub fn resolve_robot(
    spec: &RobotSpec,
    robots: &dyn RobotResolver,
) -> Result<Arc<Robot>, SpecError> {
    match spec {
        RobotSpec::Named(name) => robots.named(name).ok_or_else(|| SpecError {
            field: "robot".into(),
            message: format!(
                "unknown robot '{name}': not a built-in ({}) nor a registered robot's id",
                crate::robot::BUILTIN_ROBOTS.join(", ")
            ),
            kind: SpecErrorKind::NotFound,
        }),
        RobotSpec::Inline(inline) => {
            let source = robot_source(inline, "robot")?;
            robots
                .inline(&source)
                .map_err(|e| robot_error(e, &source, "robot"))
        }
    }
}
