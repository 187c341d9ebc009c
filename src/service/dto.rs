//! Request and response bodies of the non-plan endpoints.

use serde::{Deserialize, Serialize};

use std::collections::BTreeMap;

use crate::robot::{DisabledPair, JointKind, LinkFit, Robot};
use crate::task::spec::{ObstacleSpec, RobotSpec};

/// A joint of a robot description.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct JointDto {
    pub(crate) name: String,
    /// `revolute` (values in rad) or `prismatic` (values in m; the `_rad`
    /// fields then hold metres).
    pub(crate) kind: JointKind,
    /// [rad]; null when unlimited.
    pub(crate) lower_rad: Option<f64>,
    /// [rad]; null when unlimited.
    pub(crate) upper_rad: Option<f64>,
    /// [rad/s]; null when unlimited.
    pub(crate) velocity_limit_rad_s: Option<f64>,
}

/// A link capsule of a robot description (endpoints in the link frame [m]).
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct CapsuleDto {
    pub(crate) link: String,
    pub(crate) from: [f64; 3],
    pub(crate) to: [f64; 3],
    pub(crate) radius_m: f64,
}

/// A capsule in its link's frame [m].
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct LinkCapsuleDto {
    pub(crate) from: [f64; 3],
    pub(crate) to: [f64; 3],
    /// [m]
    pub(crate) radius: f64,
}

/// A link the chain carries and its capsules.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct LinkDto {
    pub(crate) name: String,
    /// Chain frame it moves with (0 = base, i = after joint i).
    pub(crate) frame: usize,
    /// Its parent link (null for the base).
    pub(crate) parent: Option<String>,
    pub(crate) capsules: Vec<LinkCapsuleDto>,
}

/// A robot description.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct RobotDto {
    /// What `robot` takes to use it: the built-in name or the registered id.
    pub(crate) id: String,
    /// Built-in (true) or registered.
    pub(crate) builtin: bool,
    pub(crate) name: String,
    pub(crate) dof: usize,
    pub(crate) base_link: String,
    pub(crate) tip_link: String,
    pub(crate) joints: Vec<JointDto>,
    pub(crate) capsules: Vec<CapsuleDto>,
    pub(crate) links: Vec<LinkDto>,
    /// Link pairs left out of self-collision.
    pub(crate) disabled_pairs: Vec<DisabledPair>,
    /// Capsule pairs checked for self-collision.
    pub(crate) self_pairs: usize,
    /// Fit of the capsules to the collision geometry, per link.
    pub(crate) fits: Vec<LinkFit>,
    /// Named configurations (SRDF group states) [rad or m].
    pub(crate) named_states: BTreeMap<String, Vec<f64>>,
    /// The real collision solids (URDF `<collision>` elements), per link:
    /// what `planner.collision_model: "exact"` certifies with. Empty when
    /// the robot's geometry is its capsules (a capsule file, as the xArm
    /// 7's), where both models are the capsules.
    pub(crate) solids: Vec<SolidDto>,
    /// The values `planner.collision_model` takes, the default first.
    pub(crate) collision_models: Vec<crate::collision::CollisionModel>,
}

/// One collision solid of a link.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct SolidDto {
    pub(crate) link: String,
    pub(crate) kind: crate::geometry::solid::SolidKind,
    /// Vertices of its mesh (8 for a box, 0 for a round primitive).
    pub(crate) vertices: usize,
    /// Whether it is convex (a mesh: its hull within
    /// 1e-6 m of its surface).
    pub(crate) convex: bool,
    /// A mesh's largest hull-to-surface distance [m].
    pub(crate) hull_deviation_m: Option<f64>,
}

