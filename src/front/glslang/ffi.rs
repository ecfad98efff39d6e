//! The only file with `unsafe`: a safe [`run`] over glslang's C interface.
//!
//! The bindings (glslang-sys 0.9.2) were generated for glslang 16.x; what is linked here is
//! Debian's 12.0.0 (see `.cargo/config.toml`). So this file calls only functions that exist in
//! both, and passes only structs whose layout both agree on:
//! - `glslang_input_t`: 16.x appends `callbacks` and `callbacks_ctx`; 12.0.0 reads the
//!   common prefix only, so passing the longer struct is safe.
//! - `glslang_spv_options_t` differs in the middle, so `..._SPIRV_generate_with_options` is
//!   never called against 12.0.0: the shim's `halfway_glslang_program_spirv` calls
//!   `GlslangToSpv` with the optimiser on instead (`glslang_program_SPIRV_generate` turns it
//!   off, which skips HLSL's legalisation).
//! - `glslang_resource_t` is the same in both headers (compared field by field).
//! - 12.0.0 has no entry-point setter: with `cfg(halfway_glslang_shim)` (set by build.rs for
//!   Debian's library) the C++ shim in `shim.cpp` provides them; otherwise glslang-sys's own
//!   build has the real ones.
//!
//! Process rules, kept by [`Session`]:
//! - `glslang_initialize_process` must run before any other call. It runs once, lazily, the
//!   first time a [`Session`] is made (a `OnceLock`). `glslang_finalize_process` is never
//!   called: it frees glslang's shared symbol tables, and a call at exit could race with a
//!   thread still compiling; the operating system reclaims that memory at process exit, and
//!   glslang keeps no file or other resource open that would need closing.
//! - glslang's process-wide state (the symbol-table cache, the pool allocator's thread data)
//!   is not thread-safe in every version: every call happens while one `Mutex` is held.

use std::ffi::{c_char, c_int, CStr, CString};
use std::ptr::NonNull;
use std::sync::{Mutex, MutexGuard, OnceLock};

use glslang_sys as sys;

use super::job::{Client, Dialect, Job, Outcome};
use crate::source::Stage;

#[allow(unused)] // Which of the two setters is used depends on the cfg.
extern "C" {
    /// Debian's libglslang-default-resource-limits (glslang's `DefaultTBuiltInResource`);
    /// glslang-sys does not declare it, and its own 16.x build does not compile it. Returns a
    /// pointer to a static, valid for the life of the process.
    #[cfg(halfway_glslang_shim)]
    fn glslang_default_resource() -> *const sys::glslang_resource_t;
    /// `shim.cpp`: `TShader::setEntryPoint(name)`; the string is copied.
    #[cfg(halfway_glslang_shim)]
    fn halfway_glslang_shader_set_entry_point(
        shader: *mut sys::glslang_shader_t,
        name: *const c_char,
    );
    /// `shim.cpp`: `TShader::setSourceEntryPoint(name)`; the string is copied.
    #[cfg(halfway_glslang_shim)]
    fn halfway_glslang_shader_set_source_entry_point(
        shader: *mut sys::glslang_shader_t,
        name: *const c_char,
    );
    /// `shim.cpp`: `GlslangToSpv` with the optimiser on; null, or a result to read with the
    /// three accessors below and free with `halfway_glslang_spirv_delete`.
    #[cfg(halfway_glslang_shim)]
    fn halfway_glslang_program_spirv(
        program: *mut sys::glslang_program_t,
        stage: c_int,
    ) -> *mut std::ffi::c_void;
    #[cfg(halfway_glslang_shim)]
    fn halfway_glslang_spirv_size(spirv: *const std::ffi::c_void) -> usize;
    #[cfg(halfway_glslang_shim)]
    fn halfway_glslang_spirv_words(spirv: *const std::ffi::c_void) -> *const u32;
    #[cfg(halfway_glslang_shim)]
    fn halfway_glslang_spirv_messages(spirv: *const std::ffi::c_void) -> *const c_char;
    #[cfg(halfway_glslang_shim)]
    fn halfway_glslang_spirv_delete(spirv: *mut std::ffi::c_void);
}

/// `glslang_resource_t` as data: 101 `int` limits, the `int` union
/// (`max_dual_source_draw_buffers_ext`), then `glslang_limits_t`. Same layout as the C struct
/// (checked below), so a pointer to it is a valid `*const glslang_resource_t`.
#[repr(C)]
struct ResourceTable {
    ints: [c_int; 102],
    limits: sys::glslang_limits_t,
}

