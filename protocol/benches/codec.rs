//! Codec cost of a 256x256 RGB8 camera frame (196,608 pixel bytes) against a
//! plain copy of the same bytes. Decoding borrows the pixels, so it should
//! cost about as much as reading the header, far less than the copy.
//!
//! `cargo bench -p detrive-protocol --bench codec`

#![allow(clippy::expect_used, missing_docs)]

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use detrive_protocol::codec;
use detrive_protocol::{
    CameraFrame, Encoding, Header, ImageFormat, Intrinsics, Pixels, Pose3, SensorId, VehicleId,
    WorldId,
};

fn frame(pixels: &[u8]) -> CameraFrame<'_> {
    CameraFrame {
        header: Header {
            world: WorldId::new("bench").expect("valid id"),
            vehicle: VehicleId::new("ego0").expect("valid id"),
            episode: 1,
            step: 1234,
            sim_time_s: 61.7,
            wall_time_ns: 1,
        },
        sensor: SensorId::new("front").expect("valid id"),
        format: ImageFormat::packed(256, 256, Encoding::Rgb8),
        intrinsics: Intrinsics::from_hfov(256, 256, 100f32.to_radians()),
        ego_from_camera: Pose3::IDENTITY,
        data: Pixels::borrowed(pixels),
    }
}

fn bench(c: &mut Criterion) {
    let pixels: Vec<u8> = (0..256 * 256 * 3).map(|i| (i * 31 % 251) as u8).collect();
    let msg = frame(&pixels);
    let payload = codec::encode(&msg).expect("encodes");

    let mut group = c.benchmark_group("camera_frame_256x256_rgb8");
    group.throughput(Throughput::Bytes(pixels.len() as u64));
    group.bench_function("memcpy", |b| {
        let mut out = vec![0u8; pixels.len()];
        b.iter(|| out.copy_from_slice(black_box(&pixels)));
    });
    group.bench_function("encode_into_reused_buffer", |b| {
        let mut out = Vec::with_capacity(payload.len());
        b.iter(|| {
            out.clear();
            codec::encode_into(black_box(&msg), &mut out).expect("encodes");
        });
    });
    group.bench_function("encode_fresh_vec", |b| {
        b.iter(|| codec::encode(black_box(&msg)).expect("encodes"));
    });
    group.bench_function("decode_borrowed", |b| {
        b.iter(|| codec::decode::<CameraFrame<'_>>(black_box(&payload)).expect("decodes"));
    });
    group.bench_function("decode_then_own", |b| {
        b.iter(|| {
            codec::decode::<CameraFrame<'_>>(black_box(&payload))
                .expect("decodes")
                .into_owned()
        });
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
