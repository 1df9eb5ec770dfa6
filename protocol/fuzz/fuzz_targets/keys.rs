//! Any string as a key: a subscriber hears keys from any peer. Parsing must
//! return a key or a typed error, never panic, and a key it accepts must
//! format back to the same string (one spelling per key).
//!
//! `make fuzz` (or `RUSTC_BOOTSTRAP=1 cargo fuzz run keys` in this folder).

#![no_main]

use detrive_protocol::Key;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(key) = Key::parse(text) {
        assert_eq!(key.expr(), text, "a key parsed from another spelling");
        assert_eq!(Key::parse(&key.expr()).ok(), Some(key));
    }
});
