//! Front-camera videos of a driving model: each vehicle's frames with what
//! the model made of them drawn in (the predicted waypoints, the target
//! point, the detected boxes, the controls), one animated GIF per vehicle
//! and episode.
//!
//! The policy thread only draws the overlay and hands the frame over; the
//! GIF encoder runs on a thread of its own behind a bounded queue, and a
//! full queue drops the frame (counted) rather than delay a step. Dropping
//! the [`VideoWriter`] finishes every file.

use std::collections::HashMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::sync::mpsc::{Receiver, SyncSender, TrySendError, sync_channel};
use std::thread::JoinHandle;

use detrive_protocol::{CameraFrame, Controls, Encoding, VehicleId};
use nalgebra::Point3;

use crate::model::loss::Detected;

/// What to record.
#[derive(Debug, Clone)]
pub struct VideoOptions {
    /// Directory of the GIFs (`<vehicle>-episode<k>.gif`).
    pub dir: PathBuf,
    /// Record every N-th step (20 Hz control: 4 gives 5 frames a second).
    pub every: u64,
    /// At most this many frames per vehicle and episode.
    pub max_frames: usize,
}

/// The model's view of one frame, drawn over it.
#[derive(Debug, Clone, Copy)]
pub struct Overlay<'a> {
    /// Predicted waypoints, ego frame (x forward, y left), metres.
    pub waypoints_in_ego_m: &'a [[f32; 2]],
    /// The route's target point, ego frame.
    pub target_in_ego_m: [f32; 2],
    /// Detections (boxes relative to the image).
    pub boxes: &'a [Detected],
    /// The controls the policy answered with.
    pub controls: Controls,
}

/// An RGB image being drawn on.
struct Canvas {
    width: usize,
    height: usize,
    rgb: Vec<u8>,
}

impl Canvas {
    /// The frame as packed RGB (None for encodings without colour).
    fn from_frame(frame: &CameraFrame<'_>) -> Option<Self> {
        let (channels, order) = match frame.format.encoding {
            Encoding::Rgb8 => (3, [0, 1, 2]),
            Encoding::Bgr8 => (3, [2, 1, 0]),
            Encoding::Rgba8 => (4, [0, 1, 2]),
            _ => return None,
        };
        let (width, height) = (frame.format.width as usize, frame.format.height as usize);
        let stride = frame.format.stride_bytes as usize;
        let mut rgb = Vec::with_capacity(width * height * 3);
        for row in frame.data.chunks(stride).take(height) {
            for px in row[..width * channels].chunks_exact(channels) {
                rgb.extend(order.map(|k| px[k]));
            }
        }
        Some(Self { width, height, rgb })
    }

    fn put(&mut self, x: i64, y: i64, colour: [u8; 3]) {
        if x >= 0 && y >= 0 && (x as usize) < self.width && (y as usize) < self.height {
            let at = (y as usize * self.width + x as usize) * 3;
            self.rgb[at..at + 3].copy_from_slice(&colour);
        }
    }

    fn disk(&mut self, x: f64, y: f64, radius: f64, colour: [u8; 3]) {
        let r = radius.ceil() as i64;
        let (cx, cy) = (x.round() as i64, y.round() as i64);
        for dy in -r..=r {
            for dx in -r..=r {
                if ((dx * dx + dy * dy) as f64) <= radius * radius {
                    self.put(cx + dx, cy + dy, colour);
                }
            }
        }
    }

    fn line(&mut self, (x0, y0): (f64, f64), (x1, y1): (f64, f64), colour: [u8; 3]) {
        let n = (x1 - x0)
            .abs()
            .max((y1 - y0).abs())
            .ceil()
            .clamp(1.0, 4096.0) as usize;
        for k in 0..=n {
            let t = k as f64 / n as f64;
            self.put(
                (x0 + (x1 - x0) * t).round() as i64,
                (y0 + (y1 - y0) * t).round() as i64,
                colour,
            );
        }
    }

    fn rectangle(&mut self, (x0, y0): (f64, f64), (x1, y1): (f64, f64), colour: [u8; 3]) {
        self.line((x0, y0), (x1, y0), colour);
        self.line((x1, y0), (x1, y1), colour);
        self.line((x1, y1), (x0, y1), colour);
        self.line((x0, y1), (x0, y0), colour);
    }

    fn fill(&mut self, (x0, y0): (i64, i64), (x1, y1): (i64, i64), colour: [u8; 3]) {
        for y in y0..y1 {
            for x in x0..x1 {
                self.put(x, y, colour);
            }
        }
    }
}

