//! The canonical shaders, embedded so that the binary works without a checkout.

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
