//! [`Parsed`]: a validated naga module with the maps that take it back to the user's file.
//!
//! It sits below everything that handles a validated module — the passes (`specialize`,
//! `precision`), the back ends and `translate` — so that none of them depends on another to
//! name it. A `Parsed` comes into being only through [`Unvalidated::validate`], which runs
//! naga's validator: every module a back end sees has passed it, and a pass that rewrites a
//! module gets a new `Parsed` only by validating its result ([`Parsed::with_module`]).

use std::ops::Range;

use naga::valid::ModuleInfo;

use crate::diagnostic::Diagnostic;
use crate::front::legacy::SourceMap;
use crate::front::spirv::lines::Lines;
use crate::interface::InterfaceMap;
use crate::source::{Language, Stage};
use crate::valid;

/// A validated naga module and what the host needs to know about it: what [`parse`] returns
/// and [`write`] takes. Its fields are read through the methods; only validation makes one.
///
/// [`parse`]: crate::parse
/// [`write`]: crate::write
#[derive(Debug)]
pub struct Parsed {
    parts: Unvalidated,
    /// The validator's facts about `parts.module`, which every back end needs.
    info: ModuleInfo,
}

/// A module a front end read (or a pass rewrote) with its maps, before validation: the only
/// way to a [`Parsed`] is [`Unvalidated::validate`].
#[derive(Debug)]
pub(crate) struct Unvalidated {
    /// The input's name, for diagnostics.
    pub(crate) file: String,
    /// The input language, as the name and `#version` told it.
    pub(crate) language: Language,
    /// The stage, for single-stage inputs.
    pub(crate) stage: Option<Stage>,
    /// The entry point the back ends write.
    pub(crate) entry: Option<String>,
    /// The module.
    pub(crate) module: naga::Module,
    /// Locations, bindings and uniform layout.
    pub(crate) interface: InterfaceMap,
    /// For legacy GLSL read as lowered: the Vulkan GLSL 450 the lowering wrote.
    pub(crate) lowered: Option<String>,
    /// For legacy GLSL: from spans in the lowered text to the user's file.
    pub(crate) source_map: Option<SourceMap>,
    /// For modules read from glslang's SPIR-V (HLSL, `--via glslang`), whose spans are
    /// SPIR-V offsets: the source lines its `OpLine`s gave, resolved in the text glslang
    /// compiled. `None`: the spans are byte ranges of the text naga parsed.
    pub(crate) spirv_lines: Option<Lines>,
}

impl Unvalidated {
    /// Runs naga's validator on the module; its errors point into the user's file where the
    /// maps reach it.
    pub(crate) fn validate(self) -> Result<Parsed, Diagnostic> {
        self.validate_then(|_, _| {})
    }

    /// [`Unvalidated::validate`], then `complete` fills in the interface map from the valid
    /// module: reading a module back (`reflect`, the Metal slots) may assume what the
    /// validator checked, so it comes after.
    pub(crate) fn validate_then(
        mut self,
        complete: impl FnOnce(&naga::Module, &mut InterfaceMap),
    ) -> Result<Parsed, Diagnostic> {
        let info = valid::validate(&self.file, &self.module, &|span| self.original_span(span))?;
        complete(&self.module, &mut self.interface);
        Ok(Parsed { parts: self, info })
    }

    fn original_span(&self, span: Range<usize>) -> Option<Range<usize>> {
        let span = match &self.spirv_lines {
            Some(lines) => lines.text_span(span)?,
            None => span,
        };
        match &self.source_map {
            Some(map) => map.original_span(span),
            None => Some(span),
        }
    }
}

impl Parsed {
    /// The input's name, for diagnostics from the back ends.
    pub fn file(&self) -> &str {
        &self.parts.file
    }

    /// The input language, as the name and `#version` told it.
    pub fn language(&self) -> Language {
        self.parts.language
    }

    /// The stage, for single-stage inputs (all but WGSL and SPIR-V, which may hold several).
    pub fn stage(&self) -> Option<Stage> {
        self.parts.stage
    }

    /// The entry point the back ends write: `--entry`, else the module's only one (of the
    /// input's stage, where it has one).
    pub fn entry(&self) -> Option<&str> {
        self.parts.entry.as_deref()
    }