/// Colours of the detection classes (`ObjectClass` order).
const CLASS_COLOURS: [[u8; 3]; 6] = [
    [0, 200, 255],   // vehicle
    [255, 0, 255],   // pedestrian
    [255, 128, 0],   // cyclist
    [255, 230, 0],   // traffic light
    [255, 60, 60],   // stop sign
    [200, 200, 200], // static
];
const WAYPOINT: [u8; 3] = [255, 40, 40];
const TARGET: [u8; 3] = [40, 90, 255];

/// Pixel of a point on the ground (ego frame) in the frame's camera; None
/// behind it.
fn ground_pixel(frame: &CameraFrame<'_>, [forward, left]: [f32; 2]) -> Option<(f64, f64)> {
    let camera_from_ego = frame.ego_from_camera.to_isometry().inverse();
    let p = camera_from_ego * Point3::new(f64::from(forward), f64::from(left), 0.0);
    (p.z > 0.5).then(|| {
        let k = &frame.intrinsics;
        (
            f64::from(k.fx) * p.x / p.z + f64::from(k.cx),
            f64::from(k.fy) * p.y / p.z + f64::from(k.cy),
        )
    })
}

/// The frame with the overlay drawn in, as packed RGB (None for a frame
/// without colour).
pub fn draw(frame: &CameraFrame<'_>, overlay: &Overlay<'_>) -> Option<(u16, u16, Vec<u8>)> {
    let mut canvas = Canvas::from_frame(frame)?;
    let (w, h) = (canvas.width as f64, canvas.height as f64);
    for d in overlay.boxes {
        let [cx, cy, bw, bh] = d.bbox;
        let colour = CLASS_COLOURS[(d.class as usize).min(CLASS_COLOURS.len() - 1)];
        canvas.rectangle(
            ((cx - bw / 2.0) * w, (cy - bh / 2.0) * h),
            ((cx + bw / 2.0) * w, (cy + bh / 2.0) * h),
            colour,
        );
    }
    let points: Vec<(f64, f64)> = std::iter::once([0.0, 0.0])
        .chain(overlay.waypoints_in_ego_m.iter().copied())
        .filter_map(|p| ground_pixel(frame, p))
        .collect();
    for pair in points.windows(2) {
        canvas.line(pair[0], pair[1], WAYPOINT);
    }
    for &(x, y) in points.iter().skip(1) {
        canvas.disk(x, y, 2.5, WAYPOINT);
    }
    if let Some((x, y)) = ground_pixel(frame, overlay.target_in_ego_m) {
        canvas.disk(x, y, 3.5, TARGET);
    }
    // The controls along the bottom: throttle grows green from the left,
    // brake red from the right, steer a white tick around the centre.
    let (wi, hi) = (canvas.width as i64, canvas.height as i64);
    let bar = (hi / 32).max(4);
    canvas.fill((0, hi - bar), (wi, hi), [20, 20, 20]);
    let half = wi as f64 / 2.0;
    let throttle = (f64::from(overlay.controls.throttle.clamp(0.0, 1.0)) * half) as i64;
    let brake = (f64::from(overlay.controls.brake.clamp(0.0, 1.0)) * half) as i64;
    canvas.fill((0, hi - bar), (throttle, hi), [40, 200, 40]);
    canvas.fill((wi - brake, hi - bar), (wi, hi), [220, 40, 40]);
    let tick = (half * (1.0 + f64::from(overlay.controls.steer.clamp(-1.0, 1.0)))) as i64;
    canvas.fill((tick - 1, hi - 2 * bar), (tick + 2, hi), [255, 255, 255]);
    Some((canvas.width as u16, canvas.height as u16, canvas.rgb))
}

/// A frame on its way to the encoder.
struct Job {
    vehicle: VehicleId,
    episode: u64,
    width: u16,
    height: u16,
    rgb: Vec<u8>,
}

/// What the writer did, when it is finished.
#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct VideoReport {
    /// The GIFs written.
    pub files: Vec<PathBuf>,
    /// Frames encoded.
    pub frames: u64,
    /// Frames dropped because the encoder was behind.
    pub dropped: u64,
    /// Errors writing files (the first few).
    pub errors: Vec<String>,
}

/// Records overlay videos; see the module documentation.
pub struct VideoWriter {
    options: VideoOptions,
    queue: Option<SyncSender<Job>>,
    encoder: Option<JoinHandle<VideoReport>>,
    frames: HashMap<(VehicleId, u64), usize>,
    dropped: u64,
}

impl std::fmt::Debug for VideoWriter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("VideoWriter")
            .field("options", &self.options)
            .field("dropped", &self.dropped)
            .finish_non_exhaustive()
    }
}

