//! Debian's glslang (feature `glslang`): the reference GLSL front end, the HLSL front end, and
//! the second compile path for GLSL (glslang → SPIR-V → naga).
//!
//! - [`validate`] checks a GLSL source in its own dialect, as the Khronos reference compiler
//!   reads it: the legacy dialects as written (no `#version` is ESSL 1.00, WebGL 1's reading),
//!   so that rules halfway's own lowering does not check (precision in ES fragment shaders,
//!   reserved names, ESSL 1.00's loop forms) are still enforced.
//! - [`compile`] turns Vulkan GLSL (440–460, or the legacy lowering's 450) or HLSL into Vulkan
//!   SPIR-V, for naga's SPIR-V reader.
//!
//! When the reference check runs is the caller's choice (`FrontOptions::reference_check`):
//! it costs tens of milliseconds on a process's first compile (glslang builds its symbol
//! tables), ten times naga's whole translation. So `halfway validate` runs it by default (its
//! job is to find errors) and `halfway translate` only with `--reference`, keeping the fast
//! path as fast as naga's CLI.
//!
//! Files: `ffi.rs` (all `unsafe`), `shim.cpp` (the entry-point setters glslang 12.0.0 lacks),
//! `job.rs` (a request as data), `diagnostics.rs` (glslang's log → diagnostics), `worker.rs`
//! (the child-process isolation) and `isolation.rs` (where glslang runs), `read.rs` (glslang's
//! SPIR-V read back by naga), `hlsl.rs` (readable names for HLSL-made modules), `buffers.rs`
//! (the bindings of HLSL buffers that glslang's I/O mapper gets wrong).
//!
//! Without the `glslang` feature, `front/no_glslang.rs` stands in for this module: the same
//! functions for `translate`, each refusing with a located error.

mod buffers;
mod diagnostics;
mod ffi;
mod hlsl;
mod isolation;
pub mod job;
mod read;
pub mod worker;

use crate::diagnostic::{Diagnostic, Diagnostics};
use crate::front::check_define;
use crate::guard;
use crate::source::{Stage, VersionDirective};

pub use isolation::Isolation;
pub(crate) use read::{read_glsl, read_hlsl};
pub use worker::{worker_main, WORKER_ARG};

use job::{Client, Dialect, Job, Outcome};

/// What glslang is asked to read.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Input<'a> {
    /// Vulkan GLSL: `#version` 140 or higher, or 310 es or higher (glslang makes no SPIR-V
    /// from older dialects; [`validate`] reads those).
    Glsl,
    /// HLSL with this entry point.
    Hlsl {
        /// The entry point function (HLSL has no `main` by rule).
        entry: &'a str,
    },
}

/// Checks `text` with glslang as the reference front end, in its own dialect:
/// - no `#version`: ESSL 1.00 (WebGL 1's reading; desktop GLSL 1.10 sources without a
///   `#version` are checked by ES rules too, which e.g. require a default float precision in
///   fragment shaders);
/// - `#version 100`, `110`, `120`, `130`, `300 es`: as written, by the language specification
///   alone (no client API);
/// - `#version 140` and higher, `310 es` and higher: Vulkan GLSL, which is what halfway's
///   modern GLSL input is (naga reads it with Vulkan semantics).
///
/// ESSL 1.00 is checked with Appendix A's limitations (WebGL 1 requires them): loops of the
/// constant-bounded `for` form only, no `while`, constant-index expressions where the
/// appendix says. Parses and links the one stage; generates no code.
pub fn validate(
    file: &str,
    text: &str,
    stage: Stage,
    defines: &[(String, String)],
    isolation: &Isolation,
) -> Result<(), Diagnostics> {
    let version = VersionDirective::find(text);
    // ESSL 1.00: no `#version` (WebGL 1's reading) or `#version 100`.
    let essl_100 = version.is_none_or(|v| v.number == 100);
    let (client, default_version, default_es) = match version {
        None => (Client::None, 100, true),
        Some(v) if (v.es && v.number >= 310) || (!v.es && v.number >= 140) => {
            (Client::Vulkan, 100, false)
        }
        Some(_) => (Client::None, 100, false),
    };
    let job = Job {
        dialect: Dialect::Glsl,
        client,
        stage,
        text: text.to_owned(),
        preamble: preamble(file, defines)?,
        entry: None,
        default_version,
        default_es,
        // ESSL 1.00 as WebGL 1 reads it: with Appendix A's restrictions.
        appendix_a: essl_100,
        spirv: false,
    };
    crate::front::glsl::check_expanded_nesting(file, text, defines)?;
    execute(file, &job, isolation).map(drop)
}

/// Compiles `text` to Vulkan SPIR-V (1.0, for Vulkan 1.0) with glslang.
pub fn compile(
    file: &str,
    text: &str,
    stage: Stage,
    input: Input<'_>,
    defines: &[(String, String)],
    isolation: &Isolation,
) -> Result<Vec<u32>, Diagnostics> {
    let (dialect, entry) = match input {
        Input::Glsl => (Dialect::Glsl, None),
        Input::Hlsl { entry } => (Dialect::Hlsl, Some(entry.to_owned())),
    };
    let job = Job {
        dialect,
        client: Client::Vulkan,
        stage,
        text: text.to_owned(),
        preamble: preamble(file, defines)?,
        entry,
        // Without `#version`, the ESSL 1.00 reading, as in `validate`; glslang then says
        // that ES shaders need 310 for SPIR-V. Ignored for HLSL.
        default_version: 100,
        default_es: dialect == Dialect::Glsl,
        appendix_a: false,
        spirv: true,
    };
    crate::front::glsl::check_expanded_nesting(file, text, defines)?;
    execute(file, &job, isolation).map(|outcome| outcome.words)
}