fn lim(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

impl RobotDto {
    /// The description of `r`, known as `id`.
    pub(crate) fn new(id: &str, builtin: bool, r: &Robot) -> Self {
        let in_link = |link: &str, p: &crate::math::Vec3| -> [f64; 3] {
            let pose = r
                .links
                .iter()
                .find(|l| l.name == link)
                .map_or(crate::math::Pose::identity(), |l| l.pose_frame_link);
            pose.inverse_transform_point(&nalgebra::Point3::from(*p))
                .coords
                .into()
        };
        Self {
            id: id.to_string(),
            builtin,
            name: r.name.clone(),
            dof: r.dof(),
            base_link: r.base_link.clone(),
            tip_link: r.tip_link.clone(),
            joints: r
                .joints
                .iter()
                .map(|j| JointDto {
                    name: j.name.clone(),
                    kind: j.kind,
                    lower_rad: lim(j.lower),
                    upper_rad: lim(j.upper),
                    velocity_limit_rad_s: lim(j.velocity_limit),
                })
                .collect(),
            capsules: r
                .capsules
                .iter()
                .map(|c| CapsuleDto {
                    link: c.link.clone(),
                    from: in_link(&c.link, &c.a_frame),
                    to: in_link(&c.link, &c.b_frame),
                    radius_m: c.radius,
                })
                .collect(),
            solids: r
                .solids
                .iter()
                .map(|s| SolidDto {
                    link: s.link.clone(),
                    kind: s.solid.kind(),
                    vertices: s.solid.vertices(),
                    convex: s.solid.is_convex(),
                    hull_deviation_m: s.solid.hull_deviation_m(),
                })
                .collect(),
            collision_models: vec![
                crate::collision::CollisionModel::Exact,
                crate::collision::CollisionModel::Capsules,
            ],
            links: r
                .links
                .iter()
                .map(|l| LinkDto {
                    name: l.name.clone(),
                    frame: l.frame,
                    parent: l.parent.map(|p| r.links[p].name.clone()),
                    capsules: r
                        .capsules
                        .iter()
                        .filter(|c| c.link == l.name)
                        .map(|c| LinkCapsuleDto {
                            from: in_link(&c.link, &c.a_frame),
                            to: in_link(&c.link, &c.b_frame),
                            radius: c.radius,
                        })
                        .collect(),
                })
                .collect(),
            disabled_pairs: r.disabled_pairs.clone(),
            self_pairs: r.self_pairs.len(),
            fits: r.fits.clone(),
            named_states: r.named_states.iter().cloned().collect(),
        }
    }
}

/// `POST /v1/kinematics` body.
#[derive(Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub(crate) struct KinematicsRequest {
    /// A built-in name, a registered id or an inline robot.
    #[serde(default)]
    pub(crate) robot: RobotSpec,
    /// Joint angles [rad].
    pub(crate) q: Vec<f64>,
}

/// One frame's pose in the world.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct FrameDto {
    pub(crate) link: String,
    /// Origin [m].
    pub(crate) position: [f64; 3],
    /// Rotation, row-major: p_world = R p_local + position.
    pub(crate) rotation: [[f64; 3]; 3],
}

/// `POST /v1/kinematics` response.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct KinematicsResponse {
    /// The robot's name or id (`inline` for an inline robot).
    pub(crate) robot: String,
    /// The chain frames 0..=n (base, then after each joint).
    pub(crate) frames: Vec<FrameDto>,
    /// Every link the chain carries (`links` order of the robot).
    pub(crate) links: Vec<FrameDto>,
    /// End-effector point [m].
    pub(crate) ee_position: [f64; 3],
    /// 3 x n position Jacobian of the end-effector, row-major [m/rad].
    pub(crate) jacobian: Vec<Vec<f64>>,
    /// 6 x n Jacobian of the end-effector (flange), rows vx vy vz wx wy wz
    /// in world axes [m/rad; 1].
    pub(crate) jacobian6: Vec<Vec<f64>>,
}

/// `POST /v1/clearance` body.
#[derive(Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub(crate) struct ClearanceRequest {
    /// A built-in name, a registered id or an inline robot.
    #[serde(default)]
    pub(crate) robot: RobotSpec,
    /// Joint angles [rad].
    pub(crate) q: Vec<f64>,
    pub(crate) obstacles: Vec<ObstacleSpec>,
    /// Radius of every link capsule [m] (default: the robot's).
    #[serde(default)]
    pub(crate) link_radius: Option<f64>,
}

