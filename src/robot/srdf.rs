//! SRDF (MoveIt's semantic robot description): the link pairs whose
//! collisions are disabled, planning-group chains and named states.
//! Unknown elements are ignored.

use xml::reader::{EventReader, XmlEvent};

use super::{Robot, RobotError};
use crate::geometry::exact::closest_points_segment_segment;
use crate::math::Lcg;

/// How disabled pairs are computed when no SRDF is given (as MoveIt's
/// setup assistant does): adjacent links and pairs in contact in all or in
/// none of `samples` random configurations (uniform within the limits,
/// continuous joints in [-pi, pi], drawn from `seed`). Unlike the setup
/// assistant, pairs in contact at q = 0 are not disabled for that alone
/// (q = 0 is a folded pose for some arms, the xArm 7 among them).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AcmOptions {
    /// Random configurations (MoveIt's default: 10000).
    pub samples: usize,
    /// Seed of the configurations.
    pub seed: u64,
}

impl Default for AcmOptions {
    fn default() -> Self {
        Self {
            samples: 10_000,
            seed: 1,
        }
    }
}

/// The disabled pairs of `robot` (its capsules and links as built), sorted:
/// `Adjacent` (joined by a joint, also through links without capsules),
/// `Always` and `Never` (in contact in every / no sample).
/// `None` when `cancel` was set before the sampling finished.
pub(crate) fn sample_disabled_pairs(
    robot: &Robot,
    options: &AcmOptions,
    cancel: Option<&std::sync::atomic::AtomicBool>,
) -> Option<Vec<DisabledPair>> {
    let links = &robot.links;
    let n = links.len();
    let has_geometry: Vec<bool> = links
        .iter()
        .map(|l| robot.capsules.iter().any(|c| c.link == l.name))
        .collect();
    let index = |name: &str| links.iter().position(|l| l.name == name);
    let cap_link: Vec<Option<usize>> = robot.capsules.iter().map(|c| index(&c.link)).collect();
    let mut reason: Vec<Vec<Option<&'static str>>> = vec![vec![None; n]; n];
    let set = |reason: &mut Vec<Vec<Option<&'static str>>>, a: usize, b: usize, why| {
        if a != b && reason[a][b].is_none() {
            reason[a][b] = Some(why);
            reason[b][a] = Some(why);
        }
    };
    // Adjacent: parent-child, and through links without geometry.
    for (i, l) in links.iter().enumerate() {
        if let Some(p) = l.parent {
            set(&mut reason, i, p, "Adjacent");
            let mut up = p;
            while !has_geometry[up] {
                match links[up].parent {
                    Some(pp) => {
                        set(&mut reason, i, pp, "Adjacent");
                        up = pp;
                    }
                    None => break,
                }
            }
        }
    }
    // Siblings joined through a link without geometry.
    for (i, a) in links.iter().enumerate() {
        for (j, b) in links.iter().enumerate().skip(i + 1) {
            if let (Some(pa), Some(pb)) = (a.parent, b.parent) {
                if pa == pb && !has_geometry[pa] {
                    set(&mut reason, i, j, "Adjacent");
                }
            }
        }
    }
    // Pairs already disabled (adjacent) need no samples.
    let pairs: Vec<(usize, usize)> = (0..robot.capsules.len())
        .flat_map(|i| (i + 1..robot.capsules.len()).map(move |j| (i, j)))
        .filter(|&(i, j)| {
            matches!((cap_link[i], cap_link[j]), (Some(a), Some(b)) if a != b && reason[a][b].is_none())
        })
        .collect();
    // Where both links have real solids, a contact is their solids'
    // (parry's intersection test); the capsules, which contain them, only
    // rule contacts out. Elsewhere the capsules are the geometry.
    let solids_of = |l: usize| robot.solids.iter().filter(move |s| s.link_index == l);
    let has_solids: Vec<bool> = (0..n).map(|l| solids_of(l).next().is_some()).collect();
    let solids_touch = |poses: &[crate::math::Pose], a: usize, b: usize| {
        solids_of(a).any(|sa| {
            let pa = poses[sa.frame] * sa.pose_frame_link;
            solids_of(b).any(|sb| {
                let pb = poses[sb.frame] * sb.pose_frame_link;
                sa.solid.intersects_solid(&pa, &sb.solid, &pb)
            })
        })
    };
    // A pair seen both in contact and apart is neither Never nor Always:
    // it needs no more samples (`decided`).
    let contacts =
        |q: &[f64], poses: &mut Vec<crate::math::Pose>, hit: &mut Vec<bool>, decided: &[bool]| {
            robot.forward_kinematics_into(q, poses);
            hit.iter_mut().for_each(|h| *h = false);
            let seg = |c: usize| {
                let cap = &robot.capsules[c];
                let p = &poses[cap.frame];
                (
                    p.rotation * cap.a_frame + p.translation.vector,
                    p.rotation * cap.b_frame + p.translation.vector,
                )
            };
            for &(i, j) in &pairs {
                let (la, lb) = (cap_link[i].unwrap_or(0), cap_link[j].unwrap_or(0));
                if hit[la * n + lb] || decided[la * n + lb] {
                    continue;
                }
                let ((a1, b1), (a2, b2)) = (seg(i), seg(j));
                let (_, _, p1, p2) = closest_points_segment_segment(&a1, &b1, &a2, &b2);
                if (p1 - p2).norm() < robot.capsules[i].radius + robot.capsules[j].radius
                    && (!(has_solids[la] && has_solids[lb]) || solids_touch(poses, la, lb))
                {
                    hit[la * n + lb] = true;
                    hit[lb * n + la] = true;
                }
            }
        };
    let mut poses = Vec::new();
    let mut hit = vec![false; n * n];
    let mut count = vec![0usize; n * n];
    let mut decided = vec![false; n * n];
    let mut rng = Lcg::new(options.seed);
    let mut q = vec![0.0; robot.dof()];
    for k in 0..options.samples {
        if k % 256 == 0 && cancel.is_some_and(|c| c.load(std::sync::atomic::Ordering::Relaxed)) {
            return None;
        }
        for (v, j) in q.iter_mut().zip(&robot.joints) {
            let (lo, hi) = if j.lower.is_finite() && j.upper.is_finite() {
                (j.lower, j.upper)
            } else {
                (-std::f64::consts::PI, std::f64::consts::PI)
            };
            *v = rng.uniform(lo, hi);
        }
        contacts(&q, &mut poses, &mut hit, &decided);
        for ((c, h), d) in count.iter_mut().zip(&hit).zip(decided.iter_mut()) {
            *c += usize::from(*h);
            *d |= *c > 0 && *c <= k;
        }
    }
    let mut out = Vec::new();
    for a in 0..n {
        for b in a + 1..n {
            if !(has_geometry[a] && has_geometry[b]) {
                continue;
            }
            let why = reason[a][b].or(if count[a * n + b] == 0 {
                Some("Never")
            } else if count[a * n + b] == options.samples {
                Some("Always")
            } else {
                None
            });
            if let Some(why) = why {
                let (l1, l2) = (&links[a].name, &links[b].name);
                out.push(DisabledPair {
                    link1: l1.min(l2).clone(),
                    link2: l1.max(l2).clone(),
                    reason: why.to_string(),
                });
            }
        }
    }
    out.sort();
    Some(out)
}