const _: () =
    assert!(std::mem::size_of::<ResourceTable>() == std::mem::size_of::<sys::glslang_resource_t>());
const _: () = assert!(
    std::mem::align_of::<ResourceTable>() == std::mem::align_of::<sys::glslang_resource_t>()
);

/// glslang's `DefaultTBuiltInResource` (glslang/ResourceLimits/ResourceLimits.cpp, the same
/// values in 12.0.0 and 16.x), in field order. For glslang-sys's own build, which lacks
/// `glslang_default_resource`; with Debian's library, [`default_table_matches_library`] checks
/// it against the library's.
static DEFAULT_RESOURCE: ResourceTable = ResourceTable {
    ints: [
        32, 6, 32, 32, 64, 4096, 64, 32, 80, 32, 4096, 32, 128, 8, 16, 16, 15, -8, 7, 8, 65535,
        65535, 65535, 1024, 1024, 64, 1024, 16, 8, 8, 1, 60, 64, 64, 128, 128, 8, 8, 8, 0, 0, 0, 0,
        0, 8, 8, 16, 256, 1024, 1024, 64, 128, 128, 16, 1024, 4096, 128, 128, 16, 1024, 120, 32,
        64, 16, 0, 0, 0, 0, 8, 8, 1, 0, 0, 0, 0, 1, 1, 16384, 4, 64, 8, 8, 4, 256, 512, 32, 1, 1,
        32, 1, 1, 4, 256, 256, 128, 128, 128, 128, 128, 128, 4, 1,
    ],
    limits: sys::glslang_limits_t::default(),
};

// SAFETY: plain integers and bools, never written.
unsafe impl Sync for ResourceTable {}

fn default_resource() -> &'static sys::glslang_resource_t {
    #[cfg(halfway_glslang_shim)]
    {
        // SAFETY: no arguments; returns a pointer to a static in the library, never written.
        unsafe { &*glslang_default_resource() }
    }
    #[cfg(not(halfway_glslang_shim))]
    {
        // SAFETY: `ResourceTable` has `glslang_resource_t`'s layout (asserted above).
        unsafe { &*(&DEFAULT_RESOURCE as *const ResourceTable).cast() }
    }
}

/// The limits for a job: glslang's defaults, with ESSL 1.00's Appendix A restrictions when
/// asked (all of glslang's `limits` flags off: the appendix's minimum).
fn resource(appendix_a: bool) -> Box<sys::glslang_resource_t> {
    let mut resource = Box::new(*default_resource());
    if appendix_a {
        resource.limits = sys::glslang_limits_t {
            non_inductive_for_loops: false,
            while_loops: false,
            do_while_loops: false,
            general_uniform_indexing: false,
            general_attribute_matrix_vector_indexing: false,
            general_varying_indexing: false,
            general_sampler_indexing: false,
            general_variable_indexing: false,
            general_constant_matrix_vector_indexing: false,
        };
    }
    resource
}

/// Whether [`DEFAULT_RESOURCE`] equals the linked library's own defaults; `None` where the
/// library has none to compare with (glslang-sys's build).
pub(super) fn default_table_matches_library() -> Option<bool> {
    #[cfg(halfway_glslang_shim)]
    {
        // SAFETY: the library returns a pointer to a static `glslang_resource_t`, which has
        // `ResourceTable`'s layout (asserted above); it is only read.
        let library = unsafe { &*glslang_default_resource().cast::<ResourceTable>() };
        let limits = |l: &sys::glslang_limits_t| {
            [
                l.non_inductive_for_loops,
                l.while_loops,
                l.do_while_loops,
                l.general_uniform_indexing,
                l.general_attribute_matrix_vector_indexing,
                l.general_varying_indexing,
                l.general_sampler_indexing,
                l.general_variable_indexing,
                l.general_constant_matrix_vector_indexing,
            ]
        };
        Some(
            library.ints == DEFAULT_RESOURCE.ints
                && limits(&library.limits) == limits(&DEFAULT_RESOURCE.limits),
        )
    }
    #[cfg(not(halfway_glslang_shim))]
    {
        None
    }
}

/// Proof that glslang is initialised and that this thread holds the lock all calls go under.
struct Session {
    _lock: MutexGuard<'static, ()>,
}

