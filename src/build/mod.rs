//! halfway as a build-script dependency: shaders found by glob, translated at build time,
//! written into `OUT_DIR` with one generated Rust module to `include!`.
//!
//! Needs no feature beyond the readers and writers it uses: the example below, GLSL in and
//! SPIR-V and WGSL out, compiles with `default-features = false, features = ["wgsl",
//! "glsl-in"]` (naga without its other writers and its SPIR-V reader; the crate's features).
//! One call in a `build.rs`:
//!
//! ```no_run
//! use halfway::Target;
//!
//! halfway::build::Shaders::new()
//!     .glob("shaders/*.vert")
//!     .glob("shaders/*.frag")
//!     .targets([Target::SpirV, Target::Wgsl])
//!     .compile()
//!     .ok(); // every error is already logged for cargo, which fails the build
//! ```
//!
//! and in the crate:
//!
//! ```ignore
//! include!(concat!(env!("OUT_DIR"), "/halfway_shaders.rs"));
//!
//! let mut uniforms = blinn_phong::Uniforms::zeroed(); // bytemuck::Zeroable
//! uniforms.light_pos = [1.0, 1.0, 1.0];
//! let words: &[u32] = blinn_phong::frag::SPIRV;
//! ```
//!
//! What it does, and why:
//! - A `.vert` and a `.frag` with the same file stem in one folder are lowered together
//!   ([`crate::parse_pair`]), so that their varyings and their uniform block match; every
//!   other file is read alone ([`crate::parse`]).
//! - `cargo::rerun-if-changed` for every file read and for the folder each glob starts in
//!   (so that a new file is picked up). Printing any such line tells cargo to rerun the
//!   build script for the listed paths only: a `build.rs` that reads other files must list
//!   them too.
//! - Every diagnostic of every file, rendered like the CLI (`path:line:col: error:`, the
//!   excerpt, the notes; paths relative to the manifest), goes out as `cargo::error=` lines,
//!   so `cargo build` shows them all and fails.
//! - The generated module ([`rust`]) holds per shader the SPIR-V as `&[u32]` (aligned by its
//!   type), the text targets, the location and binding constants, and per uniform block a
//!   `#[repr(C)]` struct in the interface map's layout ([`layout`]): `bytemuck::Pod` with
//!   explicit padding, checked by `const` assertions of `offset_of!` against the map. The
//!   crate that includes it depends on `bytemuck` with its `derive` feature.

mod cargo;
mod choices;
mod jobs;
pub mod layout;
pub mod rust;

use std::path::{Path, PathBuf};

use crate::source::Stage;
use crate::translate::Target;

/// The file name of the generated module in `OUT_DIR`.
pub const MODULE_FILE: &str = "halfway_shaders.rs";

/// What to compile and how: the builder a `build.rs` calls.
#[derive(Clone, Debug)]
pub struct Shaders {
    patterns: Vec<String>,
    targets: Vec<Target>,
    entry_points: Vec<EntryPoint>,
    defines: Vec<(String, String)>,
    variant: Option<String>,
    tuned: Option<(String, u32)>,
    scene: Option<String>,
    parallel: bool,
}

/// One entry point to compile from one file: needed for HLSL (and for `.glsl` files, whose
/// name does not tell the stage); for WGSL and SPIR-V it picks one of several.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EntryPoint {
    /// The file as matched, relative to the manifest (`shaders/blinn_phong.hlsl`).
    pub file: String,
    /// The stage of the entry point.
    pub stage: Stage,
    /// The entry point's name in the source.
    pub name: String,
}

impl Default for Shaders {
    fn default() -> Self {
        Shaders::new()
    }
}

impl Shaders {
    /// No shaders yet; SPIR-V only; shaders compiled in parallel.
    pub fn new() -> Self {
        Shaders {
            patterns: Vec::new(),
            targets: vec![Target::SpirV],
            entry_points: Vec::new(),
            defines: Vec::new(),
            variant: None,
            tuned: None,
            scene: None,
            parallel: true,
        }
    }

