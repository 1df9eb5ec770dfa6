//! The bytes of an image: a camera frame's pixels, a bird's-eye view's
//! planes.
//!
//! Decoding borrows them from the payload. A receiver that keeps the frame
//! past the payload's lifetime either copies them ([`Pixels::into_owned`])
//! or shares the buffer they arrived in ([`Pixels::into_shared`]): the
//! bridge keeps the Zenoh payload (a shared-memory buffer, or the one copy
//! that joined its fragments) instead of copying 196 KB a frame out of it.
//! On the wire they are one byte string, whichever way they are held.

use std::fmt;
use std::ops::{Deref, Range};
use std::sync::Arc;

use serde::de::{SeqAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// A buffer whose bytes [`Pixels`] can share: anything that holds bytes
/// that do not change and can be shared between threads (a `Vec<u8>`, a
/// transport's payload handle).
pub type SharedBuffer = Arc<dyn AsRef<[u8]> + Send + Sync>;

/// Image bytes, borrowed, owned or shared; they read as one `[u8]`.
#[derive(Clone)]
pub struct Pixels<'a>(Storage<'a>);

#[derive(Clone)]
enum Storage<'a> {
    Borrowed(&'a [u8]),
    Owned(Vec<u8>),
    /// `range` lies within `buffer`'s bytes ([`Pixels::into_shared`]
    /// checks it, and the buffer's bytes do not change).
    Shared {
        buffer: SharedBuffer,
        range: Range<usize>,
    },
}

impl<'a> Pixels<'a> {
    /// Bytes borrowed for `'a`.
    pub fn borrowed(bytes: &'a [u8]) -> Self {
        Self(Storage::Borrowed(bytes))
    }

    /// The bytes, held for as long as needed: borrowed ones are copied, owned
    /// and shared ones kept as they are.
    pub fn into_owned(self) -> Pixels<'static> {
        Pixels(match self.0 {
            Storage::Borrowed(bytes) => Storage::Owned(bytes.to_vec()),
            Storage::Owned(bytes) => Storage::Owned(bytes),
            Storage::Shared { buffer, range } => Storage::Shared { buffer, range },
        })
    }

    /// The bytes, held for as long as needed without a copy where they
    /// were borrowed from `buffer` (decoded from it): they then share it.
    /// Borrowed from anywhere else, they are copied as by
    /// [`Pixels::into_owned`].
    pub fn into_shared(self, buffer: &SharedBuffer) -> Pixels<'static> {
        let Storage::Borrowed(bytes) = self.0 else {
            return self.into_owned();
        };
        let whole = (**buffer).as_ref();
        // Addresses compared as numbers: `bytes` lies within `whole` or it
        // does not, and only then is it taken as a range of `whole`.
        let start = (bytes.as_ptr() as usize).wrapping_sub(whole.as_ptr() as usize);
        match start.checked_add(bytes.len()) {
            Some(end) if end <= whole.len() => Pixels(Storage::Shared {
                buffer: buffer.clone(),
                range: start..end,
            }),
            _ => Pixels(Storage::Owned(bytes.to_vec())),
        }
    }

    /// The bytes as a vector of their own (a copy unless they were owned).
    pub fn into_vec(self) -> Vec<u8> {
        match self.0 {
            Storage::Owned(bytes) => bytes,
            _ => self.to_vec(),
        }
    }

    /// Whether the bytes share a buffer ([`Pixels::into_shared`]).
    pub fn is_shared(&self) -> bool {
        matches!(self.0, Storage::Shared { .. })
    }

    /// Whether the bytes are borrowed (decoded, not yet detached).
    pub fn is_borrowed(&self) -> bool {
        matches!(self.0, Storage::Borrowed(_))
    }
}

impl Deref for Pixels<'_> {
    type Target = [u8];

    fn deref(&self) -> &[u8] {
        match &self.0 {
            Storage::Borrowed(bytes) => bytes,
            Storage::Owned(bytes) => bytes,
            Storage::Shared { buffer, range } => {
                // In range by construction; an empty slice rather than a
                // panic if a buffer's bytes ever shrank under it.
                (**buffer).as_ref().get(range.clone()).unwrap_or_default()
            }
        }
    }
}

impl AsRef<[u8]> for Pixels<'_> {
    fn as_ref(&self) -> &[u8] {
        self
    }
}