impl Session {
    fn new() -> Session {
        static GLSLANG: OnceLock<Mutex<()>> = OnceLock::new();
        let lock = GLSLANG.get_or_init(|| {
            // SAFETY: no arguments; called once per process, before any other glslang call
            // (every other call needs a `Session`, which needs this `OnceLock`).
            unsafe { sys::glslang_initialize_process() };
            Mutex::new(())
        });
        // A panic while locked leaves glslang's state as consistent as after any failed
        // compile (each compile owns its shader and program), so poisoning is ignored.
        Session {
            _lock: lock.lock().unwrap_or_else(|poisoned| poisoned.into_inner()),
        }
    }
}

/// Copies a C string that glslang owns (a log) before the object that owns it changes.
fn copy_log(ptr: *const c_char) -> String {
    if ptr.is_null() {
        return String::new();
    }
    // SAFETY: glslang returns NUL-terminated logs owned by the shader or program, alive until
    // that object is next used or deleted; the caller copies at once, still holding it.
    unsafe { CStr::from_ptr(ptr) }
        .to_string_lossy()
        .into_owned()
}

/// An owned `glslang_shader_t`. Fields drop in order: the shader first, then the strings and
/// the input it points into.
struct Shader<'a> {
    raw: NonNull<sys::glslang_shader_t>,
    /// `glslang_shader_create` keeps `&input.code` (a pointer to the field, not a copy of the
    /// text: `TShader::setStrings(&input->code, 1)`), and preprocessing reads through it. So
    /// the input lives in a `Box` (it never moves) and outlives the shader; `input.code`
    /// points into `_text`, also kept here.
    input: Box<sys::glslang_input_t>,
    _text: &'a CStr,
    /// `input.resource` points here; glslang reads it during preprocessing and parsing.
    _resource: Box<sys::glslang_resource_t>,
    /// `glslang_shader_set_preamble` keeps the pointer (`TShader::preamble = s`) and reads it
    /// during preprocessing and parsing: kept alive as long as the shader.
    preamble: Option<CString>,
}

impl<'a> Shader<'a> {
    /// `input.code` must point at `text`; `input.resource` is set here.
    fn create(
        _session: &Session,
        mut input: sys::glslang_input_t,
        text: &'a CStr,
        resource: Box<sys::glslang_resource_t>,
    ) -> Option<Shader<'a>> {
        debug_assert_eq!(input.code, text.as_ptr());
        input.resource = &*resource;
        let input = Box::new(input);
        // SAFETY: `input` is fully initialised, its `code` points at `text`, its `resource`
        // into `resource`; the box, `text` and `resource` all outlive the shader (the fields).
        let raw = unsafe { sys::glslang_shader_create(&*input) };
        Some(Shader {
            raw: NonNull::new(raw)?,
            input,
            _text: text,
            _resource: resource,
            preamble: None,
        })
    }

    fn set_preamble(&mut self, preamble: CString) {
        let preamble = self.preamble.insert(preamble);
        // SAFETY: a live shader; the string is stored in `self` and outlives the shader.
        unsafe { sys::glslang_shader_set_preamble(self.raw.as_ptr(), preamble.as_ptr()) };
    }

    fn set_entry_point(&mut self, name: &CStr) {
        // SAFETY: a live shader; TShader copies both names into std::strings.
        #[cfg(halfway_glslang_shim)]
        unsafe {
            halfway_glslang_shader_set_entry_point(self.raw.as_ptr(), name.as_ptr());
            halfway_glslang_shader_set_source_entry_point(self.raw.as_ptr(), name.as_ptr());
        }
        // SAFETY: as above, with glslang-sys's build, which has the real setters.
        #[cfg(not(halfway_glslang_shim))]
        unsafe {
            sys::glslang_shader_set_entry_point(self.raw.as_ptr(), name.as_ptr());
            sys::glslang_shader_set_source_entry_point(self.raw.as_ptr(), name.as_ptr());
        }
    }

    /// Shifts each HLSL register class to its own binding range
    /// ([`hlsl_bindings`](crate::interface::hlsl_bindings)); applied by `map_io` after linking.
    fn shift_hlsl_bindings(&mut self) {
        use crate::interface::hlsl_bindings;
        use sys::glslang_resource_type_t as R;
        for (class, base) in [
            (R::UBO, hlsl_bindings::CBUFFER),
            (R::Sampler, hlsl_bindings::SAMPLER),
            (R::Texture, hlsl_bindings::TEXTURE),
            // StructuredBuffer / ByteAddressBuffer live in `t` registers too; glslang shifts
            // the writable (`u`) ones with them, `buffers.rs` moves those on.
            (R::SSBO, hlsl_bindings::TEXTURE),
            (R::Image, hlsl_bindings::UAV),
            (R::UAV, hlsl_bindings::UAV),
        ] {
            // SAFETY: a live shader; the values (enum values 0..=5, equal in 12.0.0 and 16.x)
            // are copied.
            unsafe { sys::glslang_shader_shift_binding(self.raw.as_ptr(), class, base) };
        }
    }

    /// Preprocesses, then parses the preprocessed text (the C interface's `parse` reads what
    /// `preprocess` stored in the shader, so the order is required).
    fn preprocess_and_parse(&mut self, log: &mut String) -> bool {
        // SAFETY: a live shader and the input it was created from (unmoved, see `input`).
        let ok = unsafe { sys::glslang_shader_preprocess(self.raw.as_ptr(), &*self.input) } != 0;
        let ok = ok && {
            // SAFETY: as above; parse reads the preprocessed text the shader owns.
            unsafe { sys::glslang_shader_parse(self.raw.as_ptr(), &*self.input) != 0 }
        };
        // SAFETY: a live shader; the log is copied at once.
        log.push_str(&copy_log(unsafe {
            sys::glslang_shader_get_info_log(self.raw.as_ptr())
        }));
        ok
    }
}

