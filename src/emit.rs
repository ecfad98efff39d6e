//! Every canonical shader in every target: what `halfway emit` writes, what the snapshot
//! tests pin and what the benchmark times. Legacy programs are read as vertex/fragment pairs
//! so that the emitted stages link; the HLSL file once per entry point.

use crate::back::{Output, Target};
use crate::diagnostic::Diagnostics;
use crate::interface::InterfaceMap;
use crate::shaders;
use crate::source::Stage;
use crate::translate::{self, FrontOptions, Parsed};

/// One canonical stage, read and validated.
#[derive(Debug)]
pub struct CanonicalStage {
    /// `blinn_phong.vert`, `blinn_phong.PSMain`, ...: the output file names' stem.
    pub name: String,
    /// The canonical file it came from.
    pub source_name: &'static str,
    /// The stage parsed and validated, ready for any target.
    pub parsed: Parsed,
}

/// Reads every canonical shader with `options` (its `via` and isolation, and a variant's
/// defines, whose forms the GLSL shaders take into their text; stage and entry are set per
/// shader). HLSL is read only where halfway has glslang.
pub fn canonical_stages(
    options: &FrontOptions,
) -> Result<Vec<CanonicalStage>, (String, Diagnostics)> {
    emit(options, &[]).map(|(stages, _)| stages)
}

/// [`canonical_stages`], each written to each of `targets` as [`write_targets`] writes them,
/// in the same order: what `halfway emit` makes.
///
/// The HLSL file goes through glslang, whose first compile in a process builds its symbol
/// tables (most of `emit`'s time): its stages are read and written on a thread of their own
/// while this one reads and writes the legacy pairs with naga, so that only the HLSL stages'
/// own work waits for glslang.
pub fn emit(
    options: &FrontOptions,
    targets: &[Target],
) -> Result<(Vec<CanonicalStage>, Vec<Emitted>), (String, Diagnostics)> {
    type Written = (Vec<CanonicalStage>, Vec<Emitted>);
    let written = |stages: Vec<CanonicalStage>| -> Result<Written, (String, Diagnostics)> {
        let files = write_targets(&stages, targets)?;
        Ok((stages, files))
    };
    std::thread::scope(|scope| {
        let hlsl = scope.spawn(|| written(hlsl_stages(options)?));
        let (mut stages, mut files) = written(legacy_stages(options)?)?;
        let (hlsl, hlsl_files) = hlsl
            .join()
            .unwrap_or_else(|panic| std::panic::resume_unwind(panic))?;
        stages.extend(hlsl);
        files.extend(hlsl_files);
        Ok((stages, files))
    })
}

/// The legacy programs, each read as a vertex/fragment pair so that the stages link.
fn legacy_stages(options: &FrontOptions) -> Result<Vec<CanonicalStage>, (String, Diagnostics)> {
    let mut stages = Vec::new();
    for &(_, vert, frag) in shaders::PROGRAMS {
        // A variant's forms written into the text; the other defines go on.
        let (v, f, defines) =
            shaders::pair_with_defines(&source(vert), &source(frag), &options.defines)
                .map_err(|d| (vert.to_owned(), d.into()))?;
        let options = FrontOptions {
            defines,
            ..options.clone()
        };
        let (pv, pf) = translate::parse_pair(&v, &f, &options).map_err(|d| (v.name.clone(), d))?;
        stages.push(CanonicalStage {
            name: vert.into(),
            source_name: source_name(vert),
            parsed: pv,
        });
        stages.push(CanonicalStage {
            name: frag.into(),
            source_name: source_name(frag),
            parsed: pf,
        });
    }
    Ok(stages)
}

/// The HLSL file once per entry point (none without glslang).
fn hlsl_stages(options: &FrontOptions) -> Result<Vec<CanonicalStage>, (String, Diagnostics)> {
    let mut stages = Vec::new();
    if cfg!(feature = "glslang") {
        let hlsl = source("blinn_phong.hlsl");
        for &(entry, stage) in shaders::HLSL_ENTRY_POINTS {
            let opts = FrontOptions {
                stage: Some(stage),
                entry: Some(entry.into()),
                ..options.clone()
            };
            let parsed = translate::parse(&hlsl, &opts).map_err(|d| (hlsl.name.clone(), d))?;
            stages.push(CanonicalStage {
                name: format!("blinn_phong.{entry}"),
                source_name: "blinn_phong.hlsl",
                parsed,
            });
        }
    }
    Ok(stages)
}

/// One output file.
#[derive(Debug)]
pub struct Emitted {
    /// File name, e.g. `blinn_phong.frag.wgsl`.
    pub file_name: String,
    /// The translated shader.
    pub output: Output,
    /// The target it was written for.
    pub target: Target,
    /// The stage, for tools that check the output (glslangValidator needs it).
    pub stage: Option<Stage>,
}

/// Writes each stage to each target; names are `<stage name>.<target extension>`.
pub fn write_targets(
    stages: &[CanonicalStage],
    targets: &[Target],
) -> Result<Vec<Emitted>, (String, Diagnostics)> {
    let mut files = Vec::new();
    for stage in stages {
        for &target in targets {
            let output = translate::write(&stage.parsed, target)
                .map_err(|d| (stage.parsed.file().to_owned(), d))?;
            files.push(Emitted {
                file_name: format!("{}.{}", stage.name, target.extension()),
                output,
                target,
                stage: stage.parsed.stage(),
            });
        }
    }
    Ok(files)
}

/// The interface maps of the canonical programs, by file name (`blinn_phong.interface.json`).
pub fn interfaces(stages: &[CanonicalStage]) -> Vec<(String, &InterfaceMap)> {
    stages
        .iter()
        .filter(|s| s.name.ends_with(".frag") || s.source_name.ends_with(".hlsl"))
        .map(|s| {
            let stem = s.name.trim_end_matches(".frag");
            (format!("{stem}.interface.json"), s.parsed.interface())
        })
        .collect()
}

fn source(name: &str) -> crate::Source {
    shaders::find(name)
        .expect("canonical shader list is static")
        .source()
}

fn source_name(name: &str) -> &'static str {
    shaders::find(name)
        .expect("canonical shader list is static")
        .name
}
