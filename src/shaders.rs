//! The canonical shaders, embedded so that the binary works without a checkout, and the
//! variants' forms (`shaders/variants/`), which [`Canonical::with_defines`] writes into them.

use crate::diagnostic::Diagnostic;
use crate::source::Source;
use crate::variant::forms;

/// One canonical shader file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Canonical {
    /// File name in `shaders/`.
    pub name: &'static str,
    /// The shader's source text.
    pub text: &'static str,
}

impl Canonical {
    /// The name diagnostics use: `shaders/NAME`.
    pub fn path(&self) -> String {
        format!("shaders/{}", self.name)
    }

    /// The shader as a [`crate::Source`], to translate like a user's file.
    pub fn source(&self) -> crate::Source {
        crate::Source::new(self.path(), self.text)
    }

    /// This shader as the variant whose defines are `defines` writes it, and the defines left
    /// for the preprocessor. The GLSL shaders that light ([`LIGHTING`]) take the forms the
    /// `HALFWAY_*` defines choose written into their text (`crate::variant`: a variant's
    /// source half), the text as it is where they choose none; the other GLSL shaders have no
    /// forms to take. Either way the form defines are used up (the text says them), and the
    /// others go on. The HLSL file tests `HALFWAY_STABLE` itself and takes every define.
    pub fn with_defines(
        &self,
        defines: &[(String, String)],
    ) -> Result<(Source, Vec<(String, String)>), Diagnostic> {
        if self.name.ends_with(".hlsl") {
            return Ok((self.source(), defines.to_vec()));
        }
        let source = match forms::write(self.name, self.text, defines)? {
            Some(text) => Source::new(self.path(), text),
            None => self.source(),
        };
        Ok((source, forms::preprocessor_defines(defines)))
    }
}

macro_rules! canonical {
    ($($name:literal),* $(,)?) => {
        /// Every canonical shader, in `shaders/`.
        pub const ALL: &[Canonical] = &[$(Canonical { name: $name, text: include_str!(concat!("../shaders/", $name)) }),*];
    };
}

canonical!(
    "blinn_phong.vert",
    "blinn_phong.frag",
    "blinn_phong_gouraud.vert",
    "blinn_phong_gouraud.frag",
    "blinn_phong.hlsl",
);

/// `NAME=VALUE` definitions, in order (as `FrontOptions::defines` holds them).
type Defines = Vec<(String, String)>;

/// The canonical shaders that light, into which the variants write their forms; the others
/// pass positions and colours on.
pub const LIGHTING: &[&str] = &["blinn_phong.frag", "blinn_phong_gouraud.vert"];

macro_rules! forms {
    ($($name:literal),* $(,)?) => {
        /// The variants' forms: (path in `shaders/variants/`, text).
        const FORMS: &[(&str, &str)] = &[$(($name, include_str!(concat!("../shaders/variants/", $name)))),*];
    };
}

forms!(
    "specular_power/pow.glsl",
    "specular_power/exp2.glsl",
    "specular_power/schlick.glsl",
    "specular_power/squaring.glsl",
    "specular_power/powi.glsl",
    "normalize/normalize.glsl",
    "normalize/rsqrt.glsl",
    "normalize/no_renorm.glsl",
    "robustness/naive.glsl",
    "robustness/stable.glsl",
    "gamma/pow.glsl",
    "gamma/gamma_sqrt.glsl",
    "gamma/gamma_fit.glsl",
    "gamma/srgb.glsl",
    "flat.glsl",
);

/// The form at `path` in `shaders/variants/`.
pub(crate) fn form(path: &str) -> Option<&'static str> {
    FORMS
        .iter()
        .find(|(p, _)| *p == path)
        .map(|(_, text)| *text)
}

/// The canonical HLSL file's entry points and their stages.
pub const HLSL_ENTRY_POINTS: &[(&str, crate::Stage)] = &[
    ("VSMain", crate::Stage::Vertex),
    ("PSMain", crate::Stage::Fragment),
];

/// The vertex/fragment pairs that form the canonical programs: (program name, vertex, fragment).
pub const PROGRAMS: &[(&str, &str, &str)] = &[
    ("blinn_phong", "blinn_phong.vert", "blinn_phong.frag"),
    (
        "blinn_phong_gouraud",
        "blinn_phong_gouraud.vert",
        "blinn_phong_gouraud.frag",
    ),
];

/// The canonical shader with this file name (or this name without its extension, where that
/// is unambiguous).
pub fn find(name: &str) -> Option<&'static Canonical> {
    let name = name.strip_prefix("shaders/").unwrap_or(name);
    ALL.iter().find(|c| c.name == name)
}

/// The canonical shader `source` is: one with its file name (in any folder) and its text
/// (line ends aside), as `halfway translate shaders/blinn_phong.frag` or a build script's
/// copy reads it.
pub fn identify(source: &Source) -> Option<&'static Canonical> {
    let file = std::path::Path::new(&source.name).file_name()?.to_str()?;
    let canonical = ALL.iter().find(|c| c.name == file)?;
    let text = std::str::from_utf8(&source.bytes).ok()?;
    (text.replace("\r\n", "\n") == canonical.text).then_some(canonical)
}

/// `source` as the variant whose defines are `defines` writes it, and the defines left for
/// the preprocessor: a canonical shader ([`identify`]) as [`Canonical::with_defines`] writes
/// it (under the source's own name); any other source as it is, with every define (its text
/// may test them).
pub fn with_defines(
    source: &Source,
    defines: &[(String, String)],
) -> Result<(Source, Vec<(String, String)>), Diagnostic> {
    match identify(source) {
        Some(canonical) => {
            let (written, defines) = canonical.with_defines(defines)?;
            Ok((Source::new(source.name.clone(), written.bytes), defines))
        }
        None => Ok((source.clone(), defines.to_vec())),
    }
}

/// [`with_defines`] for a vertex/fragment pair read together: one set of defines for both,
/// every define unless both stages are canonical (a canonical text says the forms it took,
/// and a preprocessor accepts the same `#define` twice).
pub fn pair_with_defines(
    vert: &Source,
    frag: &Source,
    defines: &[(String, String)],
) -> Result<(Source, Source, Defines), Diagnostic> {
    let both = identify(vert).is_some() && identify(frag).is_some();
    let (vert, others) = with_defines(vert, defines)?;
    let (frag, _) = with_defines(frag, defines)?;
    Ok((vert, frag, if both { others } else { defines.to_vec() }))
}
