//! The source half of a variant: its forms, written into the canonical text.
//!
//! The canonical shaders that light (`shaders::LIGHTING`) are plain GLSL that call `normalize`
//! and `pow`. A variant's `HALFWAY_*` defines ([`super::Variant::defines`]) choose other forms
//! of those calls and of a few statements, each form written once, in a file of its own under
//! `shaders/variants/` (one folder per axis). A variant's text is the canonical text with
//! three changes, and with none where no define chooses a form:
//!
//! - every `normalize` and `pow` of `main` becomes the hook that names its role ([`SEAMS`]);
//! - before `main` come the variant's defines as `#define` lines and one form per axis, the
//!   chosen one or the canonical one, which define the hooks as macros (so the code the
//!   preprocessor expands is what the forms write, with no call in between, and the module
//!   is the one the forms describe);
//! - the statements a form writes anew replace the canonical ones (and the comment just
//!   above them), written in its file as `//@ in place of:`, the canonical lines as `//@`
//!   lines (`...` for any run of lines), `//@ write:`, its own lines, `//@ end`.
//!
//! The per-fragment and the Gouraud programs light with the same lines
//! (`tests/core/variants.rs` holds them equal), so the same forms go into both; a block of
//! lines only one program has (`no_renorm`'s interpolated normal, the floor's `main`) leaves
//! the other as it is.

use crate::diagnostic::Diagnostic;
use crate::front::check_define;
use crate::shaders;

/// The axes of the forms, in the order their files are written: a form may use what the
/// forms before it define (the guarded power the specular power, for instance).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Axis {
    SpecularPower,
    Normalize,
    Robustness,
    /// `HALFWAY_FP16_SAFE`: sizes `stable`'s floors and bounds; no file of its own.
    Fp16Sizing,
    Gamma,
    /// The benchmark's floor.
    Floor,
}

const AXES: [Axis; 6] = [
    Axis::SpecularPower,
    Axis::Normalize,
    Axis::Robustness,
    Axis::Fp16Sizing,
    Axis::Gamma,
    Axis::Floor,
];

/// A form off the canonical one: the define that chooses it, and its files in
/// `shaders/variants/`, in the order they are written.
struct Form {
    define: &'static str,
    axis: Axis,
    files: &'static [&'static str],
}

const FORMS: &[Form] = &[
    Form {
        define: "HALFWAY_SPEC_EXP2",
        axis: Axis::SpecularPower,
        files: &["specular_power/exp2.glsl"],
    },
    Form {
        define: "HALFWAY_SPEC_SCHLICK",
        axis: Axis::SpecularPower,
        files: &["specular_power/schlick.glsl"],
    },
    Form {
        define: "HALFWAY_SPEC_SQUARINGS",
        axis: Axis::SpecularPower,
        files: &["specular_power/squaring.glsl"],
    },
    Form {
        define: "HALFWAY_SPEC_POWI",
        axis: Axis::SpecularPower,
        files: &["specular_power/powi.glsl"],
    },
    Form {
        define: "HALFWAY_NORM_RSQRT",
        axis: Axis::Normalize,
        files: &["normalize/rsqrt.glsl"],
    },
    Form {
        define: "HALFWAY_NO_RENORM",
        axis: Axis::Normalize,
        files: &["normalize/normalize.glsl", "normalize/no_renorm.glsl"],
    },
    Form {
        define: "HALFWAY_STABLE",
        axis: Axis::Robustness,
        files: &["robustness/stable.glsl"],
    },
    Form {
        define: "HALFWAY_FP16_SAFE",
        axis: Axis::Fp16Sizing,
        files: &[],
    },
    Form {
        define: "HALFWAY_GAMMA_SQRT",
        axis: Axis::Gamma,
        files: &["gamma/gamma_sqrt.glsl"],
    },
    Form {
        define: "HALFWAY_GAMMA_FIT",
        axis: Axis::Gamma,
        files: &["gamma/gamma_fit.glsl"],
    },
    Form {
        define: "HALFWAY_GAMMA_LINEAR",
        axis: Axis::Gamma,
        files: &["gamma/srgb.glsl"],
    },
    Form {
        define: "HALFWAY_FLAT",
        axis: Axis::Floor,
        files: &["flat.glsl"],
    },
];