    /// Adds the files a glob pattern (the `glob` crate's syntax: `*`, `?`, `[...]`, `**`)
    /// matches, relative to the manifest directory. A pattern that matches nothing is an
    /// error: a typo must not compile nothing. A plain path is a pattern too.
    pub fn glob(mut self, pattern: impl Into<String>) -> Self {
        self.patterns.push(pattern.into());
        self
    }

    /// The targets to write for every shader (default: SPIR-V only).
    pub fn targets(mut self, targets: impl IntoIterator<Item = Target>) -> Self {
        self.targets = targets.into_iter().collect();
        self
    }

    /// Compiles the entry point `name` of `stage` from `file` (as matched, relative to the
    /// manifest). A file with entry points listed is compiled once per entry point.
    pub fn entry_point(
        mut self,
        file: impl Into<String>,
        stage: Stage,
        name: impl Into<String>,
    ) -> Self {
        self.entry_points.push(EntryPoint {
            file: file.into(),
            stage,
            name: name.into(),
        });
        self
    }

    /// Adds a `NAME=VALUE` preprocessor definition for every GLSL and HLSL source.
    pub fn define(mut self, name: impl Into<String>, value: impl Into<String>) -> Self {
        self.defines.push((name.into(), value.into()));
        self
    }

    /// Compiles a variant of the canonical shaders (`halfway variants` lists them; choices
    /// joined by `+`, as `--variant` takes them): the canonical shaders among the files
    /// (known by their file name and text, [`crate::shaders::identify`]) take the forms its
    /// `HALFWAY_*` defines choose into their text, and any other source gets the defines.
    /// Only choices made in the shader source are accepted: `phong`, `gouraud` and
    /// the tessellations are the host's (a uniform, a program, a mesh), and are refused
    /// rather than compiled to the same files. `srgb` leaves the gamma to an sRGB attachment
    /// the host must use. The number of squarings of `squaring` follows the scene's
    /// `shininess` constant when [`Shaders::scene`] fixes it, else the canonical 16.
    pub fn variant(mut self, name: impl Into<String>) -> Self {
        self.variant = Some(name.into());
        self
    }

    /// Compiles the variant that `halfway tune --budget B -o DIR` chose for `budget_lsb`, read
    /// from its report (`DIR/tune.json`, relative to the manifest), as [`Shaders::variant`]
    /// would compile it. A build script must not time a GPU, so the tuning is a cached report:
    /// made by `halfway tune` on the device the shaders are for, committed beside them, and
    /// watched (a new report reruns the build script). A report made for another budget is an
    /// error, as is a specialised winner without [`Shaders::scene`] (give the scene it was
    /// tuned on) and a call beside [`Shaders::variant`].
    pub fn tune(mut self, report: impl Into<String>, budget_lsb: u32) -> Self {
        self.tuned = Some((report.into(), budget_lsb));
        self
    }

    /// Specialises every shader to a scene file (TOML, relative to the manifest): its
    /// `[constants]` table fixes uniforms (by their interface-map names) and `override`s
    /// (by name or constant_id) as `halfway specialize --scene` does, so the folded members
    /// leave the uniform blocks and their structs. A name no compiled shader has is an
    /// error located in the file; the file is watched like the shaders. Reading TOML needs
    /// halfway's `build-scene` feature (on with `render`), which a naga-only build leaves
    /// out unless asked: `features = ["build-scene"]`.
    pub fn scene(mut self, path: impl Into<String>) -> Self {
        self.scene = Some(path.into());
        self
    }

    /// Compiles independent shaders on several threads (default) or on one.
    pub fn parallel(mut self, parallel: bool) -> Self {
        self.parallel = parallel;
        self
    }

    /// The build-script call: reads `CARGO_MANIFEST_DIR` and `OUT_DIR`, compiles, prints
    /// `cargo::rerun-if-changed` for every path it watched and, on failure, every diagnostic
    /// as `cargo::error=` lines (cargo then fails the build). The `Err` says how many errors
    /// there were and repeats them; returning it from `main` works too, but makes cargo
    /// repeat the output.
    pub fn compile(self) -> Result<Compiled, Failed> {
        let env = |name: &str| {
            std::env::var_os(name)
                .map(PathBuf::from)
                .ok_or_else(|| Failed {
                    errors: vec![format!(
                        "halfway::build: `{name}` is not set: call `compile` from a build script"
                    )],
                    watch: Vec::new(),
                })
        };
        let result = self.compile_into(&env("CARGO_MANIFEST_DIR")?, &env("OUT_DIR")?);
        match &result {
            Ok(compiled) => print!("{}", cargo::rerun_lines(&compiled.watch)),
            Err(failed) => print!(
                "{}{}",
                cargo::rerun_lines(&failed.watch),
                failed.cargo_errors()
            ),
        }
        result
    }

