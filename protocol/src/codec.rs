//! The wire format: the only file that names the serialiser.
//!
//! A payload is a 6-byte preamble followed by the message body:
//!
//! | offset | size | field                                        |
//! |--------|------|----------------------------------------------|
//! | 0      | 2    | magic `44 54` (ASCII `DT`)                   |
//! | 2      | 2    | protocol version, u16 little-endian          |
//! | 4      | 2    | [`MessageKind`] tag, u16 little-endian       |
//! | 6      | ..   | body: the message in bincode 1.3 layout      |
//!
//! The body uses bincode 1.3.3 with fixed-width little-endian integers:
//! integers and floats as their little-endian bytes, `bool` as one byte,
//! strings, byte strings and sequences as a u64 length then the items,
//! fixed-size arrays as their items, `Option` as a u8 tag (0 none, 1 some)
//! then the value, enums as a u32 variant index then the fields, structs as
//! their fields in order. PROTOCOL.md spells this out for other languages.
//!
//! bincode is pinned to `=1.3.3` (3.0.0 is a tombstone; RUSTSEC-2025-0141
//! flags every release as unmaintained, acknowledged in `deny.toml`). To
//! swap the serialiser, change this file only: no call site names it.

use bincode::Options;
use serde::Deserialize;

use crate::messages::{AnyMessage, Message, MessageKind};
use crate::validate::Violation;

/// The two bytes every payload starts with.
pub const MAGIC: [u8; 2] = *b"DT";
/// The protocol version this build writes and accepts.
pub const PROTOCOL_VERSION: u16 = 1;
/// Length of the preamble (magic, version, kind).
pub const PREAMBLE_LEN: usize = 6;
/// The largest payload accepted or produced, in bytes (64 MiB: a 4K RGBA
/// frame is 33 MiB).
pub const MAX_MESSAGE_BYTES: usize = 64 << 20;

/// Why a payload could not be encoded or decoded.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CodecError {
    /// The payload is larger than [`MAX_MESSAGE_BYTES`].
    #[error("payload is {size} bytes, more than the limit of {limit} bytes")]
    TooLarge {
        /// Its size.
        size: usize,
        /// The limit.
        limit: usize,
    },
    /// Too short to hold the preamble.
    #[error("payload is {len} bytes, too short for the {PREAMBLE_LEN}-byte Detrive preamble")]
    TooShort {
        /// Its size.
        len: usize,
    },
    /// The payload does not start with [`MAGIC`].
    #[error(
        "not a Detrive message: it starts with {got:02x?}, expected {MAGIC:02x?} (\"DT\"); \
         is something else publishing on this key?"
    )]
    BadMagic {
        /// The first two bytes.
        got: [u8; 2],
    },
    /// The payload was written by another protocol version.
    #[error(
        "unsupported protocol version {got}: this build speaks version {expected}; \
         upgrade the older side"
    )]
    UnsupportedVersion {
        /// The version in the payload.
        got: u16,
        /// The version of this build.
        expected: u16,
    },
    /// The kind tag is not one this version knows.
    #[error("unknown message kind tag {got} (known tags are 1..={max})")]
    UnknownKind {
        /// The tag in the payload.
        got: u16,
        /// The largest known tag.
        max: u16,
    },
    /// The payload holds another message type than the one asked for.
    #[error("expected a {expected} message, got a {got} message; is it on the right key?")]
    WrongKind {
        /// The type asked for.
        expected: MessageKind,
        /// The type in the payload.
        got: MessageKind,
    },
    /// The body ends before the message does.
    #[error("{kind} message is truncated: the body ends before its last field")]
    Truncated {
        /// The message type.
        kind: MessageKind,
    },
    /// Bytes left over after a complete message.
    #[error("{count} unexpected bytes after a complete {kind} message")]
    TrailingBytes {
        /// The message type.
        kind: MessageKind,
        /// How many bytes are left over.
        count: usize,
    },
    /// The body does not follow the layout (an unknown enum tag, invalid
    /// UTF-8, an invalid id, a length beyond the limit).
    #[error("malformed {kind} message: {reason}")]
    Malformed {
        /// The message type.
        kind: MessageKind,
        /// What the decoder found.
        reason: String,
    },
    /// The message decodes but breaks a rule of the schema.
    #[error("invalid {kind} message: {violation}")]
    Invalid {
        /// The message type.
        kind: MessageKind,
        /// The rule it breaks.
        violation: Violation,
    },
}

/// The body layout. Trailing bytes are allowed here because [`decode`]
/// counts them itself, to report how many there are.
fn options() -> impl Options {
    bincode::DefaultOptions::new()
        .with_fixint_encoding()
        .with_little_endian()
        .allow_trailing_bytes()
}

