//! What the subcommands share: reading inputs, the front-end options every reading command
//! takes, and printing diagnostics.

use std::io::{IsTerminal, Read, Write};
use std::path::Path;

use halfway::{Diagnostics, FrontOptions, InputLanguage, Source, Stage, Via};

// Front-end options common to `translate`, `validate` and `emit`: a plain comment, since with
// `#[command(defer)]` (main.rs) a doc comment here would become their `--help` summary.
#[derive(clap::Args, Clone, Debug)]
pub struct FrontArgs {
    /// The stage, where the file name does not tell it (`.glsl`, `.hlsl`, stdin).
    #[arg(long, value_parser = parse_stage)]
    pub stage: Option<Stage>,
    /// Entry point: required for HLSL; picks one of several in WGSL or SPIR-V.
    #[arg(long)]
    pub entry: Option<String>,
    /// Preprocessor definition, NAME or NAME=VALUE (GLSL and HLSL).
    #[arg(short = 'D', value_name = "NAME[=VALUE]", value_parser = parse_define)]
    pub define: Vec<(String, String)>,
    /// Which front end reads GLSL: naga (fast, default) or glslang (glslang → SPIR-V → naga).
    #[arg(long, value_enum, default_value_t = ViaArg::Naga)]
    pub via: ViaArg,
    /// Input language, where the extension does not tell it (HLSL in a `.frag` file, stdin):
    /// glsl (dialect from #version), hlsl, wgsl or spv.
    #[arg(long, value_parser = parse_language)]
    pub lang: Option<InputLanguage>,
}

#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum ViaArg {
    Naga,
    Glslang,
}

impl FrontArgs {
    pub fn options(&self, reference_check: bool) -> FrontOptions {
        let mut options = FrontOptions::new()
            .via(match self.via {
                ViaArg::Naga => Via::Naga,
                ViaArg::Glslang => Via::Glslang,
            })
            .reference_check(reference_check);
        options.stage = self.stage;
        options.entry = self.entry.clone();
        options.defines = self.define.clone();
        options.language = self.lang;
        options.glslang_isolation(glslang_worker())
    }
}

/// glslang is C++ and may crash on odd input: the CLI runs it in a child process (this
/// executable, re-run as a worker), so that a crash is reported, not suffered.
pub fn glslang_worker() -> halfway::glslang::Isolation {
    match std::env::current_exe() {
        Ok(exe) => halfway::glslang::Isolation::Worker(exe),
        Err(_) => halfway::glslang::Isolation::InProcess,
    }
}

fn parse_stage(text: &str) -> Result<Stage, String> {
    match text {
        "vert" | "vertex" => Ok(Stage::Vertex),
        "frag" | "fragment" | "pixel" => Ok(Stage::Fragment),
        "comp" | "compute" => Ok(Stage::Compute),
        _ => Err("expected vert, frag or comp".into()),
    }
}

fn parse_language(text: &str) -> Result<InputLanguage, String> {
    InputLanguage::parse(text).ok_or_else(|| "expected glsl, hlsl, wgsl or spv".into())
}

fn parse_define(text: &str) -> Result<(String, String), String> {
    let (name, value) = text.split_once('=').unwrap_or((text, "1"));
    if name.is_empty() {
        return Err("a definition needs a name: -D NAME or -D NAME=VALUE".into());
    }
    Ok((name.to_owned(), value.to_owned()))
}

/// The `--max-input-size` in force (set once by `main`, before any input is read).
static MAX_INPUT_SIZE: std::sync::OnceLock<u64> = std::sync::OnceLock::new();

/// The default `--max-input-size`: 64 MiB, some thirty times the largest shader of the
/// benchmarks (80,000 statements in one function).
pub const DEFAULT_MAX_INPUT_SIZE: u64 = 64 << 20;

pub fn set_max_input_size(bytes: u64) {
    let _ = MAX_INPUT_SIZE.set(bytes);
}

/// `SIZE` of `--max-input-size`: bytes, or a number with a K, M or G suffix (powers of 1024).
pub fn parse_size(text: &str) -> Result<u64, String> {
    let (digits, shift) = match text.char_indices().last() {
        Some((i, 'K' | 'k')) => (&text[..i], 10),
        Some((i, 'M' | 'm')) => (&text[..i], 20),
        Some((i, 'G' | 'g')) => (&text[..i], 30),
        _ => (text, 0),
    };
    let value: u64 = digits
        .parse()
        .map_err(|_| "expected a number of bytes, e.g. 1048576, 512K, 64M or 1G".to_owned())?;
    value
        .checked_mul(1 << shift)
        .ok_or_else(|| "the size is too large".to_owned())
}

