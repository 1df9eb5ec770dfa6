//! The simulator's side of the Detrive step protocol in Rust, for Python
//! simulators: `detrive_sim.native` loads this library with ctypes. Its
//! `NativeSession` is a Rust Zenoh session, and its `NativeSimulator`, a
//! world on one, has the methods of `detrive_sim.runtime.Simulator`.
//!
//! Python hands over a step's fields and pixel buffers; this library makes,
//! validates and encodes the messages (the Rust codec, the same rules as
//! Python's), puts them, follows the claims, receives and checks the
//! actions, and waits for them, with Python's interpreter lock released
//! (ctypes releases it around every call). The step's round trip then
//! never waits for the interpreter on a Zenoh thread, and Python does a
//! fraction of the work it did (`make bench`'s bridge rows time both runtimes).
//!
//! Layout:
//! * [`world`]: the bookkeeping (claims, steps, rejections, fallbacks), no Zenoh;
//! * [`runtime`]: the declarations, callbacks and puts over a Zenoh session;
//! * [`record`]: the layout of a step's fields as Python hands them over;
//! * [`ffi`]: the C functions ctypes calls, and the only `unsafe` code.
//!
//! Every C function returns 0 on success and -1 on failure, whose message
//! `dsn_last_error` gives; bytes handed to Python are freed with `dsn_free_bytes`.

pub mod ffi;
pub mod record;
pub mod runtime;
pub mod world;

pub use runtime::Runtime;