/// Appends the payload of `msg` to `out` (which may hold earlier data).
///
/// The message is validated first: an out-of-range value is never sent.
pub fn encode_into<M: Message>(msg: &M, out: &mut Vec<u8>) -> Result<(), CodecError> {
    msg.validate().map_err(|violation| CodecError::Invalid {
        kind: M::KIND,
        violation,
    })?;
    let body_len = options()
        .serialized_size(msg)
        .map_err(|e| body_error(M::KIND, &e))? as usize;
    let size = PREAMBLE_LEN + body_len;
    if size > MAX_MESSAGE_BYTES {
        return Err(CodecError::TooLarge {
            size,
            limit: MAX_MESSAGE_BYTES,
        });
    }
    out.reserve(size);
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&PROTOCOL_VERSION.to_le_bytes());
    out.extend_from_slice(&(M::KIND as u16).to_le_bytes());
    options()
        .serialize_into(&mut *out, msg)
        .map_err(|e| body_error(M::KIND, &e))
}

/// The payload of `msg`.
pub fn encode<M: Message>(msg: &M) -> Result<Vec<u8>, CodecError> {
    let mut out = Vec::new();
    encode_into(msg, &mut out)?;
    Ok(out)
}

/// Reads the preamble and returns the message kind, without decoding the body.
pub fn peek_kind(payload: &[u8]) -> Result<MessageKind, CodecError> {
    if payload.len() > MAX_MESSAGE_BYTES {
        return Err(CodecError::TooLarge {
            size: payload.len(),
            limit: MAX_MESSAGE_BYTES,
        });
    }
    let Some(&[m0, m1, v0, v1, k0, k1]) = payload.first_chunk::<PREAMBLE_LEN>() else {
        return Err(CodecError::TooShort { len: payload.len() });
    };
    if [m0, m1] != MAGIC {
        return Err(CodecError::BadMagic { got: [m0, m1] });
    }
    let version = u16::from_le_bytes([v0, v1]);
    if version != PROTOCOL_VERSION {
        return Err(CodecError::UnsupportedVersion {
            got: version,
            expected: PROTOCOL_VERSION,
        });
    }
    let tag = u16::from_le_bytes([k0, k1]);
    MessageKind::from_tag(tag).ok_or(CodecError::UnknownKind {
        got: tag,
        max: MessageKind::ALL.len() as u16,
    })
}

/// Decodes a payload of type `M`. Byte strings (camera pixels, rasters)
/// borrow from `payload`; the result is validated.
pub fn decode<'a, M>(payload: &'a [u8]) -> Result<M, CodecError>
where
    M: Message + Deserialize<'a>,
{
    let kind = peek_kind(payload)?;
    if kind != M::KIND {
        return Err(CodecError::WrongKind {
            expected: M::KIND,
            got: kind,
        });
    }
    let body = &payload[PREAMBLE_LEN..];
    let msg: M = options()
        .with_limit(MAX_MESSAGE_BYTES as u64)
        .deserialize(body)
        .map_err(|e| body_error(kind, &e))?;
    let used = options()
        .serialized_size(&msg)
        .map_err(|e| body_error(kind, &e))? as usize;
    if used != body.len() {
        return Err(CodecError::TrailingBytes {
            kind,
            count: body.len().saturating_sub(used),
        });
    }
    msg.validate()
        .map_err(|violation| CodecError::Invalid { kind, violation })?;
    Ok(msg)
}

/// Decodes a payload of whatever kind its preamble names.
pub fn decode_any(payload: &[u8]) -> Result<AnyMessage<'_>, CodecError> {
    Ok(match peek_kind(payload)? {
        MessageKind::WorldInfo => AnyMessage::WorldInfo(decode(payload)?),
        MessageKind::Episode => AnyMessage::Episode(decode(payload)?),
        MessageKind::CameraFrame => AnyMessage::CameraFrame(decode(payload)?),
        MessageKind::Speed => AnyMessage::Speed(decode(payload)?),
        MessageKind::Route => AnyMessage::Route(decode(payload)?),
        MessageKind::Action => AnyMessage::Action(decode(payload)?),
        MessageKind::EgoState => AnyMessage::EgoState(decode(payload)?),
        MessageKind::GroundTruthObjects => AnyMessage::GroundTruthObjects(decode(payload)?),
        MessageKind::BirdsEyeView => AnyMessage::BirdsEyeView(decode(payload)?),
        MessageKind::ExpertLabel => AnyMessage::ExpertLabel(decode(payload)?),
        MessageKind::Event => AnyMessage::Event(decode(payload)?),
    })
}

fn body_error(kind: MessageKind, err: &bincode::Error) -> CodecError {
    match &**err {
        bincode::ErrorKind::Io(io) if io.kind() == std::io::ErrorKind::UnexpectedEof => {
            CodecError::Truncated { kind }
        }
        bincode::ErrorKind::SizeLimit => CodecError::Malformed {
            kind,
            reason: format!("a length field runs past the {MAX_MESSAGE_BYTES}-byte message limit"),
        },
        other => CodecError::Malformed {
            kind,
            reason: other.to_string(),
        },
    }
}
