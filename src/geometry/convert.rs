//! The one place where nalgebra (robot math) meets glam (parry / rapier).

use parry3d_f64::math::{Pose as GPose, Rot3 as GRot, Vector as GVec};

use crate::math::{Rot3, Vec3};

/// nalgebra vector to glam.
#[inline]
pub(crate) fn to_glam(v: &Vec3) -> GVec {
    GVec::new(v.x, v.y, v.z)
}

/// glam vector to nalgebra.
#[inline]
pub(crate) fn from_glam(v: GVec) -> Vec3 {
    Vec3::new(v.x, v.y, v.z)
}

/// A pose (rotation matrix + translation) to a glam pose.
pub(crate) fn pose_to_glam(rotation: &Rot3, translation: &Vec3) -> GPose {
    let m = rotation.matrix();
    let mat = parry3d_f64::math::Mat3::from_cols(
        GVec::new(m[(0, 0)], m[(1, 0)], m[(2, 0)]),
        GVec::new(m[(0, 1)], m[(1, 1)], m[(2, 1)]),
        GVec::new(m[(0, 2)], m[(1, 2)], m[(2, 2)]),
    );
    GPose::from_parts(to_glam(translation), GRot::from_mat3(&mat).normalize())
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn pose_conversion_maps_points_identically() {
        let r = crate::math::rot_from_rpy(0.3, -1.1, 2.0);
        let t = Vec3::new(0.1, -0.2, 0.3);
        let g = pose_to_glam(&r, &t);
        let p = Vec3::new(0.7, 0.5, -0.4);
        let want = r * p + t;
        let got = from_glam(g * to_glam(&p));
        assert_relative_eq!(got, want, epsilon = 1e-14);
    }
}