impl VideoWriter {
    /// Creates the directory and starts the encoder thread.
    pub fn start(options: VideoOptions) -> std::io::Result<Self> {
        std::fs::create_dir_all(&options.dir)?;
        let (queue, jobs) = sync_channel(64);
        let dir = options.dir.clone();
        let delay = (options.every.max(1) * 5).min(u64::from(u16::MAX)) as u16; // 1/100 s at 20 Hz
        let encoder = std::thread::Builder::new()
            .name("detrive-video".into())
            .spawn(move || encode(&dir, delay, jobs))?;
        Ok(Self {
            options,
            queue: Some(queue),
            encoder: Some(encoder),
            frames: HashMap::new(),
            dropped: 0,
        })
    }

    /// Whether this step of this vehicle's episode goes into its video.
    pub fn wants(&self, vehicle: &VehicleId, episode: u64, step: u64) -> bool {
        step.is_multiple_of(self.options.every.max(1))
            && self
                .frames
                .get(&(vehicle.clone(), episode))
                .is_none_or(|&n| n < self.options.max_frames)
    }

    /// Draws the overlay on `frame` and queues it for the vehicle's video.
    pub fn push(&mut self, frame: &CameraFrame<'_>, overlay: &Overlay<'_>) {
        let Some((width, height, rgb)) = draw(frame, overlay) else {
            return;
        };
        let (vehicle, episode) = (frame.header.vehicle.clone(), frame.header.episode);
        let Some(queue) = &self.queue else { return };
        let job = Job {
            vehicle: vehicle.clone(),
            episode,
            width,
            height,
            rgb,
        };
        match queue.try_send(job) {
            Ok(()) => *self.frames.entry((vehicle, episode)).or_insert(0) += 1,
            Err(TrySendError::Full(_)) => self.dropped += 1,
            Err(TrySendError::Disconnected(_)) => {}
        }
    }

    /// Finishes every file and reports.
    pub fn finish(mut self) -> VideoReport {
        self.close()
    }

    fn close(&mut self) -> VideoReport {
        self.queue = None; // the encoder drains the queue and ends
        let mut report = self
            .encoder
            .take()
            .and_then(|t| t.join().ok())
            .unwrap_or_default();
        report.dropped += self.dropped;
        report
    }
}

impl Drop for VideoWriter {
    fn drop(&mut self) {
        if self.encoder.is_some() {
            let report = self.close();
            tracing::info!(
                files = report.files.len(),
                frames = report.frames,
                dropped = report.dropped,
                "videos written"
            );
        }
    }
}

type Gif = gif::Encoder<BufWriter<File>>;

fn open_gif(path: &Path, width: u16, height: u16) -> Result<Gif, String> {
    let file = File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut gif = gif::Encoder::new(BufWriter::new(file), width, height, &[])
        .map_err(|e| format!("{}: {e}", path.display()))?;
    gif.set_repeat(gif::Repeat::Infinite)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(gif)
}

/// The encoder thread: one open GIF per vehicle, replaced when its episode changes.
fn encode(dir: &Path, delay: u16, jobs: Receiver<Job>) -> VideoReport {
    let mut report = VideoReport::default();
    let mut open: HashMap<VehicleId, (u64, Gif)> = HashMap::new();
    let error = |report: &mut VideoReport, e: String| {
        if report.errors.len() < 5 {
            tracing::warn!("video: {e}");
            report.errors.push(e);
        }
    };
    for job in jobs {
        let stale = open
            .get(&job.vehicle)
            .is_some_and(|(episode, _)| *episode != job.episode);
        if stale {
            open.remove(&job.vehicle); // dropping the encoder writes the trailer
        }
        if !open.contains_key(&job.vehicle) {
            let path = dir.join(format!("{}-episode{}.gif", job.vehicle, job.episode));
            match open_gif(&path, job.width, job.height) {
                Ok(gif) => {
                    report.files.push(path);
                    open.insert(job.vehicle.clone(), (job.episode, gif));
                }
                Err(e) => {
                    error(&mut report, e);
                    continue;
                }
            }
        }
        let Some((_, gif)) = open.get_mut(&job.vehicle) else {
            continue;
        };
        let mut frame = gif::Frame::from_rgb_speed(job.width, job.height, &job.rgb, 20);
        frame.delay = delay;
        match gif.write_frame(&frame) {
            Ok(()) => report.frames += 1,
            Err(e) => error(&mut report, format!("{}: {e}", job.vehicle)),
        }
    }
    drop(open);
    report
}

#[cfg(test)]
mod tests {
    use super::*;
    use detrive_protocol::{Header, ImageFormat, Intrinsics, Pixels, Pose3};

