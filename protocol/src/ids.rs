//! Validated identifiers: worlds, vehicles, agents and sensors.
//!
//! Every id becomes one chunk of a Zenoh key expression, so it must not be
//! able to change the shape of a key: no `/` (a chunk separator), no `*`, `$`,
//! `#`, `?` (wildcard and selector syntax), no leading `@` (Zenoh's verbatim
//! chunks), no whitespace or control characters, not empty, at most
//! [`MAX_ID_BYTES`] bytes. A value of one of these types is valid by
//! construction, also when it was decoded from the wire.

use std::fmt;

use serde::{Deserialize, Serialize};

/// The longest id accepted, in bytes of UTF-8.
pub const MAX_ID_BYTES: usize = 128;

/// Why a string is not a valid id.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum IdError {
    /// The string is empty.
    #[error("{what} id is empty")]
    Empty {
        /// Which kind of id (`world`, `vehicle`, ...).
        what: &'static str,
    },
    /// The string is longer than [`MAX_ID_BYTES`].
    #[error("{what} id is {len} bytes long; the limit is {MAX_ID_BYTES}")]
    TooLong {
        /// Which kind of id.
        what: &'static str,
        /// Its length in bytes.
        len: usize,
    },
    /// The string holds a character that would change the key's shape.
    #[error(
        "{what} id {id:?} contains {ch:?}, which is not allowed in a key chunk \
         (ids may not contain '/', '*', '$', '#', '?', whitespace or control characters)"
    )]
    ForbiddenChar {
        /// Which kind of id.
        what: &'static str,
        /// The offending id.
        id: String,
        /// The first forbidden character.
        ch: char,
    },
    /// The string starts with `@`, which marks a verbatim chunk in Zenoh.
    #[error("{what} id {id:?} starts with '@', which Zenoh reserves for verbatim chunks")]
    LeadingAt {
        /// Which kind of id.
        what: &'static str,
        /// The offending id.
        id: String,
    },
}

fn check(what: &'static str, id: &str) -> Result<(), IdError> {
    if id.is_empty() {
        return Err(IdError::Empty { what });
    }
    if id.len() > MAX_ID_BYTES {
        return Err(IdError::TooLong {
            what,
            len: id.len(),
        });
    }
    if let Some(ch) = id
        .chars()
        .find(|c| matches!(c, '/' | '*' | '$' | '#' | '?') || c.is_whitespace() || c.is_control())
    {
        return Err(IdError::ForbiddenChar {
            what,
            id: id.to_owned(),
            ch,
        });
    }
    if id.starts_with('@') {
        return Err(IdError::LeadingAt {
            what,
            id: id.to_owned(),
        });
    }
    Ok(())
}

macro_rules! id_type {
    ($(#[$doc:meta])* $name:ident, $what:literal) => {
        $(#[$doc])*
        #[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
        #[serde(try_from = "String", into = "String")]
        pub struct $name(String);

        impl $name {
            /// Validates `id` and wraps it.
            pub fn new(id: impl Into<String>) -> Result<Self, IdError> {
                let id = id.into();
                check($what, &id)?;
                Ok(Self(id))
            }

            /// The id as a string slice.
            pub fn as_str(&self) -> &str {
                &self.0
            }
        }

        impl TryFrom<String> for $name {
            type Error = IdError;
            fn try_from(id: String) -> Result<Self, IdError> {
                Self::new(id)
            }
        }

        impl std::str::FromStr for $name {
            type Err = IdError;
            fn from_str(id: &str) -> Result<Self, IdError> {
                Self::new(id)
            }
        }

        impl From<$name> for String {
            fn from(id: $name) -> String {
                id.0
            }
        }

        impl AsRef<str> for $name {
            fn as_ref(&self) -> &str {
                &self.0
            }
        }

        impl fmt::Display for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(&self.0)
            }
        }
    };
}

id_type!(
    /// A simulated world: one simulator instance with its own clock.
    WorldId,
    "world"
);
id_type!(
    /// A vehicle within a world.
    VehicleId,
    "vehicle"
);
id_type!(
    /// An agent process that claims and drives vehicles.
    AgentId,
    "agent"
);
id_type!(
    /// A sensor on a vehicle, for example the camera `front`.
    SensorId,
    "sensor"
);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepts_plain_names() {
        for id in ["town01", "ego-0", "car_12.left", "Ünïcode", "a"] {
            assert!(VehicleId::new(id).is_ok(), "{id}");
        }
        assert!(WorldId::new("x".repeat(MAX_ID_BYTES)).is_ok());
    }

    #[test]
    fn rejects_what_would_change_a_key() {
        for id in ["a/b", "a*", "$x", "a#b", "why?", "a b", "tab\t", "nl\n"] {
            assert!(
                matches!(VehicleId::new(id), Err(IdError::ForbiddenChar { .. })),
                "{id:?}"
            );
        }
        assert_eq!(WorldId::new(""), Err(IdError::Empty { what: "world" }));
        assert!(matches!(
            AgentId::new("@admin"),
            Err(IdError::LeadingAt { .. })
        ));
        assert!(matches!(
            SensorId::new("x".repeat(MAX_ID_BYTES + 1)),
            Err(IdError::TooLong { len: 129, .. })
        ));
    }

    #[test]
    fn error_names_the_id_and_the_character() {
        let err = VehicleId::new("ego/1").unwrap_err().to_string();
        assert!(err.contains("vehicle id \"ego/1\" contains '/'"), "{err}");
    }
}
