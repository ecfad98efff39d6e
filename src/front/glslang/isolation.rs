//! [`Isolation`], in a file of its own: the `glslang` stub (`front/no_glslang.rs`) includes
//! it too, so that `FrontOptions` holds the same type whether or not the feature is on.

/// Where glslang runs. It is C++: a crash inside it would take the calling process with it.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum Isolation {
    /// In this process (fast; for trusted input and tests).
    #[default]
    InProcess,
    /// In a child process: this executable run with the worker argument (`WORKER_ARG`), which
    /// must call `worker_main` (both in this module with the `glslang` feature). A crash or a
    /// hang of glslang becomes a diagnostic.
    Worker(std::path::PathBuf),
}