/// Reads `path` (`-` is stdin) into a [`Source`], at most `--max-input-size` bytes of it. A
/// failure is reported and gives exit 1.
pub fn read_source(path: &str) -> Result<Source, i32> {
    let limit = *MAX_INPUT_SIZE.get().unwrap_or(&DEFAULT_MAX_INPUT_SIZE);
    let name = if path == "-" { "<stdin>" } else { path };
    let read = if path == "-" {
        read_at_most(std::io::stdin().lock(), limit)
    } else {
        std::fs::File::open(path).and_then(|file| read_at_most(file, limit))
    };
    match read {
        Ok(Some(bytes)) => Ok(Source::new(name, bytes)),
        Ok(None) => {
            eprintln!(
                "{name}: error: the input is larger than {limit} bytes, the most halfway reads\n  = note: pass --max-input-size SIZE (e.g. 256M) to read a larger file"
            );
            Err(1)
        }
        Err(e) if path == "-" => {
            eprintln!("<stdin>: error: cannot read standard input: {e}");
            Err(1)
        }
        Err(e) => {
            eprintln!("{path}: error: cannot read the file: {e}");
            Err(1)
        }
    }
}

/// All of `reader` if it holds at most `limit` bytes; `None` (after reading one byte more)
/// if it holds more, so that an endless reader ends.
fn read_at_most(reader: impl Read, limit: u64) -> std::io::Result<Option<Vec<u8>>> {
    let mut bytes = Vec::new();
    reader
        .take(limit.saturating_add(1))
        .read_to_end(&mut bytes)?;
    Ok((bytes.len() as u64 <= limit).then_some(bytes))
}

/// Prints diagnostics about `source` to stderr, in colour on a terminal.
pub fn report(source: &Source, diagnostics: &Diagnostics) {
    let color = std::io::stderr().is_terminal() && std::env::var_os("NO_COLOR").is_none();
    eprint!("{}", diagnostics.render(&source.display_text(), color));
}

/// Writes `bytes` to `path` (`-` is stdout). A failure is reported and gives exit 1.
pub fn write_output(path: &str, bytes: &[u8]) -> Result<(), i32> {
    let result = if path == "-" {
        let mut stdout = std::io::stdout().lock();
        stdout.write_all(bytes).and_then(|_| stdout.flush())
    } else {
        if let Some(parent) = Path::new(path)
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
        {
            if let Err(e) = std::fs::create_dir_all(parent) {
                eprintln!("{path}: error: cannot create the folder: {e}");
                return Err(1);
            }
        }
        replace_file(Path::new(path), bytes)
    };
    match result {
        Ok(()) => Ok(()),
        // The reader went away (`halfway shaders | head`): nothing is lost that anyone wanted.
        Err(e) if path == "-" && e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => {
            eprintln!("{path}: error: cannot write: {e}");
            Err(1)
        }
    }
}

/// Writes `bytes` as the new content of `path`. A plain file already there (a regular file
/// with one link: the usual case of `emit` or `translate` run again into the same place) is
/// removed first and written afresh: truncating it instead makes ext4 wait for the old
/// content's writeback: 47-160 ms for 40 files of `emit`'s size on the project's 2-core
/// machine while others built, against 1-10 ms for new files. A symbolic link, a file with
/// other hard links, a device or a pipe is written through, as before, so that what the user
/// pointed at gets the output.
///
/// Not a temporary file renamed over the old one: ext4 flushes on a rename over a file just as
/// on a truncation (105-134 ms for the same 40 files, against 3-7 ms removed first).
#[cfg(unix)]
fn replace_file(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    use std::os::unix::fs::MetadataExt;
    if let Ok(existing) = std::fs::symlink_metadata(path) {
        if existing.file_type().is_file()
            && existing.nlink() == 1
            && std::fs::remove_file(path).is_ok()
        {
            // The new file keeps the old one's permissions.
            std::fs::write(path, bytes)?;
            return std::fs::set_permissions(path, existing.permissions());
        }
    }
    std::fs::write(path, bytes)
}