impl Drop for Shader<'_> {
    fn drop(&mut self) {
        // SAFETY: created by glslang_shader_create, deleted once. A program that holds it has
        // already been dropped (a `Program` borrows its shader).
        unsafe { sys::glslang_shader_delete(self.raw.as_ptr()) }
    }
}

/// An owned `glslang_program_t`. It borrows the shader it links: `TProgram` keeps the
/// `TShader*` and reads the shader's intermediate tree during linking and SPIR-V generation,
/// so the shader must outlive the program; the borrow makes the compiler keep that order.
struct Program<'s> {
    raw: NonNull<sys::glslang_program_t>,
    _shader: std::marker::PhantomData<&'s mut ()>,
}

impl<'s> Program<'s> {
    fn link(
        shader: &'s mut Shader<'_>,
        messages: c_int,
        log: &mut String,
    ) -> Option<(Program<'s>, bool)> {
        // SAFETY: no arguments.
        let raw = NonNull::new(unsafe { sys::glslang_program_create() })?;
        let program = Program {
            raw,
            _shader: std::marker::PhantomData,
        };
        // SAFETY: a live program and a live, parsed shader that outlives it ('s).
        let ok = unsafe {
            sys::glslang_program_add_shader(raw.as_ptr(), shader.raw.as_ptr());
            sys::glslang_program_link(raw.as_ptr(), messages) != 0
        };
        // SAFETY: a live program; the log is copied at once.
        log.push_str(&copy_log(unsafe {
            sys::glslang_program_get_info_log(raw.as_ptr())
        }));
        Some((program, ok))
    }

    /// Runs glslang's I/O mapper (binding shifts); after a successful link.
    fn map_io(&self, log: &mut String) -> bool {
        // SAFETY: a live, linked program.
        let ok = unsafe { sys::glslang_program_map_io(self.raw.as_ptr()) } != 0;
        if !ok {
            // SAFETY: a live program; the log (which repeats the link's) is copied at once.
            log.push_str(&copy_log(unsafe {
                sys::glslang_program_get_info_log(self.raw.as_ptr())
            }));
        }
        ok
    }