/// One link-obstacle pair.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct PairDto {
    pub(crate) link: String,
    pub(crate) obstacle: String,
    /// Signed distance [m], negative = penetration depth.
    pub(crate) distance_m: f64,
    pub(crate) point_on_link: [f64; 3],
    pub(crate) point_on_obstacle: [f64; 3],
    /// Unit normal from the obstacle towards the link.
    pub(crate) normal: [f64; 3],
    /// True for a link-link pair (`obstacle` is then the other link).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub(crate) self_collision: bool,
}

/// grad V both ways [m/rad].
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct GradientDto {
    pub(crate) analytic: Vec<f64>,
    pub(crate) numeric: Vec<f64>,
    pub(crate) max_abs_diff: f64,
}

/// A pair within `tie_tolerance_m` of the minimum whose gradient differs
/// from the closest pair's: V = min is not differentiable there.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct TiedPairDto {
    pub(crate) link: String,
    pub(crate) obstacle: String,
    /// Signed distance [m].
    pub(crate) distance_m: f64,
    /// The gradient of this pair's distance [m/rad].
    pub(crate) gradient: Vec<f64>,
}

/// `POST /v1/clearance` response.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct ClearanceResponse {
    /// V(q) [m], the smallest `distance_m` of `pairs` (ties between pairs
    /// broken by link order, then by the obstacles' content, never by list
    /// order); null without obstacles.
    pub(crate) min_m: Option<f64>,
    pub(crate) closest: Option<crate::sim::PairName>,
    pub(crate) pairs: Vec<PairDto>,
    pub(crate) gradient: GradientDto,
    /// Distance [m] within which a pair counts as tied with the closest one.
    pub(crate) tie_tolerance_m: f64,
    /// The pairs tied with the closest one whose gradients differ from its
    /// gradient (`gradient.analytic`); empty when V is differentiable. At a
    /// tie the numeric gradient (a central difference of V = min) mixes the
    /// tied pairs' gradients, so it differs from the analytic one: that is
    /// the non-smoothness of V, not an error.
    pub(crate) ties: Vec<TiedPairDto>,
    /// A sentence on `ties` when there are any.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) note: Option<String>,
}

/// `GET /healthz` response.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct Health {
    /// Always "ok".
    pub(crate) status: &'static str,
    /// Crate version.
    pub(crate) version: &'static str,
}

/// `GET /v1/robots` response.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct RobotList {
    /// Built-in robots first, then registered ones by id.
    pub(crate) robots: Vec<RobotDto>,
    /// Give it as `cursor` for the next page; absent on the last page.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) next_cursor: Option<String>,
}

/// An embedded scenario.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct ScenarioInfo {
    pub(crate) name: String,
    pub(crate) description: Option<String>,
}

/// `GET /v1/scenarios` response.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct ScenarioList {
    pub(crate) scenarios: Vec<ScenarioInfo>,
}

/// The error object.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct ErrorDetail {
    /// Stable code (the list is the schema's enum).
    pub(crate) code: super::ErrorCode,
    /// Human-readable message.
    pub(crate) message: String,
    /// Dotted path of the offending field (`control.dt`), or null.
    pub(crate) field: Option<String>,
}

/// Every error response body.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct ErrorBody {
    pub(crate) error: ErrorDetail,
}

/// A stored scene's description.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct SceneInfo {
    /// Its name.
    pub(crate) name: String,
    /// What it is.
    pub(crate) description: Option<String>,
    /// Number of obstacles.
    pub(crate) obstacles: usize,
    /// When it was last written [ms since the Unix epoch].
    pub(crate) updated_ms: i64,
}

/// `GET /v1/scenes` response.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct SceneList {
    /// Scenes by name (a listing's `description` is cut to 256 characters;
    /// `GET /v1/scenes/{name}` has it whole).
    pub(crate) scenes: Vec<SceneInfo>,
    /// Give it as `cursor` for the next page; absent on the last page.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) next_cursor: Option<String>,
}