/// The canonical form of each axis that has one: what the hooks say where no define chooses
/// another (the canonical calls again).
const CANONICAL_FORMS: &[(Axis, &str)] = &[
    (Axis::SpecularPower, "specular_power/pow.glsl"),
    (Axis::Normalize, "normalize/normalize.glsl"),
    (Axis::Robustness, "robustness/naive.glsl"),
    (Axis::Gamma, "gamma/pow.glsl"),
];

/// The seams: each call of the canonical `main` that a form replaces, and the hook it becomes.
/// In this order (the half vector's `normalize` before the others'); every `normalize` and
/// `pow` of a canonical `main` must be one of them.
pub(crate) const SEAMS: &[(&str, &str)] = &[
    (
        "normalize(lightDir + viewDir)",
        "HALF_UNIT(lightDir + viewDir)",
    ),
    ("normalize(", "UNIT("),
    (
        "pow(specAngle, shininess / 4.0)",
        "GUARDED_POWER(specAngle, shininess / 4.0)",
    ),
    (
        "pow(specAngle, shininess)",
        "HIGHLIGHT(specAngle, normal, halfDir, shininess)",
    ),
    (
        "pow(colorLinear, vec3(1.0 / screenGamma))",
        "ENCODE_GAMMA(colorLinear)",
    ),
];

fn is_form(name: &str) -> bool {
    FORMS.iter().any(|f| f.define == name)
}

/// The defines that choose no form, which go on to the preprocessor.
pub(crate) fn preprocessor_defines(defines: &[(String, String)]) -> Vec<(String, String)> {
    defines
        .iter()
        .filter(|(name, _)| !is_form(name))
        .cloned()
        .collect()
}

/// The files the form defines among `defines` choose, one form per axis, in the order they
/// are written; `None` where they choose none. `file` names the shader in errors.
fn files(
    file: &str,
    defines: &[(String, String)],
) -> Result<Option<Vec<&'static str>>, Diagnostic> {
    let mut chosen: Vec<&Form> = Vec::new();
    for (name, value) in defines {
        let Some(form) = FORMS.iter().find(|f| f.define == name) else {
            continue;
        };
        check_define(file, name, value)?;
        if let Some(other) = chosen.iter().find(|f| f.axis == form.axis) {
            if other.define == form.define {
                continue;
            }
            return Err(Diagnostic::error(
                file,
                format!(
                    "`{}` and `{name}` choose two forms of one axis: define one of them",
                    other.define
                ),
            ));
        }
        chosen.push(form);
    }
    if chosen.is_empty() {
        return Ok(None);
    }
    let has = |axis: Axis| chosen.iter().any(|f| f.axis == axis);
    if has(Axis::Fp16Sizing) && !has(Axis::Robustness) {
        return Err(Diagnostic::error(
            file,
            "`HALFWAY_FP16_SAFE` sizes `HALFWAY_STABLE`'s code for f16: define both",
        ));
    }
    if has(Axis::Robustness) && has(Axis::Normalize) {
        return Err(Diagnostic::error(
            file,
            "`HALFWAY_STABLE` brings its own zero-safe normalisation, which the normalisation \
             forms would replace: define one of them",
        ));
    }
    let mut files = Vec::new();
    for axis in AXES {
        match chosen.iter().find(|f| f.axis == axis) {
            Some(form) => files.extend(form.files),
            // `stable` defines the unit vectors itself.
            None if axis == Axis::Normalize && has(Axis::Robustness) => {}
            None => files.extend(
                CANONICAL_FORMS
                    .iter()
                    .filter(|(a, _)| *a == axis)
                    .map(|(_, f)| *f),
            ),
        }
    }
    Ok(Some(files))
}

