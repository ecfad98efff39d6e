//! Scene specialisation on the naga module: what a scene fixes becomes constant, and what
//! then cannot run goes.
//!
//! The pass sits between `valid` and `back`, on the validated module, so it
//! works for every input language and every target:
//!
//! 1. `override`s and `layout(constant_id = N)` constants take their values (naga's
//!    `process_overrides`, which also folds the module's constant expressions);
//! 2. `fold`: loads of fixed uniforms become constants, naga's constant evaluator folds
//!    what follows from them, and the identities that make a term vanish are applied;
//! 3. `prune`: branches on constants, loops that never run, stores nobody reads, locals;
//! 4. `naga::compact` drops unused expressions, functions, globals, constants and types;
//! 5. `uniforms::shrink`: uniform members nothing reads leave their block, and the
//!    interface map follows (the host lays out its buffer from it); for a pair,
//!    `varyings::shrink` then removes the varyings the fragment stage no longer reads from
//!    both stages and the attributes that only fed them from the vertex stage (the uniforms
//!    only they read leave too), and `uniforms::repack` packs the block both stages share
//!    from offset 0;
//! 6. the result is validated like every other module before a back end sees it.
//!
//! [`specialize`] takes values by name ([`Specialization`]); the scene file's part
//! (which uniforms the scene fixes, `dynamic = [...]`) lives with the runners, in
//! `halfway_run::specialized`, since it needs the scene's meaning of each name.

pub(crate) mod fold;
pub(crate) mod prune;
pub mod stats;
#[cfg(feature = "build-scene")]
pub mod table;
pub(crate) mod uniforms;
pub(crate) mod varyings;

pub use prune::Removed;

use std::ops::Range;

use naga::compact::KeepUnused;

use crate::diagnostic::{Diagnostic, Diagnostics};
use crate::parsed::{Parsed, Unvalidated};
use crate::value::{Kind, Scalar};
use crate::{guard, valid};

/// Where a value came from, for located errors: a scene file's span, or the command line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Origin {
    /// The file the value came from (a scene file, or `--constant`).
    pub file: String,
    /// Its byte range there, where known.
    pub span: Option<Range<usize>>,
}

/// One fixed value: a uniform member by its interface-map name (`lightPos`,
/// `light.position`), or an `override` / spec constant by its name or `constant_id`.
#[derive(Clone, Debug, PartialEq)]
pub struct Constant {
    /// The uniform's interface-map name, or the override's name or `constant_id`.
    pub name: String,
    /// The components as written, matrices column by column; each is read for the type it
    /// sets ([`crate::value`]) when the pass knows it.
    pub value: Vec<Scalar>,
    /// Where the value was written, for errors about it.
    pub origin: Option<Origin>,
}

/// What to fix.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Specialization {
    /// The values, each by name.
    pub constants: Vec<Constant>,
}

impl Specialization {
    /// Adds `NAME=VALUE` as `--constant` writes it (`VALUE` is `1.5`, `true`, or `1,0,0`).
    pub fn parse_assignment(text: &str) -> Result<Constant, String> {
        let (name, value) = text
            .split_once('=')
            .ok_or_else(|| format!("`{text}` is not NAME=VALUE"))?;
        let value = value
            .split(',')
            .map(|v| Scalar::parse(v).map_err(|why| format!("{why} (in `{text}`)")))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Constant {
            name: name.trim().to_owned(),
            value,
            origin: None,
        })
    }
}

/// A specialised module and what the pass did to it.
pub type Specialized = (Parsed, SpecializationReport);

/// What one specialisation did.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct SpecializationReport {
    /// Uniform members that became constants.
    pub folded_uniforms: Vec<String>,
    /// `override`s / spec constants that took a value.
    pub folded_overrides: Vec<String>,
    /// Uniform members that left the block (folded or no longer read).
    pub removed_members: Vec<String>,
    /// Dead code removed.
    pub removed: Removed,
    /// Varyings that left the pair (nothing in the fragment stage reads them any more), by
    /// this stage's names.
    pub removed_varyings: Vec<String>,
    /// Vertex attributes that left (they only fed removed varyings).
    pub removed_attributes: Vec<String>,
}

/// Specialises one module: every name in `spec` must be a uniform member or an override of
/// it.
pub fn specialize(parsed: &Parsed, spec: &Specialization) -> Result<Parsed, Diagnostics> {
    specialize_reported(parsed, spec, true).map(|(p, _)| p)
}

