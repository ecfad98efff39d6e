//! Isolation for the third-party code that reads user input.
//!
//! naga is "not a validator" for SPIR-V and has known panics on odd input (NOTES.md); its
//! parsers recurse, so deep nesting can overflow a thread's stack, which Rust cannot catch.
//! Every call into naga on user input therefore goes through [`isolate`]: it runs on its own
//! thread with a large stack, turns a panic into a [`Diagnostic`], and keeps the panic message
//! off stderr. [`check_nesting`] refuses nesting deep enough to threaten even that stack
//! before any parser sees it. glslang is C++ and can abort the process; it has its own
//! isolation in `front::glslang`.

use std::any::Any;
use std::sync::Once;

use crate::diagnostic::Diagnostic;

/// Deepest bracket nesting accepted. Real shaders stay far below; naga's recursive parsers
/// use a few KiB of stack a level.
pub const MAX_NESTING: usize = 256;

/// Stack for the isolated thread; reserved address space, not memory, until used.
const STACK_BYTES: usize = 256 << 20;

const GUARD_THREAD: &str = "halfway-guard";

/// Runs `f` (a call into naga on user input) on a guarded thread. A panic becomes an error
/// about `file` that names `what` was running.
///
/// On a guarded thread already (the pipeline guards a whole `parse` or `write` at once), `f`
/// runs in place under `catch_unwind`: one thread per pipeline step, not one per naga call.
pub fn isolate<T: Send>(
    file: &str,
    what: &str,
    f: impl FnOnce() -> T + Send,
) -> Result<T, Diagnostic> {
    quiet_guard_panics();
    let outcome = if std::thread::current().name() == Some(GUARD_THREAD) {
        Ok(std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)))
    } else {
        std::thread::scope(|scope| {
            std::thread::Builder::new()
                .name(GUARD_THREAD.into())
                .stack_size(STACK_BYTES)
                .spawn_scoped(scope, f)
                .map(|handle| handle.join())
        })
    };
    match outcome {
        Ok(Ok(value)) => Ok(value),
        Ok(Err(payload)) => Err(Diagnostic::error(
            file,
            format!("{what} failed on this input (internal error: {})", panic_message(&payload)),
        )
        .with_note("this is a bug in the shader compiler, not in your shader's syntax; the input was rejected instead of crashing")),
        Err(spawn) => Err(Diagnostic::error(file, format!("could not start {what}: {spawn}"))),
    }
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

/// Panics on guarded threads are reported as diagnostics; printing them too would look like a
/// crash. Other threads keep the previous hook.
fn quiet_guard_panics() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if std::thread::current().name() != Some(GUARD_THREAD) {
                previous(info);
            }
        }));
    });
}

/// Rejects bracket nesting deeper than [`MAX_NESTING`], pointing at the bracket that crossed
/// it. Counts `(`, `[` and `{` in the raw text: comments and strings may overcount, which only
/// matters for inputs that are pathological anyway.
pub fn check_nesting(file: &str, text: &str) -> Result<(), Diagnostic> {
    let mut depth = 0usize;
    for (i, b) in text.bytes().enumerate() {
        match b {
            b'(' | b'[' | b'{' => {
                depth += 1;
                if depth > MAX_NESTING {
                    return Err(Diagnostic::error(
                        file,
                        format!("nesting deeper than {MAX_NESTING} levels"),
                    )
                    .with_span(i..i + 1)
                    .with_label("too deep")
                    .with_note("halfway refuses such input before parsing it, to keep the parsers' recursion bounded"));
                }
            }
            b')' | b']' | b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    Ok(())
}