    /// SPIR-V for `stage`, with the optimiser on as in `glslangValidator` (for HLSL that is
    /// the legalisation naga needs: without it naga refuses much of glslang's HLSL output with
    /// "Expression already in scope" or "Bindings for [N] conflict"); call only after a
    /// successful link (the stage's intermediate exists).
    #[cfg(halfway_glslang_shim)]
    fn spirv(&self, stage: sys::glslang_stage_t, log: &mut String) -> Vec<u32> {
        // SAFETY: a live, linked program; the stage is the one its shader was made for (its
        // value is the `EShLanguage` the shim takes).
        let result = unsafe { halfway_glslang_program_spirv(self.raw.as_ptr(), stage as c_int) };
        if result.is_null() {
            log.push_str("ERROR: glslang could not generate SPIR-V\n");
            return Vec::new();
        }
        // SAFETY: a live result: `size` words at `words`, a NUL-terminated message string;
        // both are copied before the result is freed, once.
        unsafe {
            let size = halfway_glslang_spirv_size(result);
            let words = halfway_glslang_spirv_words(result);
            let copied = if size == 0 {
                Vec::new()
            } else {
                std::slice::from_raw_parts(words, size).to_vec()
            };
            log.push_str(&copy_log(halfway_glslang_spirv_messages(result)));
            halfway_glslang_spirv_delete(result);
            copied
        }
    }

    /// SPIR-V for `stage` with glslang-sys's own (16.x) build, whose `_with_options` takes the
    /// struct glslang-sys declares; the optimiser on, as in `glslangValidator`.
    #[cfg(not(halfway_glslang_shim))]
    fn spirv(&self, stage: sys::glslang_stage_t, log: &mut String) -> Vec<u32> {
        let raw = self.raw.as_ptr();
        let mut options = sys::glslang_spv_options_t {
            generate_debug_info: true,
            strip_debug_info: false,
            disable_optimizer: false,
            optimize_size: false,
            optimize_performance: false,
            disassemble: false,
            validate: true,
            emit_nonsemantic_shader_debug_info: false,
            emit_nonsemantic_shader_debug_source: false,
            compile_only: false,
            optimize_allow_expanded_id_bound: false,
            compiler_signature: std::ptr::null(),
            command_line_arguments: std::ptr::null(),
            current_working_directory: std::ptr::null(),
        };
        // SAFETY: a live, linked program; the stage is the one its shader was made for; the
        // options struct is the layout this (16.x) library reads.
        unsafe { sys::glslang_program_SPIRV_generate_with_options(raw, stage, &mut options) };
        // SAFETY: a live program; the size is in words.
        let size = unsafe { sys::glslang_program_SPIRV_get_size(raw) };
        let mut words = vec![0u32; size];
        // SAFETY: `words` has exactly `size` words, which is what SPIRV_get copies.
        unsafe { sys::glslang_program_SPIRV_get(raw, words.as_mut_ptr()) };
        // SAFETY: a live program; the messages are copied at once.
        log.push_str(&copy_log(unsafe {
            sys::glslang_program_SPIRV_get_messages(raw)
        }));
        words
    }
}

impl Drop for Program<'_> {
    fn drop(&mut self) {
        // SAFETY: created by glslang_program_create, deleted once, before its shader.
        unsafe { sys::glslang_program_delete(self.raw.as_ptr()) }
    }
}

fn stage(stage: Stage) -> sys::glslang_stage_t {
    match stage {
        Stage::Vertex => sys::glslang_stage_t::Vertex,
        Stage::Fragment => sys::glslang_stage_t::Fragment,
        Stage::Compute => sys::glslang_stage_t::Compute,
    }
}

/// The messages bits for a job: what `glslangValidator` uses for the same reading
/// (`-V` adds SPIR-V and Vulkan rules, `-D` reads HLSL).
fn messages(job: &Job) -> sys::glslang_messages_t {
    let mut messages = sys::glslang_messages_t::DEFAULT;
    if job.client == Client::Vulkan {
        messages |= sys::glslang_messages_t::SPV_RULES | sys::glslang_messages_t::VULKAN_RULES;
    }
    if job.dialect == Dialect::Hlsl {
        messages |= sys::glslang_messages_t::READ_HLSL;
    }
    messages
}

/// The stack glslang runs on. Its tree walks recurse once per operand of a long expression:
/// on an 8 MiB main thread, `c = x+x+...+x` with 20 000 terms (a 40 KB shader) overflows the
/// stack and the process dies of SIGSEGV (found by fuzzing; `glslangValidator` itself
/// crashes the same way). 256 MiB (reserved address space, touched only as used) moves that
/// limit far beyond any real shader; [`Isolation::Worker`](super::Isolation::Worker) survives
/// the rest.
pub const STACK_BYTES: usize = 256 << 20;

