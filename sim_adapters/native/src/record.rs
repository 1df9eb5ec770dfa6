//! The record `dsn_publish_sensors` reads: one step's fields, then its
//! frames' pixel buffers as addresses in the caller's memory, laid out as
//! `native.py`'s `_SENSORS` and `_FRAME` pack them (little-endian, packed;
//! `dsn_layout` hands Python these sizes to check against its own).
//!
//! The step: episode u64, step u64, sim_time_s f64, wall_time_ns u64,
//! speed_mps f32, the command's tag u8, the target x, y f32, whether there is
//! a position fix u8, then latitude, longitude, altitude f64. Per frame: the
//! camera's index among the vehicle's cameras u32, the pixels' address u64
//! and their length u64.

use detrive_protocol::{Gnss, NavCommand};

/// Bytes of the step's fields.
pub const HEAD: usize = 8 + 8 + 8 + 8 + 4 + 1 + 4 + 4 + 1 + 3 * 8;
/// Bytes of one frame's entry.
pub const FRAME: usize = 4 + 8 + 8;

/// One step's sensors as fields (`NativeSimulator.publish_step`'s fast
/// path), from which [`crate::runtime::Runtime::publish_sensors`] makes and
/// encodes the messages, each camera's frame with its `SensorSpec`'s
/// format, intrinsics and pose. `F` is a frame's
/// pixels: their address and length as the record names them, and a slice
/// once the C function has borrowed them.
#[derive(Debug, Clone, PartialEq)]
pub struct Sensors<F> {
    /// Episode number.
    pub episode: u64,
    /// Control step within the episode.
    pub step: u64,
    /// Simulation time, seconds.
    pub sim_time_s: f64,
    /// Wall-clock time the step was made, nanoseconds since the Unix epoch.
    pub wall_time_ns: u64,
    /// The speed message's speed.
    pub speed_mps: f32,
    /// The route message's command.
    pub command: NavCommand,
    /// The route message's target point.
    pub target_in_ego_m: [f32; 2],
    /// The route message's position fix.
    pub gnss: Option<Gnss>,
    /// Each frame: the camera's index among the vehicle's cameras, and its pixels.
    pub frames: Vec<(usize, F)>,
}

impl<F> Sensors<F> {
    /// The same sensors with each frame's pixels mapped by `f`.
    pub fn try_map_frames<G, E>(self, f: impl Fn(F) -> Result<G, E>) -> Result<Sensors<G>, E> {
        let frames = self.frames.into_iter();
        let frames = frames.map(|(camera, px)| f(px).map(|px| (camera, px)));
        Ok(Sensors {
            episode: self.episode,
            step: self.step,
            sim_time_s: self.sim_time_s,
            wall_time_ns: self.wall_time_ns,
            speed_mps: self.speed_mps,
            command: self.command,
            target_in_ego_m: self.target_in_ego_m,
            gnss: self.gnss,
            frames: frames.collect::<Result<_, E>>()?,
        })
    }
}

/// A frame's pixels as the record names them: address and length.
pub type FrameRef = (usize, usize);

/// Reads a record; what it does not say (a length that is not the head
/// plus whole frames, an unknown command) is an error. The addresses are
/// not touched here.
pub fn parse(bytes: &[u8]) -> Result<Sensors<FrameRef>, String> {
    if bytes.len() < HEAD || !(bytes.len() - HEAD).is_multiple_of(FRAME) {
        return Err(format!("a sensors record of {} bytes", bytes.len()));
    }
    let mut r = Reader(bytes);
    let (episode, step, sim_time_s, wall_time_ns) = (r.u64(), r.u64(), r.f64(), r.u64());
    let speed_mps = r.f32();
    let tag = r.u8();
    let command = *NavCommand::ALL
        .get(usize::from(tag))
        .ok_or_else(|| format!("navigation command {tag} is not one of the six"))?;
    let target_in_ego_m = [r.f32(), r.f32()];
    let has_fix = r.u8() != 0;
    let (latitude_deg, longitude_deg, altitude_m) = (r.f64(), r.f64(), r.f64());
    let gnss = has_fix.then_some(Gnss {
        latitude_deg,
        longitude_deg,
        altitude_m,
    });
    let mut frames = Vec::with_capacity(r.0.len() / FRAME);
    while !r.0.is_empty() {
        let camera = r.u32() as usize;
        let (address, len) = (r.u64(), r.u64());
        let address = usize::try_from(address).map_err(|e| format!("address {address}: {e}"))?;
        let len = usize::try_from(len).map_err(|e| format!("length {len}: {e}"))?;
        frames.push((camera, (address, len)));
    }
    Ok(Sensors {
        episode,
        step,
        sim_time_s,
        wall_time_ns,
        speed_mps,
        command,
        target_in_ego_m,
        gnss,
        frames,
    })
}

