//! `detrive inspect`: payload files to JSON, for people writing an adapter.

use std::path::Path;

use anyhow::Context;
use detrive_protocol::codec;

/// Decodes the payload in `path` and returns it as pretty JSON
/// (`{"<TypeName>": {...}}`), or an error that says what is wrong with it.
pub fn file_to_json(path: &Path) -> anyhow::Result<String> {
    let bytes = std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
    let msg = codec::decode_any(&bytes).with_context(|| format!("decoding {}", path.display()))?;
    Ok(serde_json::to_string_pretty(&msg)?)
}
