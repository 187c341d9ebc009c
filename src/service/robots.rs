//! Robot resources: self-collision pair listings for `/v1/clearance` (and,
//! as it grows, the robot registry).

use super::dto::PairDto;
use crate::control::ClearanceEval;
use crate::geometry::query::self_pair;
use crate::robot::Robot;

/// Every checked link-link pair at the state of `eval`, as clearance DTOs.
pub(crate) fn self_pair_dtos(robot: &Robot, eval: &ClearanceEval) -> Vec<PairDto> {
    eval.self_pairs
        .iter()
        .map(|&(i, j)| {
            let p = self_pair(&eval.segments_w, &eval.radii, i, j).proximity;
            PairDto {
                link: robot.capsules[i].link.clone(),
                obstacle: robot.capsules[j].link.clone(),
                distance_m: p.distance,
                point_on_link: p.point_on_link.into(),
                point_on_obstacle: p.point_on_obstacle.into(),
                normal: p.normal.into(),
                self_collision: true,
            }
        })
        .collect()
}