/// A little-endian reader; [`parse`] checks the length before it reads.
struct Reader<'a>(&'a [u8]);

impl Reader<'_> {
    fn take<const N: usize>(&mut self) -> [u8; N] {
        let (head, rest) = self.0.split_at(N);
        self.0 = rest;
        head.try_into().unwrap_or([0; N])
    }
    fn u8(&mut self) -> u8 {
        self.take::<1>()[0]
    }
    fn u32(&mut self) -> u32 {
        u32::from_le_bytes(self.take())
    }
    fn u64(&mut self) -> u64 {
        u64::from_le_bytes(self.take())
    }
    fn f32(&mut self) -> f32 {
        f32::from_le_bytes(self.take())
    }
    fn f64(&mut self) -> f64 {
        f64::from_le_bytes(self.take())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A record as `struct.pack("<QQdQfBffBddd")` and `"<IQQ"` make it.
    fn record(command: u8, fix: bool, frames: &[(u32, u64, u64)]) -> Vec<u8> {
        let mut b = Vec::new();
        b.extend(7u64.to_le_bytes());
        b.extend(42u64.to_le_bytes());
        b.extend(2.1f64.to_le_bytes());
        b.extend(99u64.to_le_bytes());
        b.extend(3.5f32.to_le_bytes());
        b.push(command);
        b.extend(10.0f32.to_le_bytes());
        b.extend((-0.5f32).to_le_bytes());
        b.push(u8::from(fix));
        for v in [48.1f64, 11.5, 520.0] {
            b.extend(v.to_le_bytes());
        }
        for &(camera, address, len) in frames {
            b.extend(camera.to_le_bytes());
            b.extend(address.to_le_bytes());
            b.extend(len.to_le_bytes());
        }
        b
    }

    #[test]
    fn a_record_reads_as_python_packs_it() {
        let s = parse(&record(5, true, &[(0, 4096, 196_608), (1, 8192, 12)])).unwrap();
        assert_eq!(
            (s.episode, s.step, s.sim_time_s, s.wall_time_ns),
            (7, 42, 2.1, 99)
        );
        assert_eq!(s.speed_mps, 3.5);
        assert_eq!(s.command, NavCommand::GoStraight);
        assert_eq!(s.target_in_ego_m, [10.0, -0.5]);
        let fix = s.gnss.unwrap();
        assert_eq!(
            (fix.latitude_deg, fix.longitude_deg, fix.altitude_m),
            (48.1, 11.5, 520.0)
        );
        assert_eq!(s.frames, [(0, (4096, 196_608)), (1, (8192, 12))]);
        let without = parse(&record(0, false, &[])).unwrap();
        assert_eq!(
            (without.command, without.gnss),
            (NavCommand::FollowLane, None)
        );
        assert!(without.frames.is_empty());
    }

    #[test]
    fn a_record_of_the_wrong_shape_is_refused() {
        let whole = record(0, false, &[(0, 1, 1)]);
        for cut in [0, HEAD - 1, whole.len() - 1] {
            let err = parse(&whole[..cut]).unwrap_err();
            assert!(err.contains(&format!("{cut} bytes")), "{err}");
        }
        let err = parse(&record(6, false, &[])).unwrap_err();
        assert!(err.contains("command 6"), "{err}");
    }
}