/// One line of the variant's `main`: a canonical line (where the seams are hooked) or one a
/// form wrote.
struct Line<'a> {
    text: &'a str,
    canonical: bool,
}

/// A form file: the definitions written before `main`, and the blocks of lines it writes in
/// place of canonical ones.
struct FormText<'a> {
    definitions: Vec<&'a str>,
    blocks: Vec<Block<'a>>,
}

/// `//@ in place of:` `keys` `//@ write:` `lines` `//@ end`, opened on line `line` (from 0).
struct Block<'a> {
    line: usize,
    keys: Vec<&'a str>,
    lines: Vec<&'a str>,
}

fn form_error(path: &str, line: usize, message: &str) -> Diagnostic {
    Diagnostic::error(
        format!("shaders/variants/{path}"),
        format!(
            "line {}: {message} (the forms are halfway's own: this is a bug in them)",
            line + 1
        ),
    )
}

fn parse_form<'a>(path: &str, text: &'a str) -> Result<FormText<'a>, Diagnostic> {
    enum State<'a> {
        Definitions,
        Keys(Block<'a>),
        Lines(Block<'a>),
    }
    let mut form = FormText {
        definitions: Vec::new(),
        blocks: Vec::new(),
    };
    let mut state = State::Definitions;
    for (n, line) in text.lines().enumerate() {
        let directive = line.trim().strip_prefix("//@").map(str::trim);
        state = match (state, directive) {
            (State::Definitions, Some("in place of:")) => State::Keys(Block {
                line: n,
                keys: Vec::new(),
                lines: Vec::new(),
            }),
            (State::Definitions, Some(_)) => {
                return Err(form_error(
                    path,
                    n,
                    "a `//@` line outside `//@ in place of:`",
                ))
            }
            (State::Definitions, None) => {
                form.definitions.push(line);
                State::Definitions
            }
            (State::Keys(block), Some("write:")) => {
                if block.keys.first().is_none_or(|k| *k == "...") {
                    return Err(form_error(
                        path,
                        n,
                        "a block must start with a canonical line",
                    ));
                }
                State::Lines(block)
            }
            (State::Keys(mut block), Some(key)) => {
                block.keys.push(key);
                State::Keys(block)
            }
            (State::Keys(_), None) => {
                return Err(form_error(path, n, "a canonical line without `//@`"))
            }
            (State::Lines(block), Some("end")) => {
                form.blocks.push(block);
                State::Definitions
            }
            (State::Lines(_), Some(_)) => {
                return Err(form_error(path, n, "a `//@` line before `//@ end`"))
            }
            (State::Lines(mut block), None) => {
                block.lines.push(line);
                State::Lines(block)
            }
        };
    }
    if !matches!(state, State::Definitions) {
        return Err(form_error(path, text.lines().count(), "no `//@ end`"));
    }
    while form.definitions.last().is_some_and(|l| l.trim().is_empty()) {
        form.definitions.pop();
    }
    Ok(form)
}

/// Writes `block` in place of the canonical lines it names. `Ok(false)` where the file does
/// not have its first line (a block for the other program); an error where it has the first
/// and not the rest (the canonical text and the form no longer agree).
fn replace<'a>(
    path: &str,
    main: &mut Vec<Line<'a>>,
    block: &Block<'a>,
) -> Result<bool, Diagnostic> {
    let matches = |line: &Line, key: &str| line.canonical && line.text.trim() == key;
    let Some(start) = main.iter().position(|l| matches(l, block.keys[0])) else {
        return Ok(false);
    };
    let mut at = start;
    let mut keys = block.keys.iter().peekable();
    while let Some(key) = keys.next() {
        if *key == "..." {
            let next = keys.peek().copied();
            let found = next.and_then(|next| (at..main.len()).find(|&i| matches(&main[i], next)));
            at = found.ok_or_else(|| {
                form_error(
                    path,
                    block.line,
                    "a `...` not followed by a canonical line the shader has",
                )
            })?;
            continue;
        }
        if at >= main.len() || !matches(&main[at], key) {
            return Err(form_error(
                path,
                block.line,
                &format!(
                    "the canonical shader has `{}` but not the lines the form replaces after it",
                    block.keys[0]
                ),
            ));
        }
        at += 1;
    }
    // The comment just above the first line is about the lines it replaces: it goes too.
    let start = main[..start]
        .iter()
        .rposition(|l| !(l.canonical && l.text.trim_start().starts_with("//")))
        .map_or(0, |i| i + 1);
    let lines = block.lines.iter().map(|text| Line {
        text,
        canonical: false,
    });
    main.splice(start..at, lines);
    Ok(true)
}

