//! Semantic checks that the type system cannot express: ranges, finite
//! floats, image byte lengths. The codec runs them on every encode and decode,
//! so an out-of-range action is never sent and a malformed frame never reaches
//! a policy.

/// A rule a message value breaks.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Violation {
    /// A float that must be finite is NaN or infinite.
    #[error("{field} is {value}, expected a finite number")]
    NotFinite {
        /// Dotted path of the field.
        field: &'static str,
        /// The value found.
        value: f64,
    },
    /// A number outside its allowed closed range.
    #[error("{field} is {value}, expected a value in [{min}, {max}]")]
    OutOfRange {
        /// Dotted path of the field.
        field: &'static str,
        /// The value found.
        value: f64,
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
    },
    /// A pixel buffer whose length does not match its declared layout.
    #[error(
        "{field} holds {got} bytes, but {width}x{height} with a row stride of {stride_bytes} \
         bytes needs {expected}"
    )]
    BufferSize {
        /// Dotted path of the field.
        field: &'static str,
        /// Width in pixels.
        width: u32,
        /// Height in pixels (rows, times channels for planar rasters).
        height: u32,
        /// Bytes per row.
        stride_bytes: u32,
        /// Bytes required.
        expected: u64,
        /// Bytes found.
        got: u64,
    },
    /// A planar raster whose byte count does not match its planes and size.
    #[error("{field} holds {got} bytes, but {planes} planes of {width}x{height} need {expected}")]
    RasterSize {
        /// Dotted path of the field.
        field: &'static str,
        /// Number of planes (channels).
        planes: u64,
        /// Width in pixels.
        width: u32,
        /// Height in pixels.
        height: u32,
        /// Bytes required.
        expected: u64,
        /// Bytes found.
        got: u64,
    },
    /// A row stride shorter than one row of pixels.
    #[error(
        "row stride of {stride_bytes} bytes is shorter than one row: {width} pixels x {bytes_per_pixel} bytes"
    )]
    StrideTooSmall {
        /// Width in pixels.
        width: u32,
        /// Bytes per pixel of the encoding.
        bytes_per_pixel: u32,
        /// Declared stride.
        stride_bytes: u32,
    },
    /// A list whose length is tied to another field.
    #[error("{field} has {got} entries, expected {expected}")]
    Length {
        /// Dotted path of the field.
        field: &'static str,
        /// Entries required.
        expected: u64,
        /// Entries found.
        got: u64,
    },
    /// A 2D box whose minimum corner is not below its maximum corner.
    #[error("{field} has min {min:?} above max {max:?}")]
    InvertedBox {
        /// Dotted path of the field.
        field: &'static str,
        /// Minimum corner.
        min: [f32; 2],
        /// Maximum corner.
        max: [f32; 2],
    },
}

/// A message that can check its own invariants.
pub trait Validate {
    /// Returns the first rule this value breaks, if any.
    fn validate(&self) -> Result<(), Violation>;
}

/// Checks that `value` is finite.
pub(crate) fn finite(field: &'static str, value: f64) -> Result<(), Violation> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(Violation::NotFinite { field, value })
    }
}

/// Checks that every component of `values` is finite.
pub(crate) fn all_finite(field: &'static str, values: &[f32]) -> Result<(), Violation> {
    values.iter().try_for_each(|&v| finite(field, f64::from(v)))
}

/// Checks that `value` is finite and within `[min, max]`.
pub(crate) fn in_range(
    field: &'static str,
    value: f64,
    min: f64,
    max: f64,
) -> Result<(), Violation> {
    finite(field, value)?;
    if (min..=max).contains(&value) {
        Ok(())
    } else {
        Err(Violation::OutOfRange {
            field,
            value,
            min,
            max,
        })
    }
}
