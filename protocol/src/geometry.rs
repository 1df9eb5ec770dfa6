//! Geometric wire types. Frames follow the names: `ego_from_camera` maps a
//! point in camera coordinates to ego coordinates.
//!
//! Conventions (see PROTOCOL.md): the **ego frame** is right-handed with x
//! forward, y left, z up, origin at the vehicle's reference point on the
//! ground; the **camera frame** is OpenCV's: x right, y down, z along the
//! optical axis; the **world frame** is the simulator's, z up. Lengths are
//! metres, angles radians.

use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion};
use serde::{Deserialize, Serialize};

use crate::validate::{Violation, all_finite, finite};

/// A rigid transform: rotation as a unit quaternion (x, y, z, w), then translation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Pose3 {
    /// Translation in metres.
    pub translation_m: [f64; 3],
    /// Rotation as a unit quaternion in (x, y, z, w) order.
    pub rotation_xyzw: [f64; 4],
}

impl Pose3 {
    /// The identity transform.
    pub const IDENTITY: Self = Self {
        translation_m: [0.0; 3],
        rotation_xyzw: [0.0, 0.0, 0.0, 1.0],
    };

    /// The transform as a nalgebra isometry (the quaternion is normalised).
    pub fn to_isometry(&self) -> Isometry3<f64> {
        let [x, y, z, w] = self.rotation_xyzw;
        let [tx, ty, tz] = self.translation_m;
        Isometry3::from_parts(
            Translation3::new(tx, ty, tz),
            UnitQuaternion::from_quaternion(Quaternion::new(w, x, y, z)),
        )
    }

    /// The wire form of a nalgebra isometry.
    pub fn from_isometry(iso: &Isometry3<f64>) -> Self {
        let q = iso.rotation.quaternion();
        let t = iso.translation.vector;
        Self {
            translation_m: [t.x, t.y, t.z],
            rotation_xyzw: [q.i, q.j, q.k, q.w],
        }
    }

    pub(crate) fn validate(&self, field: &'static str) -> Result<(), Violation> {
        self.translation_m
            .iter()
            .chain(&self.rotation_xyzw)
            .try_for_each(|&v| finite(field, v))?;
        let norm_sq: f64 = self.rotation_xyzw.iter().map(|v| v * v).sum();
        if (norm_sq - 1.0).abs() > 1e-3 {
            return Err(Violation::OutOfRange {
                field,
                value: norm_sq.sqrt(),
                min: 1.0,
                max: 1.0,
            });
        }
        Ok(())
    }
}

/// An oriented 3D box on the ground plane, in the ego frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Box3 {
    /// Centre of the box in metres.
    pub center_m: [f32; 3],
    /// Length (along the box's x), width (y) and height (z) in metres.
    pub size_m: [f32; 3],
    /// Rotation about z in radians, from the ego x axis to the box's x axis.
    pub yaw_rad: f32,
}

impl Box3 {
    pub(crate) fn validate(&self, field: &'static str) -> Result<(), Violation> {
        all_finite(field, &self.center_m)?;
        all_finite(field, &self.size_m)?;
        finite(field, f64::from(self.yaw_rad))
    }
}

/// An axis-aligned box in image pixels (x right, y down), `min_px <= max_px`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Box2 {
    /// Top-left corner (x, y) in pixels.
    pub min_px: [f32; 2],
    /// Bottom-right corner (x, y) in pixels.
    pub max_px: [f32; 2],
}

impl Box2 {
    pub(crate) fn validate(&self, field: &'static str) -> Result<(), Violation> {
        all_finite(field, &self.min_px)?;
        all_finite(field, &self.max_px)?;
        if self.min_px[0] > self.max_px[0] || self.min_px[1] > self.max_px[1] {
            return Err(Violation::InvertedBox {
                field,
                min: self.min_px,
                max: self.max_px,
            });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn isometry_round_trip() {
        let iso = Isometry3::new(
            nalgebra::Vector3::new(1.5, -0.25, 1.75),
            nalgebra::Vector3::new(0.1, -0.2, 0.3),
        );
        let back = Pose3::from_isometry(&iso).to_isometry();
        assert!((back.to_homogeneous() - iso.to_homogeneous()).norm() < 1e-12);
    }

    #[test]
    fn rejects_a_non_unit_rotation() {
        let pose = Pose3 {
            rotation_xyzw: [0.0, 0.0, 0.0, 2.0],
            ..Pose3::IDENTITY
        };
        assert!(pose.validate("pose").is_err());
        assert!(Pose3::IDENTITY.validate("pose").is_ok());
    }
}
