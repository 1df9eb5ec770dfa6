//! Every kind of bad payload gives a typed error a person can act on, never a panic.

#![allow(clippy::unwrap_used, clippy::expect_used)]

mod support;

use detrive_protocol::codec::{self, CodecError, MAX_MESSAGE_BYTES, PREAMBLE_LEN};
use detrive_protocol::*;

#[test]
fn truncated_payloads_are_reported_at_every_length() {
    for sample in support::all() {
        for len in 0..sample.bytes.len() {
            let err = (sample.decode)(&sample.bytes[..len]).expect_err(sample.name);
            match err {
                CodecError::TooShort { .. } => assert!(len < PREAMBLE_LEN),
                CodecError::Truncated { .. } => assert!(len >= PREAMBLE_LEN),
                other => panic!("{}: cut at {len}: unexpected {other}", sample.name),
            }
        }
    }
}

#[test]
fn trailing_bytes_are_counted() {
    let mut bytes = codec::encode(&support::action()).unwrap();
    bytes.extend_from_slice(&[0xAB, 0xCD, 0xEF]);
    let err = codec::decode::<Action>(&bytes).unwrap_err();
    assert_eq!(
        err,
        CodecError::TrailingBytes {
            kind: MessageKind::Action,
            count: 3
        }
    );
    assert_eq!(
        err.to_string(),
        "3 unexpected bytes after a complete Action message"
    );
}

#[test]
fn garbage_is_not_mistaken_for_a_message() {
    let err = codec::decode::<Speed>(b"hello, world").unwrap_err();
    assert_eq!(err, CodecError::BadMagic { got: *b"he" });
    assert!(err.to_string().contains("not a Detrive message"), "{err}");
    // Garbage after a valid preamble: the body is rejected, no panic.
    let mut state = 0x9E37_79B9_7F4A_7C15_u64;
    for _ in 0..2_000 {
        let mut bytes = vec![b'D', b'T', 1, 0, 0, 0];
        let kind = (state % 12) as u16;
        bytes[4..6].copy_from_slice(&kind.to_le_bytes());
        for _ in 0..(state % 97) {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            bytes.push(state as u8);
        }
        for sample in support::all() {
            let _ = (sample.decode)(&bytes);
        }
    }
}

#[test]
fn another_protocol_version_names_both_versions() {
    let mut bytes = codec::encode(&support::action()).unwrap();
    bytes[2..4].copy_from_slice(&7u16.to_le_bytes());
    let err = codec::decode::<Action>(&bytes).unwrap_err();
    assert_eq!(
        err,
        CodecError::UnsupportedVersion {
            got: 7,
            expected: 1
        }
    );
    assert_eq!(
        err.to_string(),
        "unsupported protocol version 7: this build speaks version 1; upgrade the older side"
    );
}

#[test]
fn a_message_on_the_wrong_key_is_named() {
    let bytes = codec::encode(&support::action()).unwrap();
    let err = codec::decode::<Speed>(&bytes).unwrap_err();
    assert_eq!(
        err,
        CodecError::WrongKind {
            expected: MessageKind::Speed,
            got: MessageKind::Action
        }
    );
    let mut unknown = bytes.clone();
    unknown[4..6].copy_from_slice(&99u16.to_le_bytes());
    assert_eq!(
        codec::peek_kind(&unknown),
        Err(CodecError::UnknownKind { got: 99, max: 11 })
    );
}

#[test]
fn oversized_payloads_are_refused_before_decoding() {
    let huge = vec![0u8; MAX_MESSAGE_BYTES + 1];
    assert!(matches!(
        codec::decode::<CameraFrame<'_>>(&huge),
        Err(CodecError::TooLarge { .. })
    ));
    // A length prefix that claims more bytes than the payload holds: reported
    // as truncation, without allocating what it claims.
    let frame = support::camera_frame();
    let mut bytes = codec::encode(&frame).unwrap();
    let data_len_at = bytes.len() - frame.data.len() - 8;
    assert_eq!(&bytes[data_len_at..data_len_at + 8], &22u64.to_le_bytes());
    bytes[data_len_at..data_len_at + 8].copy_from_slice(&u64::MAX.to_le_bytes());
    let err = codec::decode::<CameraFrame<'_>>(&bytes).unwrap_err();
    assert_eq!(
        err,
        CodecError::Truncated {
            kind: MessageKind::CameraFrame
        }
    );
    // Encoding refuses to produce one.
    let big = CameraFrame {
        format: ImageFormat::packed(4096, 4096, Encoding::Rgba8),
        data: Pixels::from(vec![0; 4096 * 4096 * 4]),
        ..support::camera_frame()
    };
    assert!(matches!(
        codec::encode(&big),
        Err(CodecError::TooLarge { .. })
    ));
}

