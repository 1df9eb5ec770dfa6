//! Puts libtorch's `lib/` into the rpath of every binary of this crate, so
//! `detrive` and the test binaries find libtorch at run time without
//! `LD_LIBRARY_PATH`, and checks that the linked PyTorch is the one tch expects.

use std::env;
use std::path::Path;

/// The PyTorch release tch 0.26 is written against.
const EXPECTED_TORCH: &str = "2.13.0";

fn main() {
    println!("cargo:rerun-if-env-changed=LIBTORCH");
    println!("cargo:rerun-if-changed=build.rs");
    let Ok(libtorch) = env::var("LIBTORCH") else {
        println!(
            "cargo:warning=LIBTORCH is not set: the binaries will need libtorch on the library \
             path at run time (run `make setup`, which sets it through .cargo/config.toml)"
        );
        return;
    };
    let root = Path::new(&libtorch);
    let root = root.canonicalize().unwrap_or_else(|_| root.to_path_buf());
    let version_py = root.join("version.py");
    if let Ok(text) = std::fs::read_to_string(&version_py) {
        let version = text
            .lines()
            .find_map(|l| l.strip_prefix("__version__ = "))
            .map(|v| v.trim().trim_matches(['\'', '"']).to_owned())
            .unwrap_or_default();
        let base = version.split('+').next().unwrap_or_default();
        if base != EXPECTED_TORCH {
            panic!(
                "{} holds PyTorch {version}, but tch 0.26 needs {EXPECTED_TORCH}; run `make setup`",
                root.display()
            );
        }
    }
    println!(
        "cargo:rustc-link-arg=-Wl,-rpath,{}",
        root.join("lib").display()
    );
    // The CUDA half of libtorch registers its kernels from static
    // initialisers: nothing references it by symbol, so the linker's
    // --as-needed would drop it and `--device cuda` would find no device.
    if root.join("lib/libtorch_cuda.so").is_file() {
        println!("cargo:rustc-link-arg=-Wl,--no-as-needed,-ltorch_cuda,--as-needed");
    }
}
