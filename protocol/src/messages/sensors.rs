//! What an agent may see: camera frames, speed and the route command.

use serde::{Deserialize, Serialize};

use super::Header;
use crate::geometry::Pose3;
use crate::ids::SensorId;
use crate::pixels::{Pixels, SharedBuffer};
use crate::validate::{Validate, Violation, all_finite, finite};

/// Pixel encoding of a raw image. Bytes within a pixel are in the order the
/// name gives.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Encoding {
    /// 8-bit red, green, blue.
    Rgb8,
    /// 8-bit blue, green, red.
    Bgr8,
    /// 8-bit red, green, blue, alpha.
    Rgba8,
    /// 8-bit grey.
    Mono8,
}

impl Encoding {
    /// Bytes per pixel.
    pub fn bytes_per_pixel(self) -> u32 {
        match self {
            Self::Rgb8 | Self::Bgr8 => 3,
            Self::Rgba8 => 4,
            Self::Mono8 => 1,
        }
    }
}

/// The layout of a raw image buffer: rows top to bottom, `stride_bytes`
/// apart, each `width * bytes_per_pixel` bytes of pixels left to right.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct ImageFormat {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Bytes from the start of one row to the start of the next.
    pub stride_bytes: u32,
    /// Pixel encoding.
    pub encoding: Encoding,
}

impl ImageFormat {
    /// A tightly packed format (stride = width x bytes per pixel).
    pub fn packed(width: u32, height: u32, encoding: Encoding) -> Self {
        Self {
            width,
            height,
            stride_bytes: width * encoding.bytes_per_pixel(),
            encoding,
        }
    }

    /// The buffer length this format requires, in bytes.
    pub fn buffer_len(&self) -> u64 {
        u64::from(self.stride_bytes) * u64::from(self.height)
    }

    /// Checks that a row of pixels fits in the stride.
    pub fn check_stride(&self) -> Result<(), Violation> {
        let bytes_per_pixel = self.encoding.bytes_per_pixel();
        if u64::from(self.stride_bytes) < u64::from(self.width) * u64::from(bytes_per_pixel) {
            return Err(Violation::StrideTooSmall {
                width: self.width,
                bytes_per_pixel,
                stride_bytes: self.stride_bytes,
            });
        }
        Ok(())
    }

    /// Checks the stride and that `len` bytes hold exactly the image.
    pub fn check_buffer(&self, field: &'static str, len: usize) -> Result<(), Violation> {
        self.check_stride()?;
        let expected = self.buffer_len();
        if len as u64 != expected {
            return Err(Violation::BufferSize {
                field,
                width: self.width,
                height: self.height,
                stride_bytes: self.stride_bytes,
                expected,
                got: len as u64,
            });
        }
        Ok(())
    }
}

/// Pinhole intrinsics in pixels (principal point measured from the top-left
/// corner of the top-left pixel).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Intrinsics {
    /// Focal length along x, in pixels.
    pub fx: f32,
    /// Focal length along y, in pixels.
    pub fy: f32,
    /// Principal point x, in pixels.
    pub cx: f32,
    /// Principal point y, in pixels.
    pub cy: f32,
}

impl Intrinsics {
    /// Intrinsics of a centred pinhole camera with horizontal field of view `hfov_rad`.
    pub fn from_hfov(width: u32, height: u32, hfov_rad: f32) -> Self {
        let f = width as f32 / (2.0 * (hfov_rad / 2.0).tan());
        Self {
            fx: f,
            fy: f,
            cx: width as f32 / 2.0,
            cy: height as f32 / 2.0,
        }
    }

    pub(crate) fn validate(&self, field: &'static str) -> Result<(), Violation> {
        all_finite(field, &[self.fx, self.fy, self.cx, self.cy])?;
        for f in [self.fx, self.fy] {
            if f <= 0.0 {
                return Err(Violation::OutOfRange {
                    field,
                    value: f64::from(f),
                    min: f64::MIN_POSITIVE,
                    max: f64::MAX,
                });
            }
        }
        Ok(())
    }
}