/// Specialises a vertex/fragment pair: each name must belong to at least one stage.
pub fn specialize_pair(
    vert: &Parsed,
    frag: &Parsed,
    spec: &Specialization,
) -> Result<(Parsed, Parsed), Diagnostics> {
    let ((v, _), (f, _)) = specialize_pair_reported(vert, frag, spec)?;
    Ok((v, f))
}

/// [`specialize_pair`] with each stage's [`SpecializationReport`].
pub fn specialize_pair_reported(
    vert: &Parsed,
    frag: &Parsed,
    spec: &Specialization,
) -> Result<(Specialized, Specialized), Diagnostics> {
    if let Some(c) = spec
        .constants
        .iter()
        .find(|c| !knows(vert, &c.name) && !knows(frag, &c.name))
    {
        return Err(unknown(c, &format!("{} or {}", vert.file(), frag.file())).into());
    }
    let ((v, mut v_report), (f, mut f_report)) = (
        specialize_reported(vert, spec, false)?,
        specialize_reported(frag, spec, false)?,
    );
    // The pair's interface shrinks in place, and each module is validated again after.
    let (mut v, mut f) = (v.into_unvalidated(), f.into_unvalidated());
    // Varyings the fragment stage no longer reads, and what only fed them.
    let file = v.file.clone();
    let shrunk = guard::isolate(&file, "the specialisation pass", || {
        varyings::shrink(&mut v, &mut f)
    })?;
    if shrunk.changed {
        v_report.removed_varyings = shrunk.vertex_varyings;
        v_report.removed_attributes = shrunk.attributes;
        f_report.removed_varyings = shrunk.fragment_varyings;
        for (stage, report) in [(&mut v, &mut v_report), (&mut f, &mut f_report)] {
            naga::compact::compact(&mut stage.module, KeepUnused::No);
            let members = uniforms::shrink(&mut stage.module, &mut stage.interface);
            report.removed_members.extend(members);
        }
    }
    // The block both stages share shrinks to what either still reads, packed from 0.
    let moved = uniforms::repack(&mut [
        (&mut v.module, &mut v.interface),
        (&mut f.module, &mut f.interface),
    ]);
    let validated = |mut stage: Unvalidated| -> Result<Parsed, Diagnostics> {
        let file = stage.file.clone();
        if moved || shrunk.changed {
            let module = &mut stage.module;
            guard::isolate(&file, "the specialisation pass", || {
                naga::compact::compact(module, KeepUnused::No)
            })?;
        }
        stage.validate().map_err(|d| {
            Diagnostic::error(
                &file,
                format!(
                    "specialisation failed in shrinking the interface: {}",
                    d.message
                ),
            )
            .with_note("this is a bug in halfway: please report it with the shader and the scene")
            .into()
        })
    };
    Ok(((validated(v)?, v_report), (validated(f)?, f_report)))
}

/// Whether `name` is a uniform member or an override of `parsed`.
pub(crate) fn knows(parsed: &Parsed, name: &str) -> bool {
    override_of(parsed.module(), name).is_some()
        || uniforms::place(parsed.module(), parsed.interface(), name).is_some()
}

fn override_of(module: &naga::Module, name: &str) -> Option<naga::Handle<naga::Override>> {
    module.overrides.iter().find_map(|(h, o)| {
        (o.name.as_deref() == Some(name) || o.id.is_some_and(|id| id.to_string() == name))
            .then_some(h)
    })
}

fn unknown(c: &Constant, what: &str) -> Diagnostic {
    located(
        c,
        format!(
            "`{}` is neither a uniform nor an override of {what}",
            c.name
        ),
    )
}

fn located(c: &Constant, message: String) -> Diagnostic {
    match &c.origin {
        Some(Origin { file, span }) => {
            let d = Diagnostic::error(file, message);
            match span {
                Some(span) => d.with_span(span.clone()),
                None => d,
            }
        }
        None => Diagnostic::error("--constant", message),
    }
}

/// [`specialize`] with its [`SpecializationReport`]. With `strict` false, names `parsed` lacks are skipped
/// (the other stage of a pair has them).
pub fn specialize_reported(
    parsed: &Parsed,
    spec: &Specialization,
    strict: bool,
) -> Result<(Parsed, SpecializationReport), Diagnostics> {
    guard::isolate(parsed.file(), "the specialisation pass", || {
        specialize_unguarded(parsed, spec, strict)
    })?
}