/// Which glslang this build links.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Linked {
    /// The `flavor` metadata of `.cargo/config.toml`'s override (`"Debian 12.0.0"`); `None`
    /// when glslang-sys compiled its own vendored glslang.
    pub flavor: Option<&'static str>,
    /// Whether the C++ entry-point shim was compiled (only for Debian's 12.0.0).
    pub shim: bool,
}

/// Which glslang this build links (what build.rs saw).
pub fn linked() -> Linked {
    Linked {
        flavor: option_env!("HALFWAY_GLSLANG_FLAVOR").filter(|f| !f.is_empty()),
        shim: cfg!(halfway_glslang_shim),
    }
}

/// For tests: whether halfway's copy of glslang's default resource limits (used with
/// glslang-sys's own build, which lacks them) equals the linked library's; `None` when the
/// library has none.
#[doc(hidden)]
pub fn default_resource_matches_library() -> Option<bool> {
    ffi::default_table_matches_library()
}

/// The `-D` defines as glslang's preamble: `#define` lines that glslang reads after the
/// `#version` line without counting them, so line numbers in its errors stay the user's.
fn preamble(file: &str, defines: &[(String, String)]) -> Result<String, Diagnostic> {
    let mut preamble = String::new();
    for (name, value) in defines {
        // Also keeps a newline (a second directive) out of the preamble.
        check_define(file, name, value)?;
        preamble.push_str(&format!("#define {name} {value}\n"));
    }
    Ok(preamble)
}

/// Refuses what glslang must not see, then runs the job where `isolation` says.
fn execute(file: &str, job: &Job, isolation: &Isolation) -> Result<Outcome, Diagnostics> {
    precheck(file, &job.text)?;
    let outcome = match isolation {
        Isolation::InProcess => ffi::run(job, ffi::STACK_BYTES),
        Isolation::Worker(exe) => {
            worker::run(exe, job, worker::timeout()).map_err(|f| worker_failure(file, exe, f))?
        }
    };
    if let Some(entry) = &job.entry {
        if let Some(missing) = diagnostics::missing_entry_point(file, entry, &outcome.log) {
            return Err(missing.into());
        }
    }
    if outcome.ok {
        return Ok(outcome);
    }
    if let Some(entry) = &job.entry {
        if outcome.log.contains(diagnostics::IO_MAPPER_FAILED) {
            if let Some(overloaded) = diagnostics::overloaded_entry_point(file, entry, &job.text) {
                return Err(overloaded.into());
            }
        }
    }
    Err(diagnostics::errors(file, &job.text, &outcome.log))
}

/// - A NUL byte: C strings end there, glslang would read a truncated shader.
/// - `#include`: glslang 12.0.0's C interface resolves it against the working directory
///   (`DirStackFileIncluder`), always for HLSL and with `GL_GOOGLE_include_directive` for
///   GLSL; a translator must not read files a shader names.
/// - Bracket nesting beyond [`guard::MAX_NESTING`]: glslang's tree walks recurse.
fn precheck(file: &str, text: &str) -> Result<(), Diagnostic> {
    if let Some(i) = text.find('\0') {
        return Err(Diagnostic::error(file, "the source holds a NUL byte")
            .with_span(i..i + 1)
            .with_label("NUL"));
    }
    let mut offset = 0;
    for line in text.split_inclusive('\n') {
        let body = line.trim_start();
        if let Some(rest) = body.strip_prefix('#') {
            let directive = rest.trim_start();
            if directive.starts_with("include") {
                let start = offset + (line.len() - body.len());
                let end = offset + line.trim_end().len();
                return Err(Diagnostic::error(file, "`#include` is not supported")
                    .with_span(start..end.max(start + 1))
                    .with_label("include")
                    .with_note("halfway does not let a shader read other files; paste the included text in"));
            }
        }
        offset += line.len();
    }
    guard::check_nesting(file, text)
}

fn worker_failure(file: &str, exe: &std::path::Path, failure: worker::Failure) -> Diagnostic {
    let crashed = |message: String| {
        Diagnostic::error(file, message)
            .with_span(0..0)
            .with_label("while compiling this file")
            .with_note("glslang ran in a separate process, so only that process was lost")
    };
    match failure {
        worker::Failure::Signal(signal) => crashed(format!(
            "glslang crashed on this input (signal {signal}{})",
            signal_name(signal)
                .map(|n| format!(", {n}"))
                .unwrap_or_default()
        )),
        worker::Failure::Timeout(after) => crashed(format!(
            "glslang did not finish on this input within {} ms; it was stopped",
            after.as_millis()
        ))
        .with_note(format!("set {} to allow longer", worker::TIMEOUT_ENV)),
        worker::Failure::NoAnswer { code, detail } => crashed(format!(
            "the glslang worker gave no answer (exit status {})",
            code.map_or_else(|| "unknown".to_owned(), |c| c.to_string())
        ))
        .with_note(format!("`{} {WORKER_ARG}`: {detail}", exe.display())),
        worker::Failure::Spawn(error) => Diagnostic::error(
            file,
            format!(
                "cannot start the glslang worker `{} {WORKER_ARG}`: {error}",
                exe.display()
            ),
        ),
    }
}

fn signal_name(signal: i32) -> Option<&'static str> {
    Some(match signal {
        4 => "SIGILL",
        6 => "SIGABRT",
        7 => "SIGBUS",
        8 => "SIGFPE",
        9 => "SIGKILL",
        11 => "SIGSEGV",
        _ => return None,
    })
}