    fn grey_frame(vehicle: &str, episode: u64, step: u64) -> CameraFrame<'static> {
        let (w, h) = (64u32, 48u32);
        // The camera 1.5 m up looking along the ego's x axis (OpenCV axes:
        // camera z = ego x, camera x = -ego y, camera y = -ego z).
        let r = nalgebra::Rotation3::from_matrix_unchecked(nalgebra::Matrix3::new(
            0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 0.0, -1.0, 0.0,
        ));
        let iso = nalgebra::Isometry3::from_parts(
            nalgebra::Translation3::new(0.0, 0.0, 1.5),
            nalgebra::UnitQuaternion::from_rotation_matrix(&r),
        );
        CameraFrame {
            header: Header {
                world: "w".parse().unwrap(),
                vehicle: vehicle.parse().unwrap(),
                episode,
                step,
                sim_time_s: 0.0,
                wall_time_ns: 0,
            },
            sensor: "front".parse().unwrap(),
            format: ImageFormat::packed(w, h, Encoding::Rgb8),
            intrinsics: Intrinsics::from_hfov(w, h, 1.2),
            ego_from_camera: Pose3::from_isometry(&iso),
            data: Pixels::from(vec![100; (w * h * 3) as usize]),
        }
    }

    #[test]
    fn waypoints_ahead_land_below_the_horizon_on_the_centre_line() {
        let frame = grey_frame("ego0", 0, 0);
        let (x, y) = ground_pixel(&frame, [10.0, 0.0]).unwrap();
        assert!((x - 32.0).abs() < 1e-6, "{x}");
        assert!(y > 24.0 && y < 48.0, "{y}");
        // Left in the ego frame is left in the image; behind is not drawn.
        assert!(ground_pixel(&frame, [10.0, 2.0]).unwrap().0 < 32.0);
        assert!(ground_pixel(&frame, [-5.0, 0.0]).is_none());
    }

    #[test]
    fn the_overlay_marks_waypoints_boxes_and_controls() {
        let frame = grey_frame("ego0", 0, 0);
        let boxes = [Detected {
            class: 0,
            score: 0.9,
            bbox: [0.5, 0.3, 0.25, 0.2],
        }];
        let overlay = Overlay {
            waypoints_in_ego_m: &[[5.0, 0.0], [10.0, 0.0]],
            target_in_ego_m: [30.0, 0.0],
            boxes: &boxes,
            controls: Controls {
                steer: 0.0,
                throttle: 1.0,
                brake: 0.0,
            },
        };
        let (w, h, rgb) = draw(&frame, &overlay).unwrap();
        assert_eq!((w, h, rgb.len()), (64, 48, 64 * 48 * 3));
        let px = |x: usize, y: usize| &rgb[(y * 64 + x) * 3..][..3];
        let (wx, wy) = ground_pixel(&frame, [10.0, 0.0]).unwrap();
        assert_eq!(px(wx.round() as usize, wy.round() as usize), WAYPOINT);
        // The box's top-left corner (0.375 x 64, 0.2 x 48) is in the vehicle colour.
        assert_eq!(px(24, 10), CLASS_COLOURS[0]);
        // Full throttle fills the bottom-left half green.
        assert_eq!(px(2, 47), [40, 200, 40]);
        assert_eq!(px(60, 47), [20, 20, 20]);
    }

    #[test]
    fn one_gif_per_vehicle_and_episode_with_its_frames() {
        let dir = std::env::temp_dir().join(format!("detrive-video-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let mut writer = VideoWriter::start(VideoOptions {
            dir: dir.clone(),
            every: 2,
            max_frames: 3,
        })
        .unwrap();
        let overlay = Overlay {
            waypoints_in_ego_m: &[],
            target_in_ego_m: [10.0, 0.0],
            boxes: &[],
            controls: Controls::BRAKE,
        };
        let vehicle: VehicleId = "ego0".parse().unwrap();
        for (episode, steps) in [(0u64, 10u64), (1, 3)] {
            for step in 0..steps {
                if writer.wants(&vehicle, episode, step) {
                    writer.push(&grey_frame("ego0", episode, step), &overlay);
                }
            }
        }
        let report = writer.finish();
        assert_eq!(report.frames, 3 + 2, "capped at 3, then steps 0 and 2");
        assert_eq!(report.files.len(), 2);
        for (file, frames) in report.files.iter().zip([3, 2]) {
            let mut decoder = gif::DecodeOptions::new()
                .read_info(File::open(file).unwrap())
                .unwrap();
            let mut n = 0;
            while decoder.read_next_frame().unwrap().is_some() {
                n += 1;
            }
            assert_eq!(n, frames, "{}", file.display());
        }
    }
}