/// One camera image. Decoding borrows `data` from the payload (no copy);
/// [`CameraFrame::into_owned`] copies it out, [`CameraFrame::into_shared`]
/// keeps the payload's buffer instead.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CameraFrame<'a> {
    /// Which vehicle, episode and step the frame belongs to.
    pub header: Header,
    /// The camera's name on the vehicle (the last chunk of its key).
    pub sensor: SensorId,
    /// Buffer layout.
    pub format: ImageFormat,
    /// Pinhole intrinsics.
    pub intrinsics: Intrinsics,
    /// Mount pose of the camera on the vehicle.
    pub ego_from_camera: Pose3,
    /// The pixels, `format.stride_bytes * format.height` bytes, as one byte string.
    #[serde(borrow)]
    pub data: Pixels<'a>,
}

impl<'a> CameraFrame<'a> {
    /// A frame that owns its pixels (a copy, if they were borrowed).
    pub fn into_owned(self) -> CameraFrame<'static> {
        self.map_data(Pixels::into_owned)
    }

    /// A frame that holds its pixels without copying them, when they were
    /// decoded from `buffer` ([`Pixels::into_shared`]).
    pub fn into_shared(self, buffer: &SharedBuffer) -> CameraFrame<'static> {
        self.map_data(|data| data.into_shared(buffer))
    }

    fn map_data<'b>(self, f: impl FnOnce(Pixels<'a>) -> Pixels<'b>) -> CameraFrame<'b> {
        // Only `data` holds the lifetime: the other fields move as they are.
        CameraFrame {
            data: f(self.data),
            ..self
        }
    }
}

impl Validate for CameraFrame<'_> {
    fn validate(&self) -> Result<(), Violation> {
        self.header.validate()?;
        self.intrinsics.validate("intrinsics")?;
        self.ego_from_camera.validate("ego_from_camera")?;
        self.format.check_buffer("data", self.data.len())
    }
}

/// The ego vehicle's forward speed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Speed {
    /// Which vehicle, episode and step.
    pub header: Header,
    /// Signed speed along the ego x axis in m/s (negative when reversing).
    pub speed_mps: f32,
}

impl Validate for Speed {
    fn validate(&self) -> Result<(), Violation> {
        self.header.validate()?;
        finite("speed_mps", f64::from(self.speed_mps))
    }
}

/// The six high-level navigation commands of the paper (CARLA's road
/// options without VOID). The wire tag is the declaration index, which is
/// also the index in the agent's one-hot encoding.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum NavCommand {
    /// Keep following the current lane.
    FollowLane,
    /// Change to the lane on the left.
    ChangeLaneLeft,
    /// Change to the lane on the right.
    ChangeLaneRight,
    /// Turn left at the next junction.
    TurnLeft,
    /// Turn right at the next junction.
    TurnRight,
    /// Go straight through the next junction.
    GoStraight,
}

impl NavCommand {
    /// Every command, in wire-tag (one-hot) order.
    pub const ALL: [Self; 6] = [
        Self::FollowLane,
        Self::ChangeLaneLeft,
        Self::ChangeLaneRight,
        Self::TurnLeft,
        Self::TurnRight,
        Self::GoStraight,
    ];

    /// The index of this command in a one-hot vector.
    pub fn index(self) -> usize {
        self as usize
    }
}

/// A satellite position fix.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Gnss {
    /// Latitude in degrees (WGS 84).
    pub latitude_deg: f64,
    /// Longitude in degrees (WGS 84).
    pub longitude_deg: f64,
    /// Altitude in metres above the ellipsoid.
    pub altitude_m: f64,
}

/// The route input of the agent: the command and where to go.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Route {
    /// Which vehicle, episode and step.
    pub header: Header,
    /// The navigation command at this point of the route.
    pub command: NavCommand,
    /// The next target point of the route, (x forward, y left) in the ego frame, metres.
    pub target_in_ego_m: [f32; 2],
    /// Position fix, where the simulator provides one.
    pub gnss: Option<Gnss>,
}

impl Validate for Route {
    fn validate(&self) -> Result<(), Violation> {
        self.header.validate()?;
        all_finite("target_in_ego_m", &self.target_in_ego_m)?;
        if let Some(gnss) = &self.gnss {
            crate::validate::in_range("gnss.latitude_deg", gnss.latitude_deg, -90.0, 90.0)?;
            crate::validate::in_range("gnss.longitude_deg", gnss.longitude_deg, -180.0, 180.0)?;
            finite("gnss.altitude_m", gnss.altitude_m)?;
        }
        Ok(())
    }
}