fn specialize_unguarded(
    parsed: &Parsed,
    spec: &Specialization,
    strict: bool,
) -> Result<(Parsed, SpecializationReport), Diagnostics> {
    let mut report = SpecializationReport::default();
    // 1. Overrides.
    let mut constants = naga::back::PipelineConstants::default();
    for c in &spec.constants {
        if let Some(o) = override_of(parsed.module(), &c.name) {
            if c.value.len() != 1 {
                return Err(located(
                    c,
                    format!(
                        "override `{}` is a scalar; the value has {} components",
                        c.name,
                        c.value.len()
                    ),
                )
                .into());
            }
            // naga keys an override by its `constant_id` when it has one, else by its name.
            let o = &parsed.module().overrides[o];
            let kind = match parsed.module().types[o.ty].inner {
                naga::TypeInner::Scalar(scalar) => Kind::of(scalar),
                _ => Kind::Float,
            };
            let value = read(c, c.value[0], kind)?;
            let key = o.id.map_or_else(|| c.name.clone(), |id| id.to_string());
            constants.insert(key, value);
            report.folded_overrides.push(c.name.clone());
        } else if strict && uniforms::place(parsed.module(), parsed.interface(), &c.name).is_none()
        {
            return Err(unknown(c, parsed.file()).into());
        }
    }
    let entry = parsed.entry().and_then(|name| {
        parsed
            .module()
            .entry_points
            .iter()
            .find(|ep| ep.name == name)
            .map(|ep| (ep.stage, name))
    });
    let (module, info) =
        naga::back::pipeline_constants::process_overrides(parsed.module(), parsed.info(), entry, &constants)
            .map_err(|e| {
                Diagnostic::error(
                    parsed.file(),
                    format!("cannot fix the overrides: {}", valid::full_message(&e)),
                )
                .with_note("give every override without a default a value: --constant NAME=VALUE, or the scene's [constants] table")
            })?;
    let mut module = module.into_owned();
    let info = info.into_owned();
    // 2. Uniforms.
    let mut fixed = fold::Fixed::default();
    for c in &spec.constants {
        let Some(place) = uniforms::place(&module, parsed.interface(), &c.name) else {
            continue;
        };
        let (n, kind) = uniforms::components(&module, place.ty).ok_or_else(|| {
            located(
                c,
                format!(
                    "uniform `{}` is no scalar, vector or matrix: it cannot be fixed",
                    c.name
                ),
            )
        })?;
        if c.value.len() != n {
            return Err(located(
                c,
                format!(
                    "uniform `{}` has {n} component{}; the value has {}",
                    c.name,
                    if n == 1 { "" } else { "s" },
                    c.value.len()
                ),
            )
            .into());
        }
        let value = (c.value.iter())
            .map(|v| read(c, *v, kind))
            .collect::<Result<Vec<_>, _>>()?;
        fixed
            .leaves
            .insert((fold::Root::Global(place.global), place.path), value);
        report.folded_uniforms.push(c.name.clone());
    }
    let bug = |what: &str, e: String| {
        Diagnostic::error(
            parsed.file(),
            format!("specialisation failed in {what}: {e}"),
        )
        .with_note("this is a bug in halfway: please report it with the shader and the scene")
    };
    fold::fold_module(&mut module, &info, &fixed).map_err(|e| bug("the fold", e))?;
    // 3. Dead code.
    for (_, function) in module.functions.iter_mut() {
        add(&mut report.removed, prune::prune_function(function));
    }
    for ep in module.entry_points.iter_mut() {
        add(&mut report.removed, prune::prune_function(&mut ep.function));
    }
    // 4.–5. Unused items, then unread uniform members.
    naga::compact::compact(&mut module, KeepUnused::No);
    let mut interface = parsed.interface().clone();
    report.removed_members = uniforms::shrink(&mut module, &mut interface);
    naga::compact::compact(&mut module, KeepUnused::No);
    interface.samplers.retain(|s| {
        module.global_variables.iter().any(|(_, g)| {
            g.binding
                .as_ref()
                .is_some_and(|b| b.group == s.set && b.binding == s.texture_binding)
        })
    });
    // 6. Validation, as for every module. Kept statements keep their spans, so errors a back
    // end finds still point into the user's file; the lowered text no longer matches the
    // module and goes.
    let specialized = parsed
        .with_module_and_interface(module, interface)
        .map_err(|d| bug("validation", d.message))?;
    Ok((specialized, report))
}

/// `value`, one component of `c`, as the uniform or override's `kind` holds it: the one
/// value reader's answer ([`crate::value`]), located where `c` was written.
fn read(c: &Constant, value: Scalar, kind: Kind) -> Result<f64, Diagnostic> {
    value
        .read_as(kind)
        .map_err(|why| located(c, format!("`{}`: {why}", c.name)))
}

fn add(total: &mut prune::Removed, one: prune::Removed) {
    total.branches += one.branches;
    total.stores += one.stores;
    total.locals += one.locals;
}