/// Runs one job in this process, on a thread of its own with a `stack_bytes` stack. A text
/// with a NUL byte is refused (the caller checks first: C strings end there).
pub(super) fn run(job: &Job, stack_bytes: usize) -> Outcome {
    let outcome = std::thread::scope(|scope| {
        std::thread::Builder::new()
            .name("halfway-glslang".into())
            .stack_size(stack_bytes)
            .spawn_scoped(scope, || run_here(job))
            .map(|thread| thread.join())
    });
    match outcome {
        Ok(Ok(outcome)) => outcome,
        Ok(Err(_)) => Outcome {
            ok: false,
            log: "ERROR: internal error: the glslang thread panicked\n".into(),
            words: Vec::new(),
        },
        Err(error) => Outcome {
            ok: false,
            log: format!("ERROR: cannot start a thread for glslang: {error}\n"),
            words: Vec::new(),
        },
    }
}

fn run_here(job: &Job) -> Outcome {
    let (Ok(text), Ok(preamble)) = (
        CString::new(job.text.as_str()),
        CString::new(job.preamble.as_str()),
    ) else {
        return Outcome {
            ok: false,
            log: "ERROR: the source or a define holds a NUL byte\n".into(),
            words: Vec::new(),
        };
    };
    let entry = match job.entry.as_deref().map(CString::new) {
        Some(Ok(entry)) => Some(entry),
        Some(Err(_)) => {
            return Outcome {
                ok: false,
                log: "ERROR: the entry point name holds a NUL byte\n".into(),
                words: Vec::new(),
            }
        }
        None => None,
    };
    let vulkan = job.client == Client::Vulkan;
    let messages = messages(job);
    let input = sys::glslang_input_t {
        language: match job.dialect {
            Dialect::Glsl => sys::glslang_source_t::GLSL,
            Dialect::Hlsl => sys::glslang_source_t::HLSL,
        },
        stage: stage(job.stage),
        client: if vulkan {
            sys::glslang_client_t::Vulkan
        } else {
            sys::glslang_client_t::None
        },
        // Ignored with no client.
        client_version: sys::glslang_target_client_version_t::Vulkan1_0,
        target_language: if vulkan {
            sys::glslang_target_language_t::SPIRV
        } else {
            sys::glslang_target_language_t::None
        },
        target_language_version: sys::glslang_target_language_version_t::SPIRV1_0,
        code: text.as_ptr(),
        default_version: job.default_version,
        default_profile: if job.default_es {
            sys::glslang_profile_t::ES
        } else {
            sys::glslang_profile_t::None
        },
        force_default_version_and_profile: 0,
        forward_compatible: 0,
        messages,
        // Set by `Shader::create`, which keeps the resource alive.
        resource: std::ptr::null(),
        // 16.x only; 12.0.0 never reads past `resource`.
        callbacks: sys::glsl_include_callbacks_t {
            include_system: None,
            include_local: None,
            free_include_result: None,
        },
        callbacks_ctx: std::ptr::null_mut(),
    };

    let session = Session::new();
    let mut log = String::new();
    let failed = |log: String| Outcome {
        ok: false,
        log,
        words: Vec::new(),
    };
    let Some(mut shader) = Shader::create(&session, input, &text, resource(job.appendix_a)) else {
        return failed("ERROR: glslang could not create a shader\n".into());
    };
    if !preamble.is_empty() {
        shader.set_preamble(preamble);
    }
    if let Some(entry) = &entry {
        shader.set_entry_point(entry);
    }
    if job.dialect == Dialect::Hlsl {
        shader.shift_hlsl_bindings();
    }
    if !shader.preprocess_and_parse(&mut log) {
        return failed(log);
    }
    let Some((program, linked)) = Program::link(&mut shader, messages.0, &mut log) else {
        return failed(log + "ERROR: glslang could not create a program\n");
    };
    if !linked {
        return failed(log);
    }
    // HLSL: apply the register shifts (glslang's I/O mapper; GLSL's bindings are explicit).
    if job.dialect == Dialect::Hlsl && !program.map_io(&mut log) {
        return failed(log + "ERROR: " + super::diagnostics::IO_MAPPER_FAILED + "\n");
    }
    let words = if job.spirv {
        program.spirv(stage(job.stage), &mut log)
    } else {
        Vec::new()
    };
    if job.spirv && words.is_empty() {
        return failed(log + "ERROR: glslang generated no SPIR-V\n");
    }
    drop(program);
    drop(shader);
    drop(session);
    Outcome {
        ok: true,
        log,
        words,
    }
}