/// A link pair left out of the self-collision checks.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, serde::Serialize, utoipa::ToSchema)]
pub struct DisabledPair {
    /// One link.
    pub link1: String,
    /// The other link.
    pub link2: String,
    /// Why (`Adjacent`, `Never`, `Always`, `Default`, as MoveIt writes).
    pub reason: String,
}

/// A named configuration of a group (`group_state`).
#[derive(Clone, Debug, PartialEq)]
pub struct GroupState {
    /// State name (`ready`).
    pub name: String,
    /// Group it belongs to.
    pub group: String,
    /// (joint name, value [rad or m]).
    pub joints: Vec<(String, f64)>,
}

/// What nullpath reads from an SRDF.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Srdf {
    /// `disable_collisions` entries.
    pub disabled: Vec<DisabledPair>,
    /// `group_state` entries.
    pub states: Vec<GroupState>,
    /// Group chains: (group, base_link, tip_link).
    pub chains: Vec<(String, String, String)>,
}

fn attr(attributes: &[xml::attribute::OwnedAttribute], name: &str) -> Option<String> {
    attributes
        .iter()
        .find(|a| a.name.prefix.is_none() && a.name.local_name == name)
        .map(|a| a.value.clone())
}

/// Parse an SRDF document.
pub fn parse_srdf(text: &str) -> Result<Srdf, RobotError> {
    let err = |message: String| RobotError::Srdf { message };
    // Checked first: the XML reader's work per element grows with depth.
    crate::depth::check_xml(text, crate::depth::MAX_XML_DEPTH).map_err(|e| err(e.to_string()))?;
    let mut out = Srdf::default();
    let mut group: Option<String> = None;
    let mut state: Option<GroupState> = None;
    for event in EventReader::new(text.as_bytes()) {
        let event = event.map_err(|e| err(e.to_string()))?;
        match event {
            XmlEvent::StartElement {
                name, attributes, ..
            } if name.prefix.is_none() => {
                let need = |key: &str| {
                    attr(&attributes, key).ok_or_else(|| {
                        err(format!("<{}> needs a '{key}' attribute", name.local_name))
                    })
                };
                match name.local_name.as_str() {
                    "disable_collisions" => out.disabled.push(DisabledPair {
                        link1: need("link1")?,
                        link2: need("link2")?,
                        reason: attr(&attributes, "reason").unwrap_or_default(),
                    }),
                    "group" => group = attr(&attributes, "name"),
                    "chain" => {
                        if let Some(g) = &group {
                            out.chains
                                .push((g.clone(), need("base_link")?, need("tip_link")?));
                        }
                    }
                    "group_state" => {
                        state = Some(GroupState {
                            name: need("name")?,
                            group: need("group")?,
                            joints: Vec::new(),
                        })
                    }
                    "joint" => {
                        if let Some(s) = &mut state {
                            let value = need("value")?;
                            let v: f64 = value
                                .split_whitespace()
                                .next()
                                .unwrap_or("")
                                .parse()
                                .map_err(|_| {
                                    err(format!(
                                        "group_state '{}': bad joint value '{value}'",
                                        s.name
                                    ))
                                })?;
                            s.joints.push((need("name")?, v));
                        }
                    }
                    _ => {}
                }
            }
            XmlEvent::EndElement { name } if name.prefix.is_none() => {
                match name.local_name.as_str() {
                    "group_state" => out.states.extend(state.take()),
                    "group" => group = None,
                    _ => {}
                }
            }
            _ => {}
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn panda_srdf_reads_pairs_states_and_chain() {
        let s = parse_srdf(include_str!("../../assets/robots/panda/panda.srdf")).unwrap();
        assert_eq!(s.disabled.len(), 34);
        let ready = s.states.iter().find(|s| s.name == "ready").unwrap();
        assert_eq!(ready.group, "panda_arm");
        assert_eq!(ready.joints.len(), 7);
        assert_eq!(ready.joints[3], ("panda_joint4".to_string(), -2.356));
        assert_eq!(
            s.chains,
            vec![(
                "panda_arm".to_string(),
                "panda_link0".to_string(),
                "panda_link8".to_string()
            )]
        );
        assert!(matches!(
            parse_srdf("<robot><disable_collisions link1='a'/></robot>"),
            Err(RobotError::Srdf { .. })
        ));
    }
}