impl From<Vec<u8>> for Pixels<'_> {
    fn from(bytes: Vec<u8>) -> Self {
        Self(Storage::Owned(bytes))
    }
}

impl<'a> From<&'a [u8]> for Pixels<'a> {
    fn from(bytes: &'a [u8]) -> Self {
        Self::borrowed(bytes)
    }
}

impl PartialEq for Pixels<'_> {
    fn eq(&self, other: &Self) -> bool {
        **self == **other
    }
}

impl Eq for Pixels<'_> {}

impl fmt::Debug for Pixels<'_> {
    /// The length and how they are held, not the bytes (a frame has 196,608).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let held = match self.0 {
            Storage::Borrowed(_) => "borrowed",
            Storage::Owned(_) => "owned",
            Storage::Shared { .. } => "shared",
        };
        write!(f, "Pixels({} bytes, {held})", self.len())
    }
}

impl Serialize for Pixels<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_bytes(self)
    }
}

impl<'de: 'a, 'a> Deserialize<'de> for Pixels<'a> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_bytes(PixelsVisitor)
    }
}

struct PixelsVisitor;

impl<'de> Visitor<'de> for PixelsVisitor {
    type Value = Pixels<'de>;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a byte string")
    }

    fn visit_borrowed_bytes<E>(self, bytes: &'de [u8]) -> Result<Self::Value, E> {
        Ok(Pixels::borrowed(bytes))
    }

    fn visit_bytes<E>(self, bytes: &[u8]) -> Result<Self::Value, E> {
        Ok(bytes.to_vec().into())
    }

    fn visit_byte_buf<E>(self, bytes: Vec<u8>) -> Result<Self::Value, E> {
        Ok(bytes.into())
    }

    /// A sequence of numbers, as self-describing formats (JSON) write bytes.
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
        let mut bytes = Vec::with_capacity(seq.size_hint().unwrap_or(0).min(1 << 20));
        while let Some(byte) = seq.next_element::<u8>()? {
            bytes.push(byte);
        }
        Ok(bytes.into())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn buffer(bytes: &[u8]) -> SharedBuffer {
        Arc::new(bytes.to_vec())
    }

    #[test]
    fn bytes_borrowed_from_the_buffer_share_it() {
        let buffer = buffer(&[1, 2, 3, 4, 5]);
        let inner = &(*buffer).as_ref()[1..4];
        let shared = Pixels::borrowed(inner).into_shared(&buffer);
        assert!(shared.is_shared());
        assert_eq!(&shared[..], [2, 3, 4]);
        assert_eq!(Arc::strong_count(&buffer), 2, "the bytes hold the buffer");
        drop(shared);
        assert_eq!(Arc::strong_count(&buffer), 1);
    }

    #[test]
    fn bytes_borrowed_from_elsewhere_are_copied() {
        let buffer = buffer(&[1, 2, 3]);
        let elsewhere = [7_u8, 8];
        let kept = Pixels::borrowed(&elsewhere).into_shared(&buffer);
        assert!(!kept.is_shared() && !kept.is_borrowed());
        assert_eq!(&kept[..], [7, 8]);
    }

    #[test]
    fn owned_and_shared_bytes_are_kept_as_they_are() {
        let buffer = buffer(&[1, 2, 3]);
        let owned = Pixels::from(vec![9_u8]).into_shared(&buffer);
        assert_eq!(owned.clone().into_vec(), [9]);
        let shared = Pixels::borrowed(&(*buffer).as_ref()[..2]).into_shared(&buffer);
        assert!(shared.clone().into_owned().is_shared());
        assert_eq!(shared.into_vec(), [1, 2]);
    }

    #[test]
    fn equality_and_debug_look_at_the_bytes_not_the_storage() {
        let buffer = buffer(&[4, 5]);
        let shared = Pixels::borrowed((*buffer).as_ref()).into_shared(&buffer);
        assert_eq!(shared, Pixels::from(vec![4, 5]));
        assert_ne!(shared, Pixels::from(vec![4]));
        assert_eq!(format!("{shared:?}"), "Pixels(2 bytes, shared)");
    }

    #[test]
    fn json_round_trips_as_numbers() {
        let pixels = Pixels::from(vec![0_u8, 127, 255]);
        let json = serde_json::to_string(&pixels).unwrap();
        assert_eq!(json, "[0,127,255]");
        let back: Pixels<'_> = serde_json::from_str(&json).unwrap();
        assert_eq!(back, pixels);
    }
}