/// Elsewhere, where a file's links cannot be counted here, every output is written through.
#[cfg(not(unix))]
fn replace_file(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    std::fs::write(path, bytes)
}

/// Prints `text` on stdout; see [`write_output`].
pub fn print(text: &str) -> Result<(), i32> {
    write_output("-", text.as_bytes())
}

/// The defines of `--variant NAME` for a single shader (`translate`, `emit`): the variant's
/// forms in the canonical shaders, for the canonical scene's shininess. The choices that live
/// in the host (`phong`'s `mode` uniform, `gouraud`'s program, the tessellation, `srgb`'s
/// attachment) change no shader text but the forms they imply. An unknown name is reported
/// and gives exit 1.
pub fn variant_defines(name: &str) -> Result<Vec<(String, String)>, i32> {
    let shininess = halfway_run::scene::Material::default().shininess;
    halfway::variant::Variant::parse(name)
        .and_then(|v| v.defines_only("`translate` and `emit`").map(|()| v))
        .and_then(|v| v.defines(v.exponent(shininess)))
        .map_err(|e| {
            eprintln!("error: {e}");
            1
        })
}

/// Reads a scene file (TOML); the error is rendered as `path:line:col: error:` with the
/// excerpt.
pub fn scene_file(path: &Path) -> Result<halfway_run::scene::Scene, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("{}: error: cannot read the scene: {e}", path.display()))?;
    let name = path.display().to_string();
    halfway_run::scene::Scene::from_toml(&name, &text).map_err(|d| d.render(&text, false))
}

/// The end of an instrument's run (`bench`, `stress`): its files into `--out`, all or none,
/// then its JSON (`--json`) or Markdown on stdout.
pub fn finish_report<N: AsRef<str>>(
    out: Option<&Path>,
    files: impl FnOnce() -> Result<Vec<(N, Vec<u8>)>, String>,
    text: Result<String, String>,
) -> i32 {
    if let Some(dir) = out {
        if let Err(message) = files().and_then(|f| halfway_run::report_files::write_all(dir, &f)) {
            eprintln!("error: {message}");
            return 1;
        }
    }
    match text {
        Ok(text) => print(&text).err().unwrap_or(0),
        Err(message) => {
            eprintln!("error: {message}");
            1
        }
    }
}

/// Every `--spv NAME=VERT.spv,FRAG.spv` of `bench` and `tune`.
pub fn external_programs(texts: &[String]) -> Result<Vec<halfway_run::bench::External>, String> {
    texts.iter().map(|t| external_program(t)).collect()
}

/// `NAME=VERT.spv,FRAG.spv` (`--spv` of `bench` and `tune`), both files read.
fn external_program(text: &str) -> Result<halfway_run::bench::External, String> {
    let usage = || format!("error: --spv `{text}`: expected NAME=VERT.spv,FRAG.spv");
    let (name, files) = text.split_once('=').ok_or_else(usage)?;
    let (vertex, fragment) = files.split_once(',').ok_or_else(usage)?;
    if name.trim().is_empty() {
        return Err(usage());
    }
    let read = |path: &str| {
        std::fs::read(path)
            .map(|bytes| halfway::Source::new(path, bytes))
            .map_err(|e| format!("{path}: error: cannot read the file: {e}"))
    };
    Ok(halfway_run::bench::External {
        name: name.trim().to_owned(),
        vertex: read(vertex.trim())?,
        fragment: read(fragment.trim())?,
    })
}

/// Reads a feed file (`--feed`, alias `--uniforms`); a malformed one is the located error,
/// rendered, as the message. `strict` makes a uniform left at GL's initial 0 an error.
pub fn feed_file(path: &Path, strict: bool) -> Result<halfway_run::feed::FeedFile, String> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("{name}: error: cannot read the feed file: {e}"))?;
    let feed =
        halfway_run::feed::FeedFile::from_toml(&name, &text).map_err(|d| d.render(&text, false))?;
    Ok(halfway_run::feed::FeedFile { strict, ..feed })
}

/// Prints diagnostics (the feed's notes and warnings, an error's located messages) on
/// stderr, each with an excerpt of the file it names, read again from disk.
pub fn print_diagnostics(diagnostics: &[halfway::Diagnostic]) {
    for d in diagnostics {
        let text = std::fs::read_to_string(&d.file).unwrap_or_default();
        eprint!("{}", d.render(&text, false));
    }
}
