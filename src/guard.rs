//! Isolation for the third-party code that reads user input.
//!
//! naga is "not a validator" for SPIR-V and has known panics on odd input (NOTES.md); its
//! parsers recurse, so deep nesting can overflow a stack, which Rust cannot catch. Every call
//! into naga on user input therefore goes through [`isolate`]: it turns a panic into a
//! [`Diagnostic`], keeps the panic message off stderr, and makes sure a large stack is under
//! the call. `check_nesting` refuses nesting deep enough to threaten even that stack before
//! any parser sees it. glslang is C++ and can abort the process; it has its own isolation in
//! `front::glslang`.
//!
//! The large stack comes from `stacker` on the calling thread, not from a new thread: a new
//! thread gets a fresh glibc malloc arena, grown one `mprotect` at a time, which cost more
//! system time than naga's whole translation of a shader.

use std::any::Any;
use std::cell::Cell;
use std::sync::Once;

use crate::diagnostic::Diagnostic;

mod depth;

/// Deepest nesting accepted (brackets, nested statements, conditionals and prefix operators
/// together count as levels). Real shaders stay far below; naga's recursive parsers
/// use a few KiB of stack a level (tens of KiB in debug builds).
pub const MAX_NESTING: usize = 256;

/// Longest chain of binary operators in one expression (`x + x + ... + x`). Measured in an
/// optimized build on the CLI's 8 MiB main thread: 4,000 go through every target, 8,000
/// overflow the stack.
pub const MAX_CHAIN: usize = 1024;

/// Stack that guarded code may use: with less than this left, `stacker` switches to a fresh
/// segment of [`STACK_BYTES`]. Measured: an optimized build needs under 1 MiB to read and
/// write a shader nested [`MAX_NESTING`] deep, so 4 MiB lets the CLI's main thread (8 MiB)
/// run in place; debug builds use many times more stack a frame, so they always switch.
const STACK_NEEDED: usize = if cfg!(debug_assertions) {
    64 << 20
} else {
    4 << 20
};

/// A fresh segment's size; reserved address space, not memory, until used.
const STACK_BYTES: usize = 256 << 20;

thread_local! {
    /// How many [`isolate`] calls this thread is inside: their panics are reported, not printed.
    static GUARD_DEPTH: Cell<u32> = const { Cell::new(0) };
}

/// Runs `f` (a call into naga on user input) with a large stack under it. A panic becomes an
/// error about `file` that names `what` was running.
///
/// Nested calls (the pipeline guards a whole `parse` or `write`, and the naga calls inside it
/// again) find the stack already large and run in place.
pub fn isolate<T>(file: &str, what: &str, f: impl FnOnce() -> T) -> Result<T, Diagnostic> {
    catch(f).map_err(|message| {
        Diagnostic::error(
            file,
            format!("{what} failed on this input (internal error: {message})"),
        )
        .with_note("this is a bug in the shader compiler, not in your shader's syntax; the input was rejected instead of crashing")
    })
}

/// [`isolate`] for callers that word the error themselves (having found where in the input
/// the panic comes from): the panic's message as the error.
pub(crate) fn catch<T>(f: impl FnOnce() -> T) -> Result<T, String> {
    quiet_guard_panics();
    GUARD_DEPTH.with(|d| d.set(d.get() + 1));
    let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        stacker::maybe_grow(STACK_NEEDED, STACK_BYTES, f)
    }));
    GUARD_DEPTH.with(|d| d.set(d.get() - 1));
    outcome.map_err(|payload| panic_message(&payload))
}

fn panic_message(payload: &Box<dyn Any + Send>) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_owned()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "panic".to_owned()
    }
}

/// Panics inside [`isolate`] are reported as diagnostics; printing them too would look like a
/// crash. Panics elsewhere keep the previous hook.
fn quiet_guard_panics() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if GUARD_DEPTH.with(Cell::get) == 0 {
                previous(info);
            }
        }));
    });
}

/// Rejects nesting deeper than [`MAX_NESTING`] levels, and expressions chaining more than
/// [`MAX_CHAIN`] binary operators, pointing at the token that crossed the limit. The depth is the real one the parsers recurse on: brackets, but also braceless
/// statement chains (`if (c) if (c) ...`), `else if` chains, conditionals and prefix-operator
/// runs (counted by the private `guard::depth` scanner). Comments and preprocessor lines are skipped.
pub(crate) fn check_nesting(file: &str, text: &str) -> Result<(), Diagnostic> {
    match depth::first_excess(text, MAX_NESTING, MAX_CHAIN) {
        None => Ok(()),
        Some((span, depth::Excess::Depth)) => Err(Diagnostic::error(
            file,
            format!("nesting deeper than {MAX_NESTING} levels (brackets, nested statements, conditionals and prefix operators together)"),
        )
        .with_span(span)
        .with_label("too deep")
        .with_note("halfway refuses such input before parsing it: the parsers and back ends recurse once per level, and no target holds it anyway (WGSL allows 127 nested blocks, SPIR-V validators about 1024)")),
        Some((span, depth::Excess::Chain)) => Err(Diagnostic::error(
            file,
            format!("an expression chains more than {MAX_CHAIN} binary operators"),
        )
        .with_span(span)
        .with_label("too long")
        .with_note("halfway refuses such input before parsing it: naga's expression trees are as deep as the chain, and its passes recurse on them; split the expression with local variables")),
    }
}