/// `GET /v1/scenes` and `GET /v1/robots` query.
#[derive(Deserialize, utoipa::IntoParams)]
#[serde(deny_unknown_fields)]
#[into_params(parameter_in = Query)]
pub(crate) struct PageQuery {
    /// Most entries on the page (1 to 100, default 50).
    #[param(minimum = 1, maximum = 100)]
    pub(crate) limit: Option<u32>,
    /// `next_cursor` of the previous page.
    pub(crate) cursor: Option<String>,
}

impl PageQuery {
    /// The page size, default 50; outside [1, 100] a 400 naming `limit`.
    pub(crate) fn limit(&self) -> Result<u32, super::ApiError> {
        let limit = self.limit.unwrap_or(50);
        if (1..=100).contains(&limit) {
            Ok(limit)
        } else {
            Err(super::ApiError::new(
                axum::http::StatusCode::BAD_REQUEST,
                super::ErrorCode::InvalidQuery,
                "limit must be in [1, 100]",
            )
            .field("limit"))
        }
    }
}

/// Where a stored plan's parts are.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct PlanLinks {
    /// This record.
    #[serde(rename = "self")]
    pub(crate) this: String,
    /// Samples and report as `POST /v1/plan` answers them (JSON; CSV with
    /// `Accept: text/csv`; with geometry for the viewer with
    /// `?include=geometry`).
    pub(crate) samples: String,
    /// The viewer on this plan.
    pub(crate) viewer: String,
}

/// A stored plan: `POST /v1/plans` and `GET /v1/plans/{id}`.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct PlanRecord {
    /// Its id (UUID v7: ids sort by time of storing).
    pub(crate) id: String,
    /// When it was stored [ms since the Unix epoch].
    pub(crate) created_ms: i64,
    /// The task's name.
    pub(crate) name: String,
    /// The robot: built-in name or registered id (`inline` for an inline one).
    pub(crate) robot: String,
    /// Number of samples.
    pub(crate) samples: u64,
    /// Bytes it takes in the store (compressed).
    pub(crate) stored_bytes: u64,
    /// The run's report, as in `POST /v1/plan`.
    #[schema(value_type = Object)]
    pub(crate) report: serde_json::Value,
    /// The task spec it was computed from (absent in listings).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(value_type = Option<Object>)]
    pub(crate) spec: Option<serde_json::Value>,
    /// Links to its parts.
    pub(crate) links: PlanLinks,
}

/// A stored plan in a listing.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct PlanSummary {
    /// Its id.
    pub(crate) id: String,
    /// When it was stored [ms since the Unix epoch].
    pub(crate) created_ms: i64,
    /// The task's name.
    pub(crate) name: String,
    /// The robot.
    pub(crate) robot: String,
    /// Number of samples.
    pub(crate) samples: u64,
    /// Bytes it takes in the store.
    pub(crate) stored_bytes: u64,
    /// Links to its parts.
    pub(crate) links: PlanLinks,
}

/// `GET /v1/plans` response: newest first.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct PlanList {
    pub(crate) plans: Vec<PlanSummary>,
    /// Pass as `cursor` for the next page; null on the last page.
    pub(crate) next_cursor: Option<String>,
}

/// `GET /v1/plans` query.
#[derive(Deserialize, utoipa::IntoParams)]
#[serde(deny_unknown_fields)]
#[into_params(parameter_in = Query)]
pub(crate) struct PlanListQuery {
    /// Most plans on the page (1 to 1000, default 50).
    #[param(minimum = 1, maximum = 1000)]
    pub(crate) limit: Option<u32>,
    /// `next_cursor` of the previous page.
    pub(crate) cursor: Option<String>,
}

/// The `include` query of the plan routes.
#[derive(Deserialize, utoipa::IntoParams)]
#[into_params(parameter_in = Query)]
pub(crate) struct IncludeQuery {
    /// `geometry`: add to each sample `segments` (capsule axis endpoints
    /// [ax,ay,az,bx,by,bz] per link, m), `closest_points` (point_on_link,
    /// point_on_obstacle, normal) and, with moving obstacles,
    /// `obstacle_offsets`; for the viewer at `/`.
    #[param(pattern = "^(geometry)?$")]
    pub(crate) include: Option<String>,
}