/// `line` with every seam written as its hook (its code only: a comment keeps its words).
fn hooked(line: &str) -> String {
    let (code, comment) = match line.find("//") {
        Some(i) => line.split_at(i),
        None => (line, ""),
    };
    let mut code = code.to_owned();
    for (call, hook) in SEAMS {
        code = code.replace(call, hook);
    }
    code + comment
}

/// The canonical `main` must call `normalize` and `pow` only at seams: a call the forms do not
/// know would keep its canonical form in every variant.
fn check_seams(shader: &str, main: &[&str]) -> Result<(), Diagnostic> {
    for line in main {
        let hooked = hooked(line);
        let code = hooked.split("//").next().unwrap_or("");
        if let Some(call) = ["normalize(", "pow("].iter().find(|c| code.contains(**c)) {
            return Err(Diagnostic::error(
                shader,
                format!(
                    "`{}` calls `{call}` where no variant form goes (`variant::forms::SEAMS`)",
                    line.trim()
                ),
            ));
        }
    }
    Ok(())
}

/// The text of the canonical shader `name` (`text`) with the forms the form defines among
/// `defines` choose; `None` where they choose none, or where the shader does not light.
pub(crate) fn write(
    name: &str,
    text: &str,
    defines: &[(String, String)],
) -> Result<Option<String>, Diagnostic> {
    let shader = format!("shaders/{name}");
    let Some(files) = files(&shader, defines)? else {
        return Ok(None);
    };
    let forms: Vec<&(String, String)> = defines.iter().filter(|(name, _)| is_form(name)).collect();
    if !shaders::LIGHTING.contains(&name) {
        return Ok(None);
    }
    let start = text.find("\nvoid main() {").map(|i| i + 1).ok_or_else(|| {
        Diagnostic::error(&shader, "no `void main() {` line to write the forms before")
    })?;
    let (head, body) = text.split_at(start);
    let canonical: Vec<&str> = body.lines().collect();
    check_seams(&shader, &canonical)?;
    let mut main: Vec<Line> = canonical
        .iter()
        .map(|text| Line {
            text,
            canonical: true,
        })
        .collect();
    let mut out = String::from(head);
    out += "// The forms of this variant (shaders/variants/, written in by halfway's variant\n";
    out += "// mechanism): main calls the hooks they define where the canonical shader calls\n";
    out += "// normalize and pow.\n";
    for (i, (define, value)) in forms.iter().enumerate() {
        if !forms[..i].contains(&forms[i]) {
            out += &format!("#define {define} {value}\n");
        }
    }
    for path in files {
        let form_text = shaders::form(path).ok_or_else(|| {
            Diagnostic::error(
                &shader,
                format!("the form shaders/variants/{path} is not embedded"),
            )
        })?;
        let form = parse_form(path, form_text)?;
        out += &format!("// shaders/variants/{path}\n");
        for line in &form.definitions {
            out += line;
            out += "\n";
        }
        for block in &form.blocks {
            replace(path, &mut main, block)?;
        }
    }
    out += "\n";
    for line in &main {
        if line.canonical {
            out += &hooked(line.text);
        } else {
            out += line.text;
        }
        out += "\n";
    }
    Ok(Some(out))
}