    /// [`Shaders::compile`] without the environment and without printing: globs are read
    /// relative to `manifest_dir`, outputs go into `out_dir`.
    pub fn compile_into(self, manifest_dir: &Path, out_dir: &Path) -> Result<Compiled, Failed> {
        let found = jobs::find(manifest_dir, &self.patterns, &self.entry_points);
        let mut watch = found.watch;
        let mut errors = found.errors;
        let found_errors = errors.len();
        let scene = self.scene.as_deref().and_then(|path| {
            watch.push(manifest_dir.join(path));
            choices::scene(manifest_dir, path)
                .map_err(|e| errors.push(e))
                .ok()
        });
        let mut defines = self.defines.clone();
        let tuned = self.tuned.as_ref().and_then(|(path, budget)| {
            watch.push(manifest_dir.join(path));
            let chosen = match &self.variant {
                Some(v) => Err(format!(
                    "error: `tune` and `variant` (`{v}`) both choose the variant: keep one\n"
                )),
                None => choices::tuned_variant(manifest_dir, path, *budget, scene.is_some()),
            };
            chosen.map_err(|e| errors.push(e)).ok()
        });
        if let Some(name) = self.variant.as_ref().or(tuned.as_ref()) {
            match choices::variant_defines(name, scene.as_ref()) {
                Ok(d) => defines.extend(d),
                Err(e) => errors.push(e),
            }
        }
        let mut compiled = Vec::new();
        // A bad variant or scene would change every output: the jobs wait for a fix.
        if errors.len() == found_errors {
            let settings = jobs::Settings {
                defines: &defines,
                targets: &self.targets,
                scene: scene.as_ref(),
            };
            for result in jobs::run(&found.jobs, &settings, self.parallel) {
                match result {
                    Ok(units) => compiled.push(units),
                    Err(rendered) => errors.extend(rendered),
                }
            }
            if let Some(scene) = scene.as_ref().filter(|_| errors.is_empty()) {
                errors.extend(jobs::unused_constants(scene, &compiled));
            }
        }
        watch.sort();
        watch.dedup();
        if !errors.is_empty() {
            return Err(Failed { errors, watch });
        }
        let written =
            rust::write_all(out_dir, &compiled, &self.targets).map_err(|errors| Failed {
                errors,
                watch: watch.clone(),
            })?;
        Ok(Compiled {
            module: written.module,
            outputs: written.outputs,
            watch,
        })
    }
}

/// What a successful [`Shaders::compile`] wrote.
#[derive(Clone, Debug)]
pub struct Compiled {
    /// The generated Rust module (`OUT_DIR/halfway_shaders.rs`).
    pub module: PathBuf,
    /// Every output file, one per shader and target.
    pub outputs: Vec<PathBuf>,
    /// The files and folders cargo reruns the build script for.
    pub watch: Vec<PathBuf>,
}

/// A failed [`Shaders::compile`]: every error of every file, rendered. Nothing was written.
#[derive(Clone, Debug)]
pub struct Failed {
    /// One rendered diagnostic each (`path:line:col: error: ...`, the excerpt, the notes).
    pub errors: Vec<String>,
    /// The files and folders cargo reruns the build script for (so that a fix is seen).
    pub watch: Vec<PathBuf>,
}

impl Failed {
    /// The errors as cargo's `cargo::error=` lines, one per line of each rendered error.
    pub fn cargo_errors(&self) -> String {
        cargo::error_lines(&self.errors)
    }
}

impl std::fmt::Display for Failed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for error in &self.errors {
            f.write_str(error)?;
        }
        write!(
            f,
            "halfway::build: {} error(s); no shader was written",
            self.errors.len()
        )
    }
}

impl std::error::Error for Failed {}