    /// The module, validated.
    pub fn module(&self) -> &naga::Module {
        &self.parts.module
    }

    /// The validator's facts about [`Parsed::module`], which every back end needs.
    pub fn info(&self) -> &ModuleInfo {
        &self.info
    }

    /// Locations, bindings and uniform layout: the legacy lowering's choices for legacy GLSL,
    /// read back from the module for everything else. The host lays out its buffers from it.
    pub fn interface(&self) -> &InterfaceMap {
        &self.parts.interface
    }

    /// For legacy GLSL: the Vulkan GLSL 450 the lowering wrote and the module was read from.
    /// `None` for other inputs, and once a pass rewrote the module (the text no longer is its
    /// source).
    pub fn lowered(&self) -> Option<&str> {
        self.parts.lowered.as_deref()
    }

    /// A span of the module (in the text naga parsed, or in glslang's SPIR-V) as a span in the
    /// user's file; `None` where no map reaches it.
    pub fn original_span(&self, span: Range<usize>) -> Option<Range<usize>> {
        self.parts.original_span(span)
    }

    /// The one entry point a single-entry back end writes for `stage` (`None`: any stage):
    /// [`Parsed::entry`] when set, else the module's only entry point of `stage`.
    pub fn entry_point(&self, stage: Option<Stage>) -> Result<&naga::EntryPoint, Diagnostic> {
        let module = &self.parts.module;
        let wanted = self.entry();
        let matching: Vec<&naga::EntryPoint> = module
            .entry_points
            .iter()
            .filter(|ep| stage.is_none_or(|s| ep.stage == s.to_naga()))
            .filter(|ep| wanted.is_none_or(|w| ep.name == w))
            .collect();
        match matching.as_slice() {
            [one] => Ok(one),
            [] => {
                let names: Vec<String> = module
                    .entry_points
                    .iter()
                    .map(|ep| format!("{} ({:?})", ep.name, ep.stage))
                    .collect();
                Err(Diagnostic::error(
                    self.file(),
                    match wanted {
                        Some(w) => format!("no entry point named `{w}`"),
                        None => "the shader has no entry point for this stage".to_owned(),
                    },
                )
                .with_note(format!(
                    "entry points: {}",
                    if names.is_empty() {
                        "none".to_owned()
                    } else {
                        names.join(", ")
                    }
                )))
            }
            many => Err(Diagnostic::error(
                self.file(),
                format!(
                    "the module has {} entry points ({}); choose one with --entry",
                    many.len(),
                    many.iter()
                        .map(|ep| ep.name.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            )),
        }
    }

    /// The same input with `module` in place of this one's: what a pass on the validated
    /// module returns. `module` is validated here, and its errors are located through this
    /// input's maps (spans the pass kept still point into the user's file).
    pub fn with_module(&self, module: naga::Module) -> Result<Parsed, Diagnostic> {
        self.with_module_and_interface(module, self.parts.interface.clone())
    }

    /// The same module with `interface` as what the host feeds: for a module read back from
    /// one of halfway's own outputs, whose locations and bindings are the original's while its
    /// names are the writer's. The module is untouched, so it stays validated.
    pub fn with_interface(mut self, interface: InterfaceMap) -> Parsed {
        self.parts.interface = interface;
        self
    }

    /// [`Parsed::with_module`] for a pass that also changed what the host feeds
    /// (specialisation removes uniform members, varyings and attributes).
    pub(crate) fn with_module_and_interface(
        &self,
        module: naga::Module,
        interface: InterfaceMap,
    ) -> Result<Parsed, Diagnostic> {
        let parts = &self.parts;
        Unvalidated {
            file: parts.file.clone(),
            language: parts.language,
            stage: parts.stage,
            entry: parts.entry.clone(),
            module,
            interface,
            lowered: None,
            source_map: parts.source_map.clone(),
            spirv_lines: parts.spirv_lines.clone(),
        }
        .validate()
    }

    /// The module and its maps again, for a pass that rewrites them in place; the result is a
    /// [`Parsed`] only once validated again.
    pub(crate) fn into_unvalidated(self) -> Unvalidated {
        self.parts
    }
}