#[test]
fn an_unknown_enum_tag_is_malformed() {
    let route = Route {
        header: support::header(1),
        command: NavCommand::GoStraight,
        target_in_ego_m: [1.0, 2.0],
        gnss: None,
    };
    let mut bytes = codec::encode(&route).unwrap();
    // The command's u32 tag sits before the 8-byte target and the 1-byte Option tag.
    let at = bytes.len() - 1 - 8 - 4;
    assert_eq!(&bytes[at..at + 4], &5u32.to_le_bytes());
    bytes[at..at + 4].copy_from_slice(&6u32.to_le_bytes());
    let err = codec::decode::<Route>(&bytes).unwrap_err();
    let CodecError::Malformed { kind, reason } = &err else {
        panic!("{err}")
    };
    assert_eq!(*kind, MessageKind::Route);
    assert!(reason.contains('6'), "{reason}");
}

#[test]
fn an_invalid_id_on_the_wire_is_malformed() {
    let mut bytes = codec::encode(&support::action()).unwrap();
    let at = bytes.windows(5).position(|w| w == b"ego_7").unwrap();
    bytes[at + 3] = b'/';
    let err = codec::decode::<Action>(&bytes).unwrap_err();
    assert!(
        err.to_string()
            .contains("vehicle id \"ego/7\" contains '/'"),
        "{err}"
    );
}

#[test]
fn an_image_of_the_wrong_size_is_invalid_on_both_ends() {
    let frame = CameraFrame {
        data: Pixels::from(vec![0; 21]),
        ..support::camera_frame()
    };
    let err = codec::encode(&frame).unwrap_err();
    assert_eq!(
        err.to_string(),
        "invalid CameraFrame message: data holds 21 bytes, but 3x2 with a row stride of 11 \
         bytes needs 22"
    );
    // A decoder sees the same when a writer without validation sent it: shrink the
    // declared height in a valid payload so the buffer no longer matches.
    let good = support::camera_frame();
    let mut bytes = codec::encode(&good).unwrap();
    let at = bytes
        .windows(12)
        .position(|w| w == [3, 0, 0, 0, 2, 0, 0, 0, 11, 0, 0, 0])
        .unwrap();
    bytes[at + 4] = 1;
    assert!(matches!(
        codec::decode::<CameraFrame<'_>>(&bytes),
        Err(CodecError::Invalid {
            violation: Violation::BufferSize {
                expected: 11,
                got: 22,
                ..
            },
            ..
        })
    ));
    let narrow = CameraFrame {
        format: ImageFormat {
            stride_bytes: 8,
            ..support::camera_format()
        },
        data: Pixels::from(vec![0; 16]),
        ..support::camera_frame()
    };
    assert!(matches!(
        codec::encode(&narrow),
        Err(CodecError::Invalid {
            violation: Violation::StrideTooSmall { .. },
            ..
        })
    ));
}

#[test]
fn out_of_range_controls_are_never_sent() {
    for (steer, throttle, brake) in [(1.5, 0.0, 0.0), (0.0, -0.1, 0.0), (0.0, 0.0, f32::NAN)] {
        let action = Action {
            controls: Controls {
                steer,
                throttle,
                brake,
            },
            ..support::action()
        };
        assert!(matches!(
            codec::encode(&action),
            Err(CodecError::Invalid {
                kind: MessageKind::Action,
                ..
            })
        ));
    }
    let nan_speed = Speed {
        header: support::header(3),
        speed_mps: f32::NAN,
    };
    let err = codec::encode(&nan_speed).unwrap_err();
    assert_eq!(
        err.to_string(),
        "invalid Speed message: speed_mps is NaN, expected a finite number"
    );
}

#[test]
fn camera_pixels_are_borrowed_from_the_payload() {
    let bytes = codec::encode(&support::camera_frame()).unwrap();
    let frame: CameraFrame<'_> = codec::decode(&bytes).unwrap();
    assert!(frame.data.is_borrowed(), "decoding copied the pixels");
    let data = &frame.data[..];
    let start = data.as_ptr() as usize - bytes.as_ptr() as usize;
    assert_eq!(
        start + data.len(),
        bytes.len(),
        "pixels are the payload's tail"
    );
    let owned = frame_with(data).into_owned();
    assert!(!owned.data.is_borrowed() && !owned.data.is_shared());
}

fn frame_with(data: &[u8]) -> CameraFrame<'_> {
    CameraFrame {
        data: Pixels::borrowed(data),
        ..support::camera_frame()
    }
}

/// Inputs the fuzzer found (`make fuzz`); each must give an error, not a panic.
#[test]
fn fuzz_regressions_are_errors() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz_regressions");
    let mut seen = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let bytes = std::fs::read(entry.unwrap().path()).unwrap();
        assert!(codec::decode_any(&bytes).is_err());
        seen += 1;
    }
    assert!(seen > 0);
    // The first: a bird's-eye view whose planes x height overflowed a u32.
    let bytes = std::fs::read(dir.join("bev_size_overflow.bin")).unwrap();
    let err = codec::decode_any(&bytes).unwrap_err();
    assert!(
        matches!(
            err,
            CodecError::Invalid {
                violation: Violation::RasterSize { .. },
                ..
            }
        ),
        "{err}"
    );
}
