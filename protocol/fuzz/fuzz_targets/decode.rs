//! Any bytes into the decoder: it must return a value or a typed error,
//! never panic, and whatever it accepts must encode back to the same bytes
//! (the encoding is canonical).
//!
//! `make fuzz` (or `RUSTC_BOOTSTRAP=1 cargo fuzz run decode` in this folder).

#![no_main]

use detrive_protocol::codec;
use detrive_protocol::messages::AnyMessage;
use libfuzzer_sys::fuzz_target;

fn reencode(msg: &AnyMessage<'_>) -> Vec<u8> {
    let encoded = match msg {
        AnyMessage::WorldInfo(m) => codec::encode(m),
        AnyMessage::Episode(m) => codec::encode(m),
        AnyMessage::CameraFrame(m) => codec::encode(m),
        AnyMessage::Speed(m) => codec::encode(m),
        AnyMessage::Route(m) => codec::encode(m),
        AnyMessage::Action(m) => codec::encode(m),
        AnyMessage::EgoState(m) => codec::encode(m),
        AnyMessage::GroundTruthObjects(m) => codec::encode(m),
        AnyMessage::BirdsEyeView(m) => codec::encode(m),
        AnyMessage::ExpertLabel(m) => codec::encode(m),
        AnyMessage::Event(m) => codec::encode(m),
    };
    encoded.expect("a decoded message re-encodes")
}

fuzz_target!(|data: &[u8]| {
    if let Ok(msg) = codec::decode_any(data) {
        assert_eq!(reencode(&msg), data, "decode accepted a non-canonical payload");
    }
});
